// Exact geometric sign predicates: orientation in 2-D and 3-D, and the collinearity and
// coplanarity tests built on them.
//
// Why exact: plain doubles give the wrong sign for 12-76 % of near-degenerate inputs
// (numerics.md §1c), and MGF files are full of them (exactly coplanar integer coordinates, CAD
// midpoints on edges). A wrong sign turns into a false "self-intersecting" or "concave" finding, or
// a hole bridge that crosses an edge.
//
// How (the adaptive scheme of Shewchuk 1997, with our own range handling): each predicate first
// evaluates the determinant in doubles with a forward error bound ((3+16u)u for orient2d,
// (7+56u)u for orient3d, times the permanent). When that cannot certify the sign, it evaluates the
// determinant of the rounded differences exactly with floating-point expansions (Two-Sum /
// Two-Product arithmetic), then adds the first-order effect of the differences' rounding errors,
// each step with its own bound. Only if those fail too is the determinant evaluated exactly from
// the input coordinates, after scaling every coordinate by one power of two, which is exact and
// keeps the products away from overflow and underflow; that is what lets coordinates of 1e-300
// and 1e300 work (the unscaled method fails below ~1e-108 and above ~1e102). If the coordinates of
// one call span more than 2^300, where even scaled products could underflow, a big-integer
// evaluation on the exact binary values decides. The answer is therefore the exact sign of the
// determinant of the given doubles for every finite input.
//
// Contract: inputs must be finite; a non-finite coordinate gives 0 (callers check finiteness
// first and report it). The functions never fail otherwise and allocate only on the big-integer
// path. Every call increments work_counters().predicate_calls; calls the filter cannot decide
// increment exact_fallbacks, those that need the full exact evaluation full_exact_evaluations, and
// those on the big-integer path bigint_fallbacks.
#pragma once

#include "grammar/geometry/vec.hpp"

namespace mgf::geometry {

// Sign of det[b-a; c-a]: +1 when a, b, c turn counter-clockwise (c left of the directed line
// a->b), -1 clockwise, 0 exactly collinear.
int orient2d(Vec2 a, Vec2 b, Vec2 c);

// Sign of det[b-a; c-a; d-a]: +1 when d lies on the side that (b-a)x(c-a) points to (above the
// triangle a, b, c seen counter-clockwise), -1 below, 0 exactly coplanar.
int orient3d(Vec3 a, Vec3 b, Vec3 c, Vec3 d);

// Exactly collinear (all three coordinate projections have orientation 0). Coincident points are
// collinear.
bool collinear(Vec3 a, Vec3 b, Vec3 c);

// Exactly coplanar.
inline bool coplanar(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  return orient3d(a, b, c, d) == 0;
}

// The stages on their own, for the differential tests and the benchmarks (not for the model).
namespace detail {
// Exact expansion evaluation without the filter; `rescale` false reproduces the classic adaptive
// predicate's range limits (products may overflow or underflow).
int orient2d_expansion(Vec2 a, Vec2 b, Vec2 c, bool rescale);
int orient3d_expansion(Vec3 a, Vec3 b, Vec3 c, Vec3 d, bool rescale);
// Big-integer evaluation: exact for every finite input, slowest.
int orient2d_bigint(Vec2 a, Vec2 b, Vec2 c);
int orient3d_bigint(Vec3 a, Vec3 b, Vec3 c, Vec3 d);
}  // namespace detail

}  // namespace mgf::geometry
