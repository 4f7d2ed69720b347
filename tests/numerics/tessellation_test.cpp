// Tessellation of the curved primitives (numerics.md §3.1, T-tess-1..3 and 5..6; REFERENCE.md
// §8.4): the reference's face counts, area convergence at the documented O(1/N²) constants (and
// the exact sinc forms for cylinder, ring and cone), the closed-form deviation bounds, outward
// orientation, the local frame for tiny features far from the origin, and the primitive checks.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "grammar/geometry/face.hpp"
#include "grammar/geometry/primitives.hpp"
#include "grammar/numerics/work_counters.hpp"

namespace mgf::geometry {
namespace {

constexpr double kPi = 3.14159265358979323846;

double sinc(double x) {
  return std::sin(x) / x;
}

std::vector<Vec3> face_points(const Mesh& m, std::size_t f) {
  std::vector<Vec3> p;
  for (std::uint32_t i : m.face(f)) p.push_back(m.vertices[i]);
  return p;
}

// Samples a face (triangle or planar quad) on a 17-point-per-side grid, calling fn(point).
template <typename F>
void sample_face(const std::vector<Vec3>& p, F fn) {
  const int k = 16;
  for (int i = 0; i <= k; ++i)
    for (int j = 0; j <= k; ++j) {
      const double u = double(i) / k, v = double(j) / k;
      if (p.size() == 3) {
        if (i + j > k) continue;
        fn((1 - u - v) * p[0] + u * p[1] + v * p[2]);
      } else {
        fn((1 - u) * (1 - v) * p[0] + u * (1 - v) * p[1] + u * v * p[2] + (1 - u) * v * p[3]);
      }
    }
}

const Sphere kSphere{{0, 0, 0}, 1};
const Cylinder kCylinder{{0, 0, 0}, 1, {0, 0, 2}};
const Cone kCone{{0, 0, 0}, 1, {0, 0, 2}, 0.5};  // numerics.md §1a: r 1 -> 0.5, L 2
const Ring kRing{{0, 0, 0}, {0, 0, 1}, 0, 1};
const Torus kTorus{{0, 0, 0}, {0, 0, 1}, 0.6, 1.0};  // R 0.8, a 0.2

TEST(Tessellation, ReferenceFaceCounts) {
  for (int n : {1, 2, 3, 5, 8}) {
    const auto un = static_cast<std::size_t>(n);
    const Mesh s = tessellate(kSphere, n);
    EXPECT_EQ(s.face_count(), 8 * un * un);
    EXPECT_EQ(s.triangle_count(), 8 * un);
    EXPECT_EQ(tessellate(kCylinder, n).face_count(), 4 * un);
    EXPECT_EQ(tessellate(kCylinder, n).triangle_count(), 0u);
    EXPECT_EQ(tessellate(kCone, n).face_count(), 4 * un);
    EXPECT_EQ(tessellate(Cone{{0, 0, 0}, 0, {0, 0, 1}, 1}, n).triangle_count(), 4 * un);
    EXPECT_EQ(tessellate(Cone{{0, 0, 0}, 1, {0, 0, 1}, 0}, n).triangle_count(), 4 * un);
    EXPECT_EQ(tessellate(kRing, n).triangle_count(), 4 * un);
    const Mesh annulus = tessellate(Ring{{0, 0, 0}, {0, 0, 1}, 0.5, 1}, n);
    EXPECT_EQ(annulus.face_count(), 4 * un);
    EXPECT_EQ(annulus.triangle_count(), 0u);
    const Mesh t = tessellate(kTorus, n);
    EXPECT_EQ(t.face_count(), 16 * un * un);
    EXPECT_EQ(t.triangle_count(), 0u);
    const Mesh horn = tessellate(Torus{{0, 0, 0}, {0, 0, 1}, 0, 1}, n);
    EXPECT_EQ(horn.face_count(), 16 * un * un);
    EXPECT_EQ(horn.triangle_count(), 8 * un);
  }
  const Prism cube{{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}, 1};
  EXPECT_EQ(tessellate(cube).face_count(), 6u);
  EXPECT_EQ(tessellate(cube, 64).face_count(), 6u);   // no dependence on N
  EXPECT_EQ(tessellate(kSphere).face_count(), 200u);  // the reference default N = 5
  EXPECT_EQ(tessellate(kTorus).face_count(), 400u);
}

// T-tess-1: e(N) = A_N/A - 1 equals -c/N² within 2 % of c/N², e(N)/e(2N) in [3.9, 4.1]; exact
// forms to 1e-12.
TEST(Tessellation, AreaConvergesAtTheDocumentedRate) {
  struct Case {
    Primitive p;
    double c;
  };
  const Case cases[] = {{kSphere, 5 * kPi * kPi / 96},
                        {kTorus, 7 * kPi * kPi / 192},
                        {Torus{{0, 0, 0}, {0, 0, 1}, 2, 2.5}, 7 * kPi * kPi / 192},
                        {kCylinder, kPi * kPi / 96},
                        {kRing, kPi * kPi / 24}};
  for (const Case& cs : cases) {
    const double exact = surface_area(cs.p);
    double previous = 0;
    for (int n : {4, 8, 16, 32, 64}) {
      const double e = tessellate(cs.p, n).area() / exact - 1;
      const double model = -cs.c / (n * n);
      EXPECT_NEAR(e, model, 0.02 * std::fabs(model)) << n;
      if (previous != 0) {
        EXPECT_GE(previous / e, 3.9) << n;
        EXPECT_LE(previous / e, 4.1) << n;
      }
      previous = e;
    }
  }
  for (int n : {1, 2, 5, 16, 64}) {
    const double h = kPi / (4 * n);
    EXPECT_NEAR(tessellate(kCylinder, n).area() / surface_area(kCylinder), sinc(h), 1e-12);
    EXPECT_NEAR(tessellate(kRing, n).area() / surface_area(kRing), sinc(2 * h), 1e-12);
    const double len = 2, dr = 0.5;
    const double cone = sinc(h) * std::sqrt(len * len + dr * dr * std::cos(h) * std::cos(h)) /
                        std::sqrt(len * len + dr * dr);
    EXPECT_NEAR(tessellate(kCone, n).area() / surface_area(kCone), cone, 1e-12);
  }
}

// T-tess-2: sampled deviation never exceeds the closed-form bound.
TEST(Tessellation, DeviationWithinClosedFormBounds) {
  for (int n : {1, 2, 5, 12, 32}) {
    const double h = kPi / (4 * n);
    const Mesh s = tessellate(kSphere, n);
    double dev = 0;
    for (std::size_t f = 0; f < s.face_count(); ++f)
      sample_face(face_points(s, f), [&](Vec3 p) { dev = std::fmax(dev, 1 - length(p)); });
    EXPECT_LE(dev, std::sin(h) * std::sin(h) * (1 + 1e-9)) << n;
    EXPECT_GE(dev, 0.5 * std::sin(h) * std::sin(h)) << n;  // the bound is tight, not loose
    const Mesh c = tessellate(kCylinder, n);
    dev = 0;
    for (std::size_t f = 0; f < c.face_count(); ++f)
      sample_face(face_points(c, f),
                  [&](Vec3 p) { dev = std::fmax(dev, 1 - std::hypot(p.x, p.y)); });
    EXPECT_LE(dev, (1 - std::cos(h)) * (1 + 1e-9)) << n;
    EXPECT_GE(dev, (1 - std::cos(h)) * (1 - 1e-9)) << n;
  }
}

// Faces point outward for positive radii and inward for negative ones (REFERENCE.md §8.4).
TEST(Tessellation, Orientation) {
  auto outward = [](const Mesh& m, auto centre_of) {
    int bad = 0;
    for (std::size_t f = 0; f < m.face_count(); ++f) {
      const std::vector<Vec3> p = face_points(m, f);
      Vec3 c;
      for (const Vec3& v : p) c = c + (1.0 / static_cast<double>(p.size())) * v;
      bad += dot(newell_vector(p), c - centre_of(c)) <= 0;
    }
    return bad;
  };
  const auto origin = [](Vec3) { return Vec3{}; };
  const auto axis = [](Vec3 c) { return Vec3{0, 0, c.z}; };
  EXPECT_EQ(outward(tessellate(kSphere, 4), origin), 0);
  EXPECT_EQ(outward(tessellate(Sphere{{0, 0, 0}, -1}, 4), origin), 32 * 4);
  EXPECT_EQ(outward(tessellate(kCylinder, 4), axis), 0);
  EXPECT_EQ(outward(tessellate(Cylinder{{0, 0, 0}, -1, {0, 0, 2}}, 4), axis), 16);
  EXPECT_EQ(outward(tessellate(kCone, 4), axis), 0);
  // Torus: outward from the tube's centre circle.
  const auto tube = [](Vec3 c) {
    const double r = std::hypot(c.x, c.y);
    return Vec3{0.8 * c.x / r, 0.8 * c.y / r, 0};
  };
  EXPECT_EQ(outward(tessellate(kTorus, 4), tube), 0);
  EXPECT_EQ(outward(tessellate(Torus{{0, 0, 0}, {0, 0, 1}, -0.6, -1.0}, 4), tube), 256);
  // Ring faces along the centre normal, whatever the normal's direction.
  for (const Vec3 n : {Vec3{0, 0, 1}, Vec3{0, 0, -3}, Vec3{1, 2, 3}, Vec3{-1, 0, 0}}) {
    const Mesh m = tessellate(Ring{{0, 0, 0}, n, 0.5, 1}, 3);
    for (std::size_t f = 0; f < m.face_count(); ++f)
      EXPECT_GT(dot(newell_vector(face_points(m, f)), n), 0);
  }
  // The spec's prism example is the unit cube in the positive octant, faces outward.
  const Mesh cube = tessellate(Prism{{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}, 1});
  EXPECT_EQ(outward(cube, [](Vec3) { return Vec3{0.5, 0.5, 0.5}; }), 0);
  EXPECT_NEAR(cube.area(), 6, 1e-15);
  EXPECT_EQ(cube.extent().hi, (Vec3{1, 1, 1}));
  EXPECT_EQ(cube.extent().lo, (Vec3{0, 0, 0}));
}

TEST(Tessellation, ExactPolesAndClosure) {
  const Mesh s = tessellate(Sphere{{0, 0, 0}, 3}, 5);
  bool north = false, south = false;
  for (const Vec3& v : s.vertices) {
    north |= v == Vec3{0, 0, 3};
    south |= v == Vec3{0, 0, -3};
    // Exactly on the quarter-circle points: no 1e-16 residue at the equator.
    if (v.z == 0) {
      EXPECT_NEAR(std::hypot(v.x, v.y), 3, 4e-16 * 3);
    }
  }
  EXPECT_TRUE(north && south);
  // A frustum's two rings have 4N vertices each: the circle closes on its first vertex.
  EXPECT_EQ(tessellate(kCylinder, 5).vertices.size(), 40u);
}

// T-tess-6: tessellation in the primitive's local frame.
TEST(Tessellation, TinyFeaturesFarFromTheOrigin) {
  const Cylinder far{{1e6, 1e6, 1e6}, 1e-5, {1e6, 1e6, 1e6 + 1e-4}};
  EXPECT_EQ(check_primitive(far) & kPrimitiveErrors, 0u);
  const Mesh m = tessellate(far, 5);
  for (std::size_t f = 0; f < m.face_count(); ++f)
    EXPECT_GT(analyze_face(face_points(m, f)).area, 0);
  EXPECT_NEAR(m.area() / surface_area(far), sinc(kPi / 20), 1e-9);
  // At 1e15 a 1 mm cylinder cannot exist in doubles: a diagnostic, and no zero-area faces.
  const Cylinder lost{{1e15, 1e15, 1e15}, 1e-3, {1e15, 1e15, 1e15 + 1}};
  EXPECT_TRUE(check_primitive(lost) & kPrimCollapses);
  EXPECT_EQ(tessellate(lost).face_count(), 0u);
  EXPECT_TRUE(check_primitive(Sphere{{1e15, 0, 0}, 1e-3}) & kPrimCollapses);
}

TEST(Tessellation, ExtentContainsTheMesh) {
  const std::vector<Primitive> prims = {
      Sphere{{1, 2, 3}, 2}, Cylinder{{0, 0, 0}, 1, {1, 2, 3}}, Cone{{1, 0, 0}, 0.5, {0, 1, 0}, 2},
      Ring{{0, 0, 5}, {1, 1, 0}, 1, 2}, Torus{{0, 0, 0}, {0, 1, 1}, 1, 3}};
  for (const Primitive& p : prims) {
    const Box s = surface_extent(p), m = tessellate(p, 16).extent();
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(s.lo[k], m.lo[k] + 1e-12);
      EXPECT_GE(s.hi[k], m.hi[k] - 1e-12);
      EXPECT_NEAR(s.lo[k], m.lo[k], 0.05);  // and the box is tight (deviation at N = 16)
      EXPECT_NEAR(s.hi[k], m.hi[k], 0.05);
    }
  }
}

TEST(Tessellation, LazyAndCounted) {
  numerics::WorkScope scope;
  const LazyTessellation lazy(kTorus, 5);
  EXPECT_EQ(scope.delta().tessellations, 0u);
  EXPECT_FALSE(lazy.tessellated());
  const Mesh& a = lazy.mesh();
  const Mesh& b = lazy.mesh();
  EXPECT_EQ(&a, &b);
  EXPECT_EQ(scope.delta().tessellations, 1u);
  EXPECT_EQ(scope.delta().faces_tessellated, 400u);
  EXPECT_TRUE(lazy.tessellated());
  // Checks never tessellate.
  check_primitive(kSphere);
  surface_area(kSphere);
  surface_extent(kSphere);
  EXPECT_EQ(scope.delta().tessellations, 1u);
  // Invalid primitives produce nothing and count nothing.
  EXPECT_EQ(tessellate(Sphere{{0, 0, 0}, 0}).face_count(), 0u);
  EXPECT_EQ(scope.delta().tessellations, 1u);
}

TEST(Tessellation, DivisionsForDeviation) {
  // numerics.md §1a, "N needed for a target".
  EXPECT_EQ(divisions_for_deviation(kCylinder, 1e-2), 6);
  EXPECT_EQ(divisions_for_deviation(kCylinder, 1e-3), 18);
  EXPECT_EQ(divisions_for_deviation(kCylinder, 1e-4), 56);
  EXPECT_EQ(divisions_for_deviation(kSphere, 1e-2), 8);
  EXPECT_EQ(divisions_for_deviation(kSphere, 1e-3), 25);
  EXPECT_EQ(divisions_for_deviation(kSphere, 1e-4), 79);
  EXPECT_EQ(divisions_for_deviation(kSphere, 0), kMaxDivisions);
  EXPECT_EQ(divisions_for_deviation(Prism{}, 1e-3), 1);
}

// numerics.md §2 rows 19-29 and REFERENCE.md §7.
TEST(PrimitiveChecks, HardCases) {
  EXPECT_TRUE(check_primitive(Sphere{{0, 0, 0}, 0}) & kPrimZeroRadius);
  EXPECT_EQ(check_primitive(Sphere{{0, 0, 0}, -1}), kPrimInward);
  EXPECT_TRUE(check_primitive(Sphere{{0, 0, 0}, 1e-7}) & kPrimReferenceRounds);
  EXPECT_FALSE(check_primitive(Sphere{{0, 0, 0}, 1e-7}) & kPrimitiveErrors);  // not unit-dependent
  EXPECT_TRUE(check_primitive(Sphere{{NAN, 0, 0}, 1}) & kPrimNonFinite);
  EXPECT_TRUE(check_primitive(Cylinder{{0, 0, 0}, 1, {0, 0, 0}}) & kPrimCoincidentEnds);
  EXPECT_TRUE(check_primitive(Cylinder{{0, 0, 0}, 0, {0, 0, 1}}) & kPrimZeroRadius);
  EXPECT_TRUE(check_primitive(Cone{{0, 0, 0}, 0, {0, 0, 1}, 0}) & kPrimZeroRadius);
  EXPECT_TRUE(check_primitive(Cone{{0, 0, 0}, 1, {0, 0, 1}, -1}) & kPrimRadiusSigns);
  EXPECT_EQ(check_primitive(Cone{{0, 0, 0}, -1, {0, 0, 1}, -2}), kPrimInward);
  EXPECT_TRUE(check_primitive(Cone{{0, 0, 0}, 1e-7, {0, 0, 1}, 1}) & kPrimNearApex);
  EXPECT_EQ(check_primitive(Cone{{0, 0, 0}, 1, {0, 0, 1}, 1.0000000001}), 0u);
  EXPECT_TRUE(check_primitive(Cone{{0, 0, 0}, 1, {0, 0, 1e-7}, 1}) & kPrimShortAxis);
  // A cone axis longer than 1.3e154: its squared length overflows, which used to lose it.
  const Cone long_cone{{0, 0, -1e155}, 1e150, {0, 0, 1e155}, 2e150};
  EXPECT_EQ(check_primitive(long_cone), 0u);
  const Mesh long_mesh = tessellate(long_cone);
  EXPECT_EQ(long_mesh.face_count(), 20u);
  EXPECT_NEAR(long_mesh.area() / surface_area(long_cone), 1, 0.01);
  // Cone ends 1e-300 apart are a short axis, not an illegal cone.
  EXPECT_FALSE(check_primitive(Cone{{0, 0, 0}, 1e-300, {0, 0, 1e-300}, 2e-300}) & kPrimitiveErrors);
  EXPECT_TRUE(check_primitive(Ring{{0, 0, 0}, {0, 0, 0}, 0, 1}) & kPrimMissingNormal);
  EXPECT_TRUE(check_primitive(Ring{{0, 0, 0}, {0, 0, 1}, 1, 1}) & kPrimBadRadii);
  EXPECT_TRUE(check_primitive(Ring{{0, 0, 0}, {0, 0, 1}, -0.1, 1}) & kPrimBadRadii);
  // Torus rules (REFERENCE.md §7.8 [verified]).
  for (auto [a, b] : {std::pair{1.0, 2.0}, {-1.0, -2.0}, {0.0, 2.0}, {0.0, -2.0}})
    EXPECT_FALSE(check_primitive(Torus{{0, 0, 0}, {0, 0, 1}, a, b}) & kPrimitiveErrors) << a << b;
  for (auto [a, b] : {std::pair{0.0, 0.0}, {2.0, 1.0}, {1.0, -2.0}, {-1.0, 2.0}, {1.0, 1.0}})
    EXPECT_TRUE(check_primitive(Torus{{0, 0, 0}, {0, 0, 1}, a, b}) & kPrimitiveErrors) << a << b;
  EXPECT_TRUE(check_primitive(Torus{{0, 0, 0}, {0, 0, 1}, 0.9999999, 1}) & kPrimThinTorus);
  EXPECT_TRUE(check_primitive(Torus{{0, 0, 0}, {0, 0, 0}, 1, 2}) & kPrimMissingNormal);
  EXPECT_TRUE(check_primitive(Prism{{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, 1}) & kPrimDegenerateBase);
  EXPECT_TRUE(check_primitive(Prism{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, 0}) & kPrimZeroLength);
  EXPECT_TRUE(check_primitive(Prism{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0.1}, {0, 1, 0}}, 1}) &
              kPrimNonPlanarBase);
  EXPECT_EQ(check_primitive(Prism{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, -1}), kPrimInward);
}

