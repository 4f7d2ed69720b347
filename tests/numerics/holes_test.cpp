// fh hole splicing (numerics.md §3.3, T-geom-3; §2 row 31): for 1e4 random simple outlines with
// 1-5 disjoint holes in any vertex order, the spliced polygon has no proper crossing under exact
// orient2d and the right area; the reference's splice of the two-hole example crosses itself.
#include "grammar/geometry/holes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "grammar/geometry/face.hpp"
#include "grammar/geometry/predicates.hpp"
#include "grammar/geometry/transform.hpp"
#include "grammar/numerics/work_counters.hpp"

namespace mgf::geometry {
namespace {

constexpr double kPi = 3.14159265358979323846;

double polygon_area(const std::vector<Vec3>& v, const std::vector<std::uint32_t>& order) {
  std::vector<Vec3> p;
  for (std::uint32_t i : order) p.push_back(v[i]);
  return length(newell_vector(p)) / 2;
}

struct Scene {
  std::vector<Vec3> vertices;
  std::vector<std::uint32_t> sizes;
  double expected_area = 0;
};

// A star-shaped outline (counter-clockwise) around the origin with vertices at radius >= 1.05 no
// more than 54° apart (so every edge stays outside radius 0.93),
// with holes: small polygons in disjoint cells inside the unit disc, in random orientation and
// starting vertex, then the whole face moved into a random plane.
Scene random_scene(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  Scene s;
  const int n = 12 + static_cast<int>(u(rng) * 16);
  std::vector<Vec3> outline;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * (i + 0.8 * u(rng)) / n;
    const double r = 1.05 + u(rng);
    outline.push_back({r * std::cos(a), r * std::sin(a), 0});
  }
  s.vertices = outline;
  s.sizes.push_back(static_cast<std::uint32_t>(n));
  s.expected_area = polygon_area(outline, [&] {
    std::vector<std::uint32_t> o(outline.size());
    std::iota(o.begin(), o.end(), 0u);
    return o;
  }());
  // Holes of radius <= 0.2 centred on a 3x3 grid of step 0.45: disjoint, and within radius 0.84.
  const int holes = 1 + static_cast<int>(u(rng) * 5);
  std::vector<int> cells(9);
  std::iota(cells.begin(), cells.end(), 0);
  std::shuffle(cells.begin(), cells.end(), rng);
  for (int h = 0; h < holes; ++h) {
    const double cx = -0.45 + 0.45 * (cells[h] % 3), cy = -0.45 + 0.45 * (cells[h] / 3);
    const int m = 3 + static_cast<int>(u(rng) * 6);
    std::vector<Vec3> hole;
    for (int i = 0; i < m; ++i) {
      const double a = 2 * kPi * (i + 0.7 * u(rng)) / m;
      const double r = 0.05 + 0.15 * u(rng);
      hole.push_back({cx + r * std::cos(a), cy + r * std::sin(a), 0});
    }
    std::vector<std::uint32_t> o(hole.size());
    std::iota(o.begin(), o.end(), 0u);
    s.expected_area -= polygon_area(hole, o);
    if (u(rng) < 0.5) std::reverse(hole.begin(), hole.end());  // clockwise, as the spec wants
    std::rotate(hole.begin(), hole.begin() + static_cast<std::ptrdiff_t>(u(rng) * m), hole.end());
    s.vertices.insert(s.vertices.end(), hole.begin(), hole.end());
    s.sizes.push_back(static_cast<std::uint32_t>(m));
  }
  if (u(rng) < 0.5) {
    const XfProgram p(std::vector<XfStep>{
        {syntax::TransformOption::RotateX, {360 * u(rng), 0, 0}, 0},
        {syntax::TransformOption::RotateY, {360 * u(rng), 0, 0}, 0},
        {syntax::TransformOption::Translate, {100 * u(rng), -50 * u(rng), 7}, 0}});
    const Transform t = p.instance();
    for (Vec3& v : s.vertices) v = t.point(v);
  }
  return s;
}

TEST(HoleSplice, RandomFacesNeverCross) {
  std::mt19937_64 rng(42);
  int reversed = 0;
  for (int i = 0; i < 10000; ++i) {
    const Scene s = random_scene(rng);
    const SplicedFace f = splice_holes(s.vertices, s.sizes);
    ASSERT_EQ(f.issues & kHoleErrors, 0u) << i;
    reversed += (f.issues & kHoleReversed) != 0;
    ASSERT_FALSE(has_proper_crossing(s.vertices, f.order)) << i;
    // Every vertex is used; each hole adds two seam vertices.
    ASSERT_EQ(f.order.size(), s.vertices.size() + 2 * (s.sizes.size() - 1)) << i;
    std::vector<int> seen(s.vertices.size(), 0);
    for (std::uint32_t v : f.order) seen[v]++;
    for (int c : seen) ASSERT_GE(c, 1);
    // The seams are traversed both ways, so the Newell area is outline minus holes.
    EXPECT_NEAR(polygon_area(s.vertices, f.order), s.expected_area, 1e-9 * s.expected_area) << i;
  }
  EXPECT_GT(reversed, 1000);  // half the holes were given counter-clockwise
}

// The two-hole case of numerics.md §2 row 31: holes listed like the outline (counter-clockwise
// after reversal by the writer, i.e. clockwise as required), side by side.
Scene two_holes() {
  Scene s;
  s.vertices = {{0, 0, 0}, {10, 0, 0}, {10, 4, 0}, {0, 4, 0},   // outline o1..o4
                {1, 1, 0}, {1, 3, 0},  {3, 3, 0},  {3, 1, 0},   // hole a (clockwise)
                {6, 1, 0}, {6, 3, 0},  {8, 3, 0},  {8, 1, 0}};  // hole b (clockwise)
  s.sizes = {4, 4, 4};
  s.expected_area = 40 - 4 - 4;
  return s;
}

// The reference's seam from the outline's last vertex (0, 10) to the hole's last (6, 4) runs
// through the hole's corner (4, 6) and on inside the hole: no two edges cross properly, but the
// polygon touches itself there (found by review: only the same face rotated 30° was reported,
// where rounding made the touch a crossing). With the hole listed from another corner, the
// seam reaches it from outside.
TEST(HoleSplice, AReferenceSeamThroughAHoleCornerCrosses) {
  const std::vector<std::uint32_t> sizes = {4, 4};
  const std::vector<std::uint32_t> ref = reference_hole_splice(sizes);
  const std::vector<Vec3> through = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0},
                                     {4, 4, 0}, {4, 6, 0},  {6, 6, 0},   {6, 4, 0}};
  EXPECT_TRUE(has_proper_crossing(through, ref, sizes));
  const std::vector<Vec3> clear = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0},
                                   {6, 4, 0}, {4, 4, 0},  {4, 6, 0},   {6, 6, 0}};
  EXPECT_FALSE(has_proper_crossing(clear, ref, sizes));
  // Without the contours no edge is known for a seam: only proper crossings count.
  EXPECT_FALSE(has_proper_crossing(through, ref));
}

