// Polygon checks (numerics.md §3.3, T-geom-1, T-geom-2, T-geom-4): Newell normals with inserted
// collinear vertices at large offsets, planarity after transforms and 12-digit round trips,
// degeneracy and slivers, verdicts invariant under scaling, and scaled normalisation.
#include "grammar/geometry/face.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "grammar/geometry/transform.hpp"
#include "grammar/numerics/work_counters.hpp"

namespace mgf::geometry {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return *normalize({n(rng), n(rng), n(rng)});
}

// A regular hexagon in the plane with normal w, with the midpoint of edge 0-1 inserted as vertex
// 1 (the CAD case that makes first-edge normals zero or flipped).
std::vector<Vec3> hexagon_with_midpoint(Vec3 centre, Vec3 w, double size) {
  Vec3 e{1, 0, 0};
  if (std::fabs(w.x) > 0.6) e = {0, 1, 0};
  const Vec3 u = *normalize(cross(e, w)), v = cross(w, u);
  std::vector<Vec3> p;
  for (int i = 0; i < 6; ++i) {
    const double a = kPi / 3 * i;
    p.push_back(centre + size * (std::cos(a) * u + std::sin(a) * v));
  }
  p.insert(p.begin() + 1, centre + 0.5 * ((p[0] - centre) + (p[1] - centre)));
  return p;
}

TEST(ReferenceFanNormal, ZeroForALineOrABowTieWhateverTheUnits) {
  struct Case {
    std::vector<Vec3> base;
    bool zero;
  };
  const Case cases[] = {
      {{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, true},              // a line
      {{{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}}, true},   // a bow tie: halves cancel
      {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, false},  // a square
      {{{0, 0, 0}, {1, 0, 0}, {0.5, 1e-20, 0}}, false},       // thin, but not zero
      {{{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}, true},              // one point
      {{{0, 0, 0}, {1, 0, 0}, {INFINITY, 1, 0}}, false},      // non-finite: not decided
  };
  for (const Case& c : cases) {
    EXPECT_EQ(reference_fan_normal_is_zero(c.base), c.zero);
    // Scaled by 2^±300, where the cross products would under- or overflow unscaled.
    for (int e : {300, -300}) {
      std::vector<Vec3> scaled;
      for (const Vec3& v : c.base) scaled.push_back(std::ldexp(1.0, e) * v);
      EXPECT_EQ(reference_fan_normal_is_zero(scaled), c.zero) << e;
    }
  }
}

TEST(Newell, CollinearStartAtLargeOffsets) {
  std::mt19937_64 rng(1);
  for (double offset : {0.0, 1e3, 1e6}) {
    int wrong = 0;
    double worst = 0;
    for (int i = 0; i < 10000; ++i) {
      const Vec3 w = random_unit(rng);
      const Vec3 c = offset * random_unit(rng);
      const FaceAnalysis f = analyze_face(hexagon_with_midpoint(c, w, 1));
      ASSERT_FALSE(f.issues & kFaceDegenerate);
      const double d = dot(f.normal, w);
      wrong += d <= 0;
      worst = std::fmax(worst, length(cross(f.normal, w)));  // sin of the angle
    }
    EXPECT_EQ(wrong, 0) << offset;
    EXPECT_LE(worst, 1e-9) << offset;
  }
}

TEST(Newell, FirstThreeCollinearIsReportedNotFatal) {
  const std::vector<Vec3> quad{{0, 0, 0}, {0.5, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const FaceAnalysis f = analyze_face(quad);
  EXPECT_TRUE(f.issues & kFaceFirstThreeCollinear);
  EXPECT_FALSE(f.issues & kFaceDegenerate);
  EXPECT_EQ(f.normal, (Vec3{0, 0, 1}));
  EXPECT_DOUBLE_EQ(f.area, 1);
}

std::vector<Vec3> random_quad(std::mt19937_64& rng) {
  // Planar quad with 3-decimal coordinates on z = 0 (the files of numerics.md §1c).
  std::uniform_int_distribution<int> d(-5000, 5000);
  auto c = [&] { return d(rng) / 1000.0; };
  const double x0 = c(), y0 = c();
  return {{x0, y0, 0}, {x0 + 1.5, y0, 0}, {x0 + 1.5 + c() / 10, y0 + 1.25, 0}, {x0, y0 + 1, 0}};
}

TEST(Planarity, TransformedAndReprintedFacesStayQuiet) {
  std::mt19937_64 rng(2);
  const XfProgram rx30(std::vector<XfStep>{{syntax::TransformOption::RotateX, {30, 0, 0}, 0},
                                           {syntax::TransformOption::RotateZ, {17, 0, 0}, 0},
                                           {syntax::TransformOption::Translate, {1e3, -7, 3}, 0}});
  const Transform t = rx30.instance();
  for (int i = 0; i < 20000; ++i) {
    std::vector<Vec3> q = random_quad(rng);
    for (Vec3& p : q) {
      p = t.point(p);
      // The reference writes 12 significant digits; read them back.
      char buf[64];
      for (int k = 0; k < 3; ++k) {
        std::snprintf(buf, sizeof buf, "%.12g", p[k]);
        p[k] = std::strtod(buf, nullptr);
      }
    }
    const FaceAnalysis f = analyze_face(q);
    ASSERT_FALSE(f.issues & kFaceNonPlanar) << i << " " << f.max_plane_distance;
  }
}

TEST(Planarity, LiftedVertexIsFlagged) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 1000; ++i) {
    std::vector<Vec3> q = random_quad(rng);
    Vec3 lo = q[0], hi = q[0];
    for (const Vec3& p : q)
      for (int k = 0; k < 3; ++k) lo[k] = std::fmin(lo[k], p[k]), hi[k] = std::fmax(hi[k], p[k]);
    const double d = length(hi - lo);
    q[2].z += 10 * 1e-6 * d;
    EXPECT_TRUE(analyze_face(q).issues & kFaceNonPlanar);
  }
}

TEST(Degeneracy, ZeroAreaCollinearAndSlivers) {
  const FaceAnalysis line = analyze_face(std::vector<Vec3>{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}});
  EXPECT_TRUE(line.issues & kFaceDegenerate);
  EXPECT_TRUE(line.issues & kFaceCollinear);
  EXPECT_EQ(line.normal, (Vec3{}));
  // Not exactly collinear in binary (0.1 steps), but with an area below rounding: degenerate.
  const FaceAnalysis almost =
      analyze_face(std::vector<Vec3>{{0, 0, 0}, {0.1, 0.1, 0.1}, {0.3, 0.3, 0.3}});
  EXPECT_TRUE(almost.issues & kFaceDegenerate);
  const FaceAnalysis sliver = analyze_face(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0.5, 1e-8, 0}});
  EXPECT_TRUE(sliver.issues & kFaceSliver);
  EXPECT_FALSE(sliver.issues & kFaceDegenerate);
  EXPECT_TRUE(analyze_face(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}}).issues & kFaceTooFewVertices);
  EXPECT_TRUE(analyze_face(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}}).issues &
              kFaceRepeatedVertex);
  EXPECT_TRUE(analyze_face(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {NAN, 1, 0}}).issues &
              kFaceNonFinite);
  EXPECT_TRUE(analyze_face(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {INFINITY, 1, 0}}).issues &
              kFaceNonFinite);
}

