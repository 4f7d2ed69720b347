// The curved MGF primitives (sph, cyl, cone, ring, torus) and prism: validity checks, exact surface
// area and extent, and tessellation into faces exactly as the reference parser expands them
// (REFERENCE.md §7.4-7.8, §8.4; numerics.md §1a).
//
// Shape of the API:
//  * Primitives take raw world-space values (the model applies the context transform to points,
//    Transform::length to radii and lengths, Transform::normal to ring and torus axes), so that the
//    magnitude check sees the coordinates the geometry really lives at.
//  * check_primitive() is cheap (no trigonometry) and is what the model's tier-1 checks call.
//    Tolerances are relative (to the primitive's own size and to its coordinates' ulp), never the
//    reference's absolute 1e-6, so the verdicts do not depend on the file's units.
//  * tessellate() runs only when asked (area/extent cross-checks, export, preview). With N
//    divisions per quarter circle it emits the reference's faces, in the reference's order and
//    orientation: 8N² for sph (8N triangles at the poles), 4N for cyl/cone/ring, 16N² for torus,
//    n+2 for prism. Vertices are stored relative to a local origin on the primitive, so a 1 mm
//    cylinder at 1e6 keeps its shape (the reference's 12-digit text round trip destroys it), and
//    poles and circle closures are exact (degree-reduced angles; the last point reuses the first).
//  * LazyTessellation memoises one primitive's mesh: asking twice tessellates once.
//
// Work counters: tessellate() increments tessellations once and faces_tessellated by the number of
// faces emitted.
#pragma once

#include <cstdint>
#include <span>
#include <variant>
#include <vector>

#include "grammar/geometry/vec.hpp"
#include "grammar/numerics/memo.hpp"