// (Found by review.) A seam that runs along a hole's edge and on through its corner into the
// hole is one; an outline that touches itself, with a clean seam, is not the seam's fault.
TEST(HoleSplice, SeamsAlongHoleEdgesAndOutlinesThatTouch) {
  const std::vector<std::uint32_t> sizes = {4, 4};
  const std::vector<std::uint32_t> ref = reference_hole_splice(sizes);
  // The seam from (-10, 0) to (6, 0) runs along the hole's bottom edge (-4, 0)-(-2, 0), then
  // through the hole from its corner (-2, 0).
  const std::vector<Vec3> along = {{-10, -10, 0}, {10, -10, 0}, {10, 10, 0}, {-10, 0, 0},
                                   {-4, 0, 0},    {-2, 0, 0},   {6, 4, 0},   {6, 0, 0}};
  EXPECT_TRUE(has_proper_crossing(along, ref, sizes));
  // An outline whose notch touches its own bottom edge at (0, 0); the hole's seam from the
  // outline's last vertex (-10, 10) to (-6, 6) is clean.
  const std::vector<std::uint32_t> notch_sizes = {7, 4};
  const std::vector<Vec3> notch = {{-10, 0, 0}, {10, 0, 0},  {10, 10, 0},  {1, 10, 0},
                                   {0, 0, 0},   {-1, 10, 0}, {-10, 10, 0}, {-6, 4, 0},
                                   {-4, 4, 0},  {-4, 6, 0},  {-6, 6, 0}};
  EXPECT_FALSE(has_proper_crossing(notch, reference_hole_splice(notch_sizes), notch_sizes));
}

