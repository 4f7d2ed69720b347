// Faces with holes (`fh`): splicing the holes into one polygon whose seams never cross an edge,
// and the check that shows where the reference's own splice goes wrong (REFERENCE.md §7.3,
// numerics.md §2 row 31).
//
// The reference joins each hole by its last vertex, in file order. With two or more holes its
// seams cross hole edges, and the resulting `f` is not a simple polygon. Here every hole is
// bridged from its extreme vertex (largest x, then y, in the face's projection) to a mutually
// visible vertex of the polygon built so far, holes taken in decreasing order of that extreme
// (the hole-elimination step of ear clipping, Eberly 2002). Visibility is decided with the exact
// orient2d, in the projection that drops the Newell normal's dominant axis (dropping a coordinate
// is exact, so the 2-D predicates are exact for the 3-D face).
//
// Work counters: splice_holes() increments hole_splices; the predicates count themselves.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "grammar/geometry/vec.hpp"

namespace mgf::geometry {

enum HoleIssue : std::uint32_t {
  kHoleTooFewVertices = 1u << 0,  // error: a contour with fewer than 3 vertices
  kHoleNonFinite = 1u << 1,       // error: a coordinate is inf or NaN
  kHoleDegenerate = 1u << 2,      // error: the outline or a hole has no area
  kHoleReversed = 1u << 3,        // warning: a hole runs the same way as the outline (the spec
                                  // wants the opposite); it is spliced reversed
  kHoleOutside = 1u << 4,         // error: a hole is not inside the outline, or inside another hole
  kHoleContoursCross = 1u << 5,   // error: two contours intersect or touch
  kHoleBridgeFailed = 1u << 6,    // error: no crossing-free seam exists (only for invalid input);
                                  // the hole was joined at its nearest vertex instead
};
inline constexpr std::uint32_t kHoleErrors = kHoleTooFewVertices | kHoleNonFinite |
                                             kHoleDegenerate | kHoleOutside | kHoleContoursCross |
                                             kHoleBridgeFailed;

struct SplicedFace {
  std::vector<std::uint32_t> order;  // indices into the vertex list, one closed polygon
  std::uint32_t issues = 0;          // HoleIssue bits
};

// Splices the contours of one `fh` into a single polygon. `vertices` holds every contour's
// vertices in file order (outline first, then each hole, without the `-` separators) and
// `contour_sizes` the number of vertices of each contour (at least the outline). The result
// visits outline vertices counter-clockwise as given and each hole in the opposite sense, with two
// coincident seam edges per hole. Never fails: problems are issue bits; with kHoleTooFewVertices,
// kHoleNonFinite or kHoleDegenerate on the outline `order` is empty.
SplicedFace splice_holes(std::span<const Vec3> vertices,
                         std::span<const std::uint32_t> contour_sizes);

// The reference parser's conversion of the same `fh` to `f` (each `-` replaced by the last vertex
// of the following hole, the last outline vertex appended at the end), as indices.
std::vector<std::uint32_t> reference_hole_splice(std::span<const std::uint32_t> contour_sizes);

// True when two non-adjacent edges of the closed polygon `order` (indices into `vertices`) cross
// at a single interior point of both, in the projection of the polygon's plane; with the sizes
// of the contours `vertices` holds in turn (outline, holes), also when a seam (an edge between
// two contours) runs through a vertex, or a seam's vertex lies inside an edge (a seam through a
// hole's corner). Coincident seam edges and touching at shared vertices are not crossings.
// O(n²) exact predicates.
bool has_proper_crossing(std::span<const Vec3> vertices, std::span<const std::uint32_t> order,
                         std::span<const std::uint32_t> contour_sizes = {});

}  // namespace mgf::geometry