namespace mgf::geometry {

struct Sphere {
  Vec3 center;
  double radius = 0;  // negative: inward-facing
};
struct Cylinder {
  Vec3 p1;
  double radius = 0;
  Vec3 p2;
};
struct Cone {
  Vec3 p1;
  double r1 = 0;
  Vec3 p2;
  double r2 = 0;
};
struct Ring {
  Vec3 center;
  Vec3 normal;  // the centre vertex's normal (need not be unit length)
  double rmin = 0, rmax = 0;
};
struct Torus {
  Vec3 center;
  Vec3 normal;
  double rmin = 0, rmax = 0;
};
struct Prism {
  std::vector<Vec3> base;
  double length = 0;  // > 0: extruded against the base's normal (faces point outward)
};
using Primitive = std::variant<Sphere, Cylinder, Cone, Ring, Torus, Prism>;

enum PrimitiveIssue : std::uint32_t {
  kPrimNonFinite = 1u << 0,         // error: a coordinate, radius or length is inf or NaN
  kPrimZeroRadius = 1u << 1,        // error: sph or cyl radius 0, cone with both radii 0,
                                    // torus with rmin = rmax = 0
  kPrimRadiusSigns = 1u << 2,       // error: cone radii of opposite signs
  kPrimCoincidentEnds = 1u << 3,    // error: cyl or cone with identical end points
  kPrimMissingNormal = 1u << 4,     // error: ring or torus centre without a normal
  kPrimBadRadii = 1u << 5,          // error: ring needs 0 <= rmin < rmax; torus needs
                                    // 0 <= rmin < rmax (outward) or rmax < rmin <= 0 (inward)
  kPrimDegenerateBase = 1u << 6,    // error: prism base with fewer than 3 vertices or no area
  kPrimZeroLength = 1u << 7,        // error: prism length 0
  kPrimCollapses = 1u << 8,         // error: a radius, width or length below 2^6 ulp of the
                                    // coordinates: no double pipeline can resolve it
  kPrimInward = 1u << 9,            // note: negative radius or length: normals point inward
  kPrimNearApex = 1u << 10,         // warning: cone radius tiny (< 1e-6) relative to the other
  kPrimThinTorus = 1u << 11,        // warning: torus tube radius tiny (< 1e-6) relative to R
  kPrimShortAxis = 1u << 12,        // warning: cyl/cone axis < 1e-6 of the radius (use a ring)
  kPrimNonPlanarBase = 1u << 13,    // warning: prism base not planar (relative 1e-6)
  kPrimReferenceRounds = 1u << 14,  // portability: a non-zero |radius| or |length| <= 1e-6,
                                    // which the reference rounds to 0 (rejecting or reshaping)
};
inline constexpr std::uint32_t kPrimitiveErrors =
    kPrimNonFinite | kPrimZeroRadius | kPrimRadiusSigns | kPrimCoincidentEnds | kPrimMissingNormal |
    kPrimBadRadii | kPrimDegenerateBase | kPrimZeroLength | kPrimCollapses;

// Checks a primitive. O(1) (O(n) for a prism), no trigonometry, never fails.
std::uint32_t check_primitive(const Primitive& p);

// Whether check_primitive(p) has kPrimNonFinite (a coordinate or the length not finite, or the
// prism's extent beyond the double range), without the analysis of its base that the other
// issues need: for callers that analyse the base themselves. O(n), never fails.
bool prism_beyond_range(const Prism& p);

struct Box {
  Vec3 lo, hi;
};

// Exact area of the true surface (4πr² for a sphere, the lateral area for cyl and cone, the
// annulus for a ring, 4π²Ra for a torus, caps plus sides for a prism). 0 for primitives with
// errors; +inf when the true area exceeds the double range (sizes from about 1e154).
double surface_area(const Primitive& p);

// Axis-aligned bounding box of the true surface. Degenerate (lo = hi = a point of the primitive, or
// the origin if that is not finite) for primitives with errors.
Box surface_extent(const Primitive& p);

// Divisions per quarter circle for which the inscribed mesh deviates from the surface by at most
// `relative` times the radius (numerics.md §1a inverse formulas; the sphere's bound is the larger
// r·sin²(π/4N)). Clamped to [1, kMaxDivisions]; `relative` <= 0 or NaN gives kMaxDivisions.
int divisions_for_deviation(const Primitive& p, double relative);

// A polygon mesh with vertices relative to `origin` (world position = origin + vertex).
struct Mesh {
  Vec3 origin;
  std::vector<Vec3> vertices;
  std::vector<std::uint32_t> offsets = {0};  // face i is indices[offsets[i], offsets[i+1])
  std::vector<std::uint32_t> indices;

  std::size_t face_count() const { return offsets.size() - 1; }
  std::span<const std::uint32_t> face(std::size_t i) const {
    return {indices.data() + offsets[i], indices.data() + offsets[i + 1]};
  }
  std::size_t triangle_count() const;
  double area() const;  // sum of the faces' Newell areas, in local coordinates
  Box extent() const;   // bounding box of the vertices, world coordinates
};

inline constexpr int kDefaultDivisions = 5;  // the reference's default N
inline constexpr int kMaxDivisions = 1024;   // 8M faces for a sphere

// Tessellates with `divisions` per quarter circle (clamped to [1, kMaxDivisions]). Returns an empty
// mesh for a primitive with errors. Never fails otherwise.
Mesh tessellate(const Primitive& p, int divisions = kDefaultDivisions);

// One primitive and its mesh, tessellated on the first request only (thread-safe).
class LazyTessellation {
 public:
  explicit LazyTessellation(Primitive p, int divisions = kDefaultDivisions)
      : primitive_(std::move(p)), divisions_(divisions) {}
  const Primitive& primitive() const { return primitive_; }
  int divisions() const { return divisions_; }
  const Mesh& mesh() const {
    return memo_.get([this] { return tessellate(primitive_, divisions_); });
  }
  bool tessellated() const { return memo_.ready(); }

 private:
  Primitive primitive_;
  int divisions_;
  numerics::Memo<Mesh> memo_;
};

}  // namespace mgf::geometry