TEST(HoleSplice, ReferenceSpliceOfTwoHolesCrosses) {
  const Scene s = two_holes();
  const std::vector<std::uint32_t> ref = reference_hole_splice(s.sizes);
  EXPECT_EQ(ref, (std::vector<std::uint32_t>{0, 1, 2, 3, 7, 4, 5, 6, 7, 11, 8, 9, 10, 11, 3}));
  EXPECT_TRUE(has_proper_crossing(s.vertices, ref));
  const SplicedFace ours = splice_holes(s.vertices, s.sizes);
  EXPECT_EQ(ours.issues, 0u);
  EXPECT_FALSE(has_proper_crossing(s.vertices, ours.order));
  EXPECT_DOUBLE_EQ(polygon_area(s.vertices, ours.order), s.expected_area);
  // One hole: the reference's splice is a correct single seam, where the seam from the outline's
  // last vertex reaches the hole's last from outside: (0, 4) to (1, 3), its top-left corner.
  // To (3, 1), its opposite corner, it would run through (1, 3) and across the hole.
  const std::vector<std::uint32_t> one{4, 4};
  std::vector<Vec3> corner = {s.vertices.begin(), s.vertices.begin() + 8};
  EXPECT_TRUE(has_proper_crossing(corner, reference_hole_splice(one), one));
  std::rotate(corner.begin() + 4, corner.begin() + 6, corner.begin() + 8);  // 3 3, 3 1, 1 1, 1 3
  EXPECT_FALSE(has_proper_crossing(corner, reference_hole_splice(one), one));
}

TEST(HoleSplice, InvalidInput) {
  Scene s = two_holes();
  // A hole outside the outline.
  std::vector<Vec3> v = s.vertices;
  for (int i = 8; i < 12; ++i) v[static_cast<std::size_t>(i)].x += 20;
  EXPECT_TRUE(splice_holes(v, s.sizes).issues & kHoleOutside);
  // A hole crossing the outline.
  v = s.vertices;
  v[10] = {12, 3, 0};
  EXPECT_TRUE(splice_holes(v, s.sizes).issues & kHoleContoursCross);
  // Holes crossing each other.
  v = s.vertices;
  v[6] = {7, 3, 0};
  EXPECT_TRUE(splice_holes(v, s.sizes).issues & kHoleContoursCross);
  // A hole inside another hole.
  v = s.vertices;
  for (std::size_t i = 8; i < 12; ++i) v[i] = 0.25 * (v[i] - Vec3{7, 2, 0}) + Vec3{2, 2, 0};
  EXPECT_TRUE(splice_holes(v, s.sizes).issues & kHoleOutside);
  const std::vector<std::uint32_t> bad_sizes{4, 2, 4};
  EXPECT_TRUE(splice_holes(s.vertices, bad_sizes).issues & kHoleTooFewVertices);
  v = s.vertices;
  v[0].x = NAN;
  EXPECT_TRUE(splice_holes(v, s.sizes).issues & kHoleNonFinite);
  v = s.vertices;
  v[2] = {20, 0, 0};
  v[3] = {30, 0, 0};
  EXPECT_TRUE(splice_holes(v, std::vector<std::uint32_t>{4}).issues & kHoleDegenerate);
  // Counter-clockwise holes are accepted, reported and spliced reversed.
  v = s.vertices;
  std::reverse(v.begin() + 4, v.begin() + 8);
  const SplicedFace r = splice_holes(v, s.sizes);
  EXPECT_TRUE(r.issues & kHoleReversed);
  EXPECT_FALSE(has_proper_crossing(v, r.order));
}

// The verdicts are about the shape: the same face at any power-of-two scale the doubles hold,
// and across the whole double range, gives the same splice and the same issues (at 1e200 the
// hole's area, 1e400, overflowed into "no area"; at 1e-200 the outline's normal underflowed).
TEST(HoleSplice, EveryScale) {
  const Scene s = two_holes();
  const SplicedFace unit = splice_holes(s.vertices, s.sizes);
  ASSERT_EQ(unit.issues, 0u);
  std::vector<Vec3> touching = s.vertices;
  touching[10] = {touching[2].x, touching[10].y, 0};  // a hole vertex on the outline's edge
  ASSERT_TRUE(splice_holes(touching, s.sizes).issues & kHoleContoursCross);
  for (int k : {-1000, -700, -600, -300, -2, 2, 300, 500, 600, 700, 1000}) {
    SCOPED_TRACE(k);
    auto scaled = [k](std::vector<Vec3> v) {
      for (Vec3& p : v) p = {std::ldexp(p.x, k), std::ldexp(p.y, k), std::ldexp(p.z, k)};
      return v;
    };
    const SplicedFace r = splice_holes(scaled(s.vertices), s.sizes);
    EXPECT_EQ(r.issues, 0u);
    EXPECT_EQ(r.order, unit.order);
    EXPECT_TRUE(splice_holes(scaled(touching), s.sizes).issues & kHoleContoursCross);
  }
  // Wider than the doubles: x from -1.5e308 to 1e308.
  std::vector<Vec3> wide = s.vertices;
  for (Vec3& p : wide) p = {(p.x - 6) * 2.5e307, (p.y - 4) * 2.5e307, 0};
  const SplicedFace w = splice_holes(wide, s.sizes);
  EXPECT_EQ(w.issues, 0u);
  EXPECT_EQ(w.order, unit.order);
}