// Scaling a whole scene by 2^±300 gives the same verdicts (except the reference-portability note,
// which is about absolute sizes by definition).
TEST(PrimitiveChecks, ScaleInvariant) {
  const std::vector<Primitive> prims = {Sphere{{1, 2, 3}, 0.5},
                                        Sphere{{1e6, 0, 0}, 1e-5},
                                        Cylinder{{0, 0, 0}, 1, {1e-7, 0, 0}},
                                        Cone{{0, 0, 0}, 1e-7, {0, 0, 1}, 1},
                                        Torus{{0, 0, 0}, {0, 0, 1}, 0.9999999, 1},
                                        Ring{{5, 5, 5}, {0, 1, 0}, 0.25, 0.5},
                                        Cone{{1e15, 0, 0}, 1e-3, {1e15, 0, 1}, 1e-3},
                                        Prism{{{0, 0, 0}, {1, 0, 0}, {1, 1, 1e-7}, {0, 1, 0}}, 2}};
  for (int k : {-300, 300}) {
    const double f = std::ldexp(1.0, k);
    for (const Primitive& p : prims) {
      Primitive q = p;
      std::visit(
          [f](auto& x) {
            if constexpr (requires { x.center; }) x.center = f * x.center;
            if constexpr (requires { x.p1; }) x.p1 = f * x.p1, x.p2 = f * x.p2;
            if constexpr (requires { x.radius; }) x.radius *= f;
            if constexpr (requires { x.r1; }) x.r1 *= f, x.r2 *= f;
            if constexpr (requires { x.rmin; }) x.rmin *= f, x.rmax *= f;
            if constexpr (requires { x.base; }) {
              for (Vec3& v : x.base) v = f * v;
              x.length *= f;
            }
          },
          q);
      EXPECT_EQ(check_primitive(p) & ~kPrimReferenceRounds,
                check_primitive(q) & ~kPrimReferenceRounds)
          << k << " " << p.index();
    }
  }
}

}  // namespace
}  // namespace mgf::geometry