TEST(Degeneracy, VerdictsInvariantUnderScaling) {
  std::mt19937_64 rng(4);
  std::vector<std::vector<Vec3>> faces;
  for (int i = 0; i < 300; ++i) {
    std::vector<Vec3> q = random_quad(rng);
    if (i % 3 == 1) q[2].z += 1e-5;                      // non-planar
    if (i % 3 == 2) q[2] = q[1] + 1e-9 * (q[1] - q[0]);  // sliver or degenerate
    faces.push_back(q);
  }
  faces.push_back({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}});
  for (double factor : {0x1p-300, 0x1p300, 1e-6, 1e6, 0x1p-1000, 0x1p900}) {
    for (const auto& f : faces) {
      std::vector<Vec3> s = f;
      for (Vec3& p : s) p = factor * p;
      const FaceAnalysis a = analyze_face(f), b = analyze_face(s);
      // 1e±6 is not exact in binary: allow the sliver/planarity verdicts only to agree, which they
      // do away from their thresholds; powers of two must agree bit for bit.
      EXPECT_EQ(a.issues, b.issues) << factor;
      const double area = a.area * factor * factor;
      if (std::ilogb(factor) == std::log2(factor) && std::isnormal(area)) {
        EXPECT_EQ(b.area, area) << factor;
        EXPECT_EQ(b.normal, a.normal) << factor;
      }
    }
  }
}

TEST(Normalize, EveryBinade) {
  // T-geom-4: 2^k·(3, 4, 0) normalises to (0.6, 0.8, 0) within 2 ulp for k in [-1070, 1020].
  for (int k = -1070; k <= 1020; ++k) {
    const auto n = normalize({std::ldexp(3.0, k), std::ldexp(4.0, k), 0});
    ASSERT_TRUE(n) << k;
    EXPECT_NEAR(n->x, 0.6, 2 * 0x1p-53) << k;
    EXPECT_NEAR(n->y, 0.8, 2 * 0x1p-53) << k;
    EXPECT_EQ(n->z, 0);
  }
  EXPECT_FALSE(normalize({0, 0, 0}));
  EXPECT_FALSE(normalize({INFINITY, 0, 0}));
  EXPECT_FALSE(normalize({NAN, 0, 0}));
  // numerics.md §2 rows 20-21: the reference loses these.
  EXPECT_NEAR(normalize({3e-162, 4e-162, 0})->x, 0.6, 1e-16);
  EXPECT_EQ(*normalize({1e200, 0, 0}), (Vec3{1, 0, 0}));
  EXPECT_DOUBLE_EQ(length({3e200, 4e200, 0}), 5e200);  // within 4 ulp
  EXPECT_EQ(length({0, 0, 0}), 0);
  // Infinite whatever the signs (+inf and -inf must not sum to NaN); NaN is never skipped.
  EXPECT_EQ(length({INFINITY, -INFINITY, 0}), INFINITY);
  EXPECT_EQ(length({-INFINITY, 1, 0}), INFINITY);
  EXPECT_TRUE(std::isnan(length({NAN, 0, 0})));
  EXPECT_TRUE(std::isnan(length({INFINITY, NAN, 0})));
}

TEST(Magnitude, ResolvableLength) {
  EXPECT_EQ(resolvable_length(1e15), 8);  // ulp(1e15) = 0.125
  EXPECT_TRUE(collapses_at(1e-3, 1e15));
  EXPECT_FALSE(collapses_at(1e-5, 1e6));  // ulp(1e6) = 1.2e-10
  EXPECT_EQ(resolvable_length(0), 64 * 0x1p-1074);
  EXPECT_EQ(resolvable_length(1), 64 * 0x1p-52);
}

TEST(FaceWork, Counted) {
  numerics::WorkScope scope;
  analyze_face(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  EXPECT_EQ(scope.delta().face_analyses, 1u);
  EXPECT_EQ(scope.delta().color_evaluations, 0u);
  EXPECT_EQ(scope.delta().tessellations, 0u);
  EXPECT_EQ(scope.delta().transform_builds, 0u);
}

}  // namespace
}  // namespace mgf::geometry