// The crossing test against every pair of edges compared directly, on random polygons of a
// small grid (so that edges touch, overlap and cross in every way, and boxes meet at an edge).
TEST(HoleSplice, ProperCrossingsAsEveryPairFinds) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> coordinate(0, 4), size(4, 24);
  int crossing = 0;
  for (int t = 0; t < 5000; ++t) {
    std::vector<Vec3> v(static_cast<std::size_t>(size(rng)));
    for (Vec3& p : v) p = {double(coordinate(rng)), double(coordinate(rng)), 0};
    v[0] = {0, 0, 0}, v[1] = {4, 0, 0}, v[2] = {4, 4, 0};  // a normal the plane keeps
    std::vector<std::uint32_t> order(v.size());
    std::iota(order.begin(), order.end(), 0u);
    if (length(newell_vector(v)) == 0) continue;  // no plane to look in: not tested there
    bool expected = false;
    const std::size_t n = v.size();
    const auto at = [&](std::size_t i) { return Vec2{v[i % n][0], v[i % n][1]}; };
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 2; j < n; ++j) {
        if (i == 0 && j == n - 1) continue;
        const int o1 = orient2d(at(i), at(i + 1), at(j)),
                  o2 = orient2d(at(i), at(i + 1), at(j + 1));
        const int o3 = orient2d(at(j), at(j + 1), at(i)),
                  o4 = orient2d(at(j), at(j + 1), at(i + 1));
        expected |= o1 * o2 < 0 && o3 * o4 < 0;
      }
    crossing += expected;
    ASSERT_EQ(has_proper_crossing(v, order), expected) << t;
  }
  EXPECT_GT(crossing, 1000);
  EXPECT_LT(crossing, 4900);
}

// Hundreds of holes (about as many as fit in one logical line of Radiance's parser): edges far
// apart are never compared exactly, so the work grows with the edges, not with their square
// (comparing every pair took 2.2 million predicates here).
TEST(HoleSplice, ManyHolesCostAboutTheirEdges) {
  constexpr int kHoles = 200;
  Scene s;
  s.vertices = {{0, 0, 0}, {3.0 * kHoles + 1, 0, 0}, {3.0 * kHoles + 1, 4, 0}, {0, 4, 0}};
  s.sizes = {4};
  for (int i = 0; i < kHoles; ++i) {
    const double x = 3.0 * i + 1;
    for (const auto& [dx, dy] : {std::pair{0, 1}, {0, 2}, {1, 2}, {1, 1}})  // clockwise
      s.vertices.push_back({x + dx, double(dy), 0});
    s.sizes.push_back(4);
  }
  numerics::WorkScope scope;
  const SplicedFace f = splice_holes(s.vertices, s.sizes);
  const std::uint64_t predicates = scope.delta().predicate_calls;
  EXPECT_EQ(f.issues, 0u);
  EXPECT_FALSE(has_proper_crossing(s.vertices, f.order));
  EXPECT_DOUBLE_EQ(polygon_area(s.vertices, f.order), 4 * (3.0 * kHoles + 1) - kHoles);
  EXPECT_LT(predicates, 100u * s.vertices.size()) << predicates;
}

TEST(HoleSplice, Counted) {
  const Scene s = two_holes();
  numerics::WorkScope scope;
  splice_holes(s.vertices, s.sizes);
  EXPECT_EQ(scope.delta().hole_splices, 1u);
  EXPECT_GT(scope.delta().predicate_calls, 0u);
}

}  // namespace
}  // namespace mgf::geometry
