// Polygon checks for `f` and `fh` outlines: Newell normal and area, planarity, degeneracy, and the
// collinear-start case that makes the reference translator drop faces (numerics.md §1c, §2 row
// 30). Also the magnitude check for features too small to exist at their coordinates (row 29).
//
// Why these forms:
//  * The normal is Newell's sum over all edges, taken in coordinates relative to the centroid: it
//    is exact for planar polygons up to rounding, insensitive to which vertex comes first, and
//    stays accurate at large offsets (the first-two-edges cross product is zero or flipped for
//    12-50 % of faces with an inserted edge midpoint).
//  * "Non-planar" is a tolerance question, never an exact one: after `-rx 30` no face stays exactly
//    coplanar, and 12-digit files put vertices 1e-10 of the face size off the plane. The largest
//    vertex distance from the Newell plane through the centroid is compared with
//    plane_tolerance · D, where D is the diagonal of the face's bounding box.
//  * "Degenerate" means the area cannot be told from zero at this precision:
//    2A <= 8·m·u·D² (m vertices, u = 2^-53). A sliver is a face with A < sliver_tolerance · D².
//    Both thresholds scale with D², so multiplying a whole file by any power of two, or by 1e±6,
//    gives the same verdicts.
//  * Exact collinearity (robust predicates) decides the cases where rounding must not: all
//    vertices on one line, and the first three on one line.
//
// Work counters: analyze_face() increments face_analyses (and predicate_calls for the exact
// tests).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "grammar/geometry/vec.hpp"

namespace mgf::geometry {

struct FaceTolerances {
  double plane = 1e-6;   // relative off-plane distance that counts as non-planar
  double sliver = 1e-6;  // relative area A/D² below which a face is a sliver
};

enum FaceIssue : std::uint32_t {
  kFaceTooFewVertices = 1u << 0,  // error: fewer than 3 vertices
  kFaceNonFinite = 1u << 1,       // error: a coordinate is inf or NaN
  kFaceDegenerate = 1u << 2,      // error: zero area at this precision (includes all-collinear)
  kFaceCollinear = 1u << 3,       // all vertices exactly on one line (with kFaceDegenerate)
  kFaceSliver = 1u << 4,          // warning: area tiny relative to D²
  kFaceNonPlanar = 1u << 5,       // warning: a vertex further than plane·D from the plane
  kFaceFirstThreeCollinear = 1u << 6,  // note: vertices 1-3 exactly collinear; the reference
                                       // translator then drops faces with vertex normals
  kFaceRepeatedVertex = 1u << 7,       // warning: two consecutive vertices at the same position
};

struct FaceAnalysis {
  Vec3 normal;                    // unit Newell normal; zero when degenerate
  double area = 0;                // |Newell vector| / 2
  double diameter = 0;            // bounding-box diagonal D
  double max_plane_distance = 0;  // largest vertex distance from the Newell plane
  std::uint32_t issues = 0;       // FaceIssue bits
};

// Analyses a polygon given by its vertices in order (implicitly closed). Never fails: every
// problem is an issue bit, and nothing non-finite is stored in the result (non-finite input gives
// kFaceNonFinite and zeros).
FaceAnalysis analyze_face(std::span<const Vec3> vertices, FaceTolerances tolerances = {});

// The Newell vector (twice the vector area) of a closed polygon, computed relative to the
// centroid and rescaled by a power of two, so it is finite whenever the area is. Not normalised;
// zero for fewer than 3 vertices or non-finite input.
Vec3 newell_vector(std::span<const Vec3> vertices);

// `points` divided by 2^k, with 2^k at most their largest coordinate magnitude (exact, but for
// parts below 2^-1074 of it; k may be negative), written into `out`; for checks of a shape that
// does not depend on its units, on positions whose differences overflow. Returns `out`. Non-finite
// points stay so.
std::span<const Vec3> rescaled(std::span<const Vec3> points, std::vector<Vec3>& out);

// `points` as they are, or rescaled() into `out` when their largest finite coordinate is beyond
// 2^±500, where differences and their products can overflow or underflow: for checks of a shape
// that keep every bit at ordinary scales.
std::span<const Vec3> near_unit_scale(std::span<const Vec3> points, std::vector<Vec3>& out);

// A vector along the Newell vector, of no particular length (divided by a power of two that
// keeps it near 1 for any finite positions: the Newell vector itself underflows for a face
// 1e-200 across, and overflows for one wider than the doubles). For where only the normal's
// direction matters. Zero for fewer than 3 vertices, no area, or non-finite input.
Vec3 newell_direction(std::span<const Vec3> vertices);

// Whether the normal Radiance's parser gives a prism base is zero, which makes it reject the
// prism: the sum of the base's fan cross products (from the first vertex), computed in doubles on
// the differences scaled by a power of two to about 1, so that the answer is about the shape
// (a line, or a bow tie whose parts cancel) and not about the units. False for non-finite input.
bool reference_fan_normal_is_zero(std::span<const Vec3> vertices);

// Smallest length that is still resolvable at coordinate magnitude `magnitude`: 2^6 ulp. A feature
// (radius, edge, axis length) shorter than this cannot keep its shape in doubles there: at 1e15
// that is 8, so a 1 mm cylinder there collapses (numerics.md §2 row 29).
double resolvable_length(double magnitude);

// True when `feature` (a length > 0) is below resolvable_length(magnitude).
inline bool collapses_at(double feature, double magnitude) {
  return feature < resolvable_length(magnitude);
}

}  // namespace mgf::geometry
