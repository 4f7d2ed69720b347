// Exact predicates against exact rationals (numerics.md §3.3, T-pred-1..3): 1e5 generated cases
// per near-degenerate family must agree with GMP, for coordinates scaled by 2^k over the whole
// double range too. The plain-double rate of wrong signs is recorded as a test property (for the
// document), not asserted.
#include "grammar/geometry/predicates.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "grammar/numerics/work_counters.hpp"

namespace mgf::geometry {
namespace {

constexpr int kCases = 100000;

int exact_orient3d(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  auto q = [](double v) { return mpq_class(v); };  // exact conversion
  const mpq_class m00 = q(b.x) - q(a.x), m01 = q(b.y) - q(a.y), m02 = q(b.z) - q(a.z);
  const mpq_class m10 = q(c.x) - q(a.x), m11 = q(c.y) - q(a.y), m12 = q(c.z) - q(a.z);
  const mpq_class m20 = q(d.x) - q(a.x), m21 = q(d.y) - q(a.y), m22 = q(d.z) - q(a.z);
  const mpq_class det =
      m00 * (m11 * m22 - m12 * m21) - m01 * (m10 * m22 - m12 * m20) + m02 * (m10 * m21 - m11 * m20);
  return sgn(det);
}

int exact_orient2d(Vec2 a, Vec2 b, Vec2 c) {
  auto q = [](double v) { return mpq_class(v); };
  const mpq_class det =
      (q(b.x) - q(a.x)) * (q(c.y) - q(a.y)) - (q(b.y) - q(a.y)) * (q(c.x) - q(a.x));
  return sgn(det);
}

int naive_orient3d(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  const double v = dot(cross(b - a, c - a), d - a);
  return (v > 0) - (v < 0);
}

int naive_orient2d(Vec2 a, Vec2 b, Vec2 c) {
  const double v = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  return (v > 0) - (v < 0);
}

struct Quad {
  Vec3 a, b, c, d;
};

// The five families of numerics.md §1c.
class Families {
 public:
  explicit Families(unsigned seed) : rng_(seed) {}

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  Vec3 point(double lo = -1, double hi = 1) {
    return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)};
  }
  double jitter(double v, int ulps) {
    const int k = std::uniform_int_distribution<int>(-ulps, ulps)(rng_);
    for (int i = 0; i < std::abs(k); ++i) v = std::nextafter(v, k > 0 ? INFINITY : -INFINITY);
    return v;
  }
  Vec3 jitter(Vec3 p, int ulps) {
    return {jitter(p.x, ulps), jitter(p.y, ulps), jitter(p.z, ulps)};
  }

  Quad random() { return {point(), point(), point(), point()}; }
  Quad near_coplanar(double offset) {
    const Vec3 o{offset, offset, offset};
    const Vec3 a = o + point(), b = o + point(), c = o + point();
    const double s = uniform(-1, 2), t = uniform(-1, 2);
    return {a, b, c, jitter(a + s * (b - a) + t * (c - a), 2)};
  }
  Quad integer_coplanar() {
    auto i = [&](std::int64_t lo, std::int64_t hi) {
      return static_cast<double>(std::uniform_int_distribution<std::int64_t>(lo, hi)(rng_));
    };
    // Every coordinate below 2^30 in magnitude; the products of differences need ~61 bits.
    const std::int64_t r = std::int64_t{1} << 29;
    const Vec3 a{i(-r, r), i(-r, r), i(-r, r)};
    const Vec3 u{i(-32768, 32768), i(-32768, 32768), i(-32768, 32768)};
    const Vec3 v{i(-32768, 32768), i(-32768, 32768), i(-32768, 32768)};
    const double s = i(-8192, 8192), t = i(-8192, 8192);
    Quad q{a, a + u, a + v, a + s * u + t * v};
    std::vector<Vec3*> p{&q.a, &q.b, &q.c, &q.d};
    std::shuffle(p.begin(), p.end(), rng_);
    return {*p[0], *p[1], *p[2], *p[3]};
  }
  Quad collinear_triple() {
    const Vec3 a = point(), c = point();
    const double t = uniform(-1, 2);
    return {a, jitter(a + t * (c - a), 1), c, point()};
  }

  std::vector<std::pair<std::string, std::function<Quad()>>> all() {
    return {{"random", [this] { return random(); }},
            {"near_coplanar_2ulp", [this] { return near_coplanar(0); }},
            {"near_coplanar_1e3", [this] { return near_coplanar(1e3); }},
            {"integer_coplanar_2^30", [this] { return integer_coplanar(); }},
            {"collinear_triple_1ulp", [this] { return collinear_triple(); }}};
  }

 private:
  std::mt19937_64 rng_;
};

TEST(Orient3d, AgreesWithExactRationalsOnEveryFamily) {
  Families gen(20240601);
  for (auto& [name, make] : gen.all()) {
    int wrong = 0, naive_wrong = 0, zero = 0;
    for (int i = 0; i < kCases; ++i) {
      const Quad q = make();
      const int truth = exact_orient3d(q.a, q.b, q.c, q.d);
      wrong += orient3d(q.a, q.b, q.c, q.d) != truth;
      naive_wrong += naive_orient3d(q.a, q.b, q.c, q.d) != truth;
      zero += truth == 0;
    }
    EXPECT_EQ(wrong, 0) << name;
    ::testing::Test::RecordProperty("naive_wrong_percent_" + name,
                                    std::to_string(100.0 * naive_wrong / kCases));
    ::testing::Test::RecordProperty("exact_zero_percent_" + name,
                                    std::to_string(100.0 * zero / kCases));
  }
}

// The adaptive stages decide almost every case above, so the full exact stages get their own
// differential test: expansions (with rescaling) and big integers alone, on every family.
TEST(Orient3d, ExactStagesAloneAgreeWithRationals) {
  Families gen(123);
  for (auto& [name, make] : gen.all()) {
    int wrong_expansion = 0, wrong_bigint = 0;
    for (int i = 0; i < kCases / 10; ++i) {
      const Quad q = make();
      const int truth = exact_orient3d(q.a, q.b, q.c, q.d);
      wrong_expansion += detail::orient3d_expansion(q.a, q.b, q.c, q.d, true) != truth;
      wrong_bigint += detail::orient3d_bigint(q.a, q.b, q.c, q.d) != truth;
    }
    EXPECT_EQ(wrong_expansion, 0) << name;
    EXPECT_EQ(wrong_bigint, 0) << name;
  }
}

TEST(Orient3d, ExactlyCoplanarWithInexactDifferencesReachesTheFullStage) {
  // Points on the plane z = 0.1·x + 0.3·y with decimal coordinates: differences are inexact and
  // the determinant is rarely exactly 0; whichever it is, the sign must be the rational one.
  std::mt19937_64 rng(8);
  std::uniform_int_distribution<int> d(-1000, 1000);
  numerics::WorkScope scope;
  for (int i = 0; i < 20000; ++i) {
    auto p = [&] {
      const double x = d(rng) / 100.0, y = d(rng) / 100.0;
      return Vec3{x, y, 0.1 * x + 0.3 * y};
    };
    const Vec3 a = p(), b = p(), c = p(), e = p();
    ASSERT_EQ(orient3d(a, b, c, e), exact_orient3d(a, b, c, e));
  }
  EXPECT_GT(scope.delta().full_exact_evaluations, 0u);
}

TEST(Orient2d, AgreesWithExactRationalsOnEveryFamily) {
  Families gen(77);
  auto v2 = [](Vec3 p) { return Vec2{p.x, p.y}; };
  std::vector<std::pair<std::string, std::function<std::array<Vec2, 3>()>>> families = {
      {"random",
       [&] {
         return std::array{v2(gen.point()), v2(gen.point()), v2(gen.point())};
       }},
      {"near_collinear_2ulp",
       [&] {
         const Vec2 a = v2(gen.point()), b = v2(gen.point());
         const double t = gen.uniform(-1, 2);
         const Vec2 c{gen.jitter(a.x + t * (b.x - a.x), 2), gen.jitter(a.y + t * (b.y - a.y), 2)};
         return std::array{a, b, c};
       }},
      {"near_collinear_1e3",
       [&] {
         const Vec2 a{1e3 + gen.uniform(-1, 1), 1e3 + gen.uniform(-1, 1)};
         const Vec2 b{1e3 + gen.uniform(-1, 1), 1e3 + gen.uniform(-1, 1)};
         const double t = gen.uniform(-1, 2);
         const Vec2 c{gen.jitter(a.x + t * (b.x - a.x), 2), gen.jitter(a.y + t * (b.y - a.y), 2)};
         return std::array{a, b, c};
       }},
      {"integer_near_collinear_2^30", [&] {
         // a, a + g·w and a + t·w + e with a small direction w, large multiples and e one unit
         // off the line or zero: coordinates below 2^30, products of differences of ~56 bits.
         const Quad q = gen.integer_coplanar();
         const Vec2 a = v2(q.a),
                    w{std::round(gen.uniform(-64, 64)), std::round(gen.uniform(-64, 64))};
         const double g = std::round(gen.uniform(-4e6, 4e6)),
                      t = std::round(gen.uniform(-4e6, 4e6));
         const double e = std::round(gen.uniform(-1.5, 1.5));
         return std::array{a, Vec2{a.x + g * w.x, a.y + g * w.y},
                           Vec2{a.x + t * w.x, a.y + t * w.y + e}};
       }}};
  for (auto& [name, make] : families) {
    int wrong = 0, naive_wrong = 0;
    for (int i = 0; i < kCases; ++i) {
      const auto p = make();
      const int truth = exact_orient2d(p[0], p[1], p[2]);
      wrong += orient2d(p[0], p[1], p[2]) != truth;
      naive_wrong += naive_orient2d(p[0], p[1], p[2]) != truth;
    }
    EXPECT_EQ(wrong, 0) << name;
    ::testing::Test::RecordProperty("naive_wrong_percent_" + name,
                                    std::to_string(100.0 * naive_wrong / kCases));
    int wrong_exact_stages = 0;
    for (int i = 0; i < kCases / 10; ++i) {
      const auto p = make();
      const int truth = exact_orient2d(p[0], p[1], p[2]);
      wrong_exact_stages += detail::orient2d_expansion(p[0], p[1], p[2], true) != truth;
      wrong_exact_stages += detail::orient2d_bigint(p[0], p[1], p[2]) != truth;
    }
    EXPECT_EQ(wrong_exact_stages, 0) << name;
  }
}

Vec3 scaled(Vec3 p, int k) {
  return {std::ldexp(p.x, k), std::ldexp(p.y, k), std::ldexp(p.z, k)};
}

// T-pred-2: coordinates scaled by 2^k, k in [-1000, 1000] step 50. Where the scaling is exact, the
// verdict must be the unscaled one; always, it must be the exact sign of the scaled input.
TEST(Orient3d, SameVerdictsAcrossTheDoubleRange) {
  Families gen(5);
  std::vector<Quad> cases;
  for (int i = 0; i < 2000; ++i)
    cases.push_back(i % 2 ? gen.near_coplanar(0) : gen.integer_coplanar());
  for (int k = -1000; k <= 1000; k += 50) {
    int wrong = 0, changed = 0;
    for (const Quad& q : cases) {
      const Quad s{scaled(q.a, k), scaled(q.b, k), scaled(q.c, k), scaled(q.d, k)};
      if (!is_finite(s.a) || !is_finite(s.b) || !is_finite(s.c) || !is_finite(s.d))
        continue;  // integer coordinates of 2^28 times 2^1000 do not exist as doubles
      const int got = orient3d(s.a, s.b, s.c, s.d);
      wrong += got != exact_orient3d(s.a, s.b, s.c, s.d);
      const bool exact_scaling = scaled(s.a, -k) == q.a && scaled(s.b, -k) == q.b &&
                                 scaled(s.c, -k) == q.c && scaled(s.d, -k) == q.d;
      if (exact_scaling) changed += got != orient3d(q.a, q.b, q.c, q.d);
    }
    EXPECT_EQ(wrong, 0) << "k = " << k;
    EXPECT_EQ(changed, 0) << "k = " << k;
  }
}

TEST(Orient3d, UnscaledExpansionsFailOutsideTheirRange) {
  // Documents why the rescaling exists: the expansion stage without it loses the sign of
  // near-coplanar input at 2^-400 (products underflow) while the public predicate does not.
  Families gen(9);
  int unscaled_wrong = 0, wrong = 0;
  for (int i = 0; i < 2000; ++i) {
    const Quad q = gen.near_coplanar(0);
    const Quad s{scaled(q.a, -400), scaled(q.b, -400), scaled(q.c, -400), scaled(q.d, -400)};
    const int truth = exact_orient3d(s.a, s.b, s.c, s.d);
    unscaled_wrong += detail::orient3d_expansion(s.a, s.b, s.c, s.d, false) != truth;
    wrong += orient3d(s.a, s.b, s.c, s.d) != truth;
  }
  EXPECT_GT(unscaled_wrong, 1000);
  EXPECT_EQ(wrong, 0);
}

TEST(Orient3d, HugeDynamicRangeUsesBigIntegers) {
  // Coordinates of one call spanning far more than 2^300: exact only on the big-integer path.
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> ex(-1000, 1000);
  std::uniform_real_distribution<double> m(-1, 1);
  numerics::WorkScope scope;
  int wrong = 0;
  for (int i = 0; i < 20000; ++i) {
    auto c = [&] { return std::ldexp(m(rng), ex(rng)); };
    Vec3 a{c(), c(), c()}, b{c(), c(), c()}, cc{c(), c(), c()};
    // d on the plane of a, b, c in exact arithmetic is rarely representable; mix exact
    // coplanarity (shared coordinates) with random tiny offsets.
    Vec3 d = i % 3 == 0 ? Vec3{a.x, b.y, 0} : Vec3{c(), c(), c()};
    if (i % 3 == 0) {
      a.z = b.z = cc.z = 0;
      d.z = i % 2 ? 0 : std::ldexp(1.0, -1074);
    }
    wrong += orient3d(a, b, cc, d) != exact_orient3d(a, b, cc, d);
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(scope.delta().bigint_fallbacks, 0u);
}

TEST(Orient3d, AlgebraicProperties) {
  Families gen(11);
  for (int i = 0; i < 20000; ++i) {
    const Quad q = i % 2 ? gen.integer_coplanar() : gen.near_coplanar(0);
    const int s = orient3d(q.a, q.b, q.c, q.d);
    // Swapping two points flips the sign exactly.
    ASSERT_EQ(orient3d(q.b, q.a, q.c, q.d), -s);
    ASSERT_EQ(orient3d(q.a, q.b, q.d, q.c), -s);
    // Multiplying by a power of two changes nothing.
    ASSERT_EQ(orient3d(scaled(q.a, 7), scaled(q.b, 7), scaled(q.c, 7), scaled(q.d, 7)), s);
    if (i % 2) {  // an exact integer translation of integer input changes nothing
      const Vec3 t{12345, -678, 91011};
      ASSERT_EQ(orient3d(q.a + t, q.b + t, q.c + t, q.d + t), s);
    }
  }
}

TEST(Orient2d, RangeAndBigIntegers) {
  const Vec2 a{0, 0}, b{1, 0};
  EXPECT_EQ(orient2d(a, b, {0.5, 1e-300}), 1);
  EXPECT_EQ(orient2d(a, b, {0.5, -5e-324}), -1);
  EXPECT_EQ(orient2d(a, b, {1e300, 0}), 0);
  EXPECT_EQ(orient2d({1e-300, 1e-300}, {2e-300, 2e-300}, {3e-300, 3e-300}), 0);
  EXPECT_EQ(orient2d({1e300, 1e300}, {-1e300, 1e300}, {0, -1e300}), 1);
  EXPECT_EQ(orient2d({NAN, 0}, b, a), 0);
  EXPECT_EQ(detail::orient2d_bigint({0, 0}, {1e300, 1e-300}, {1e-300, 1e300}), 1);
}

TEST(Collinear, Exact) {
  EXPECT_TRUE(collinear({0, 0, 0}, {1, 1, 1}, {3, 3, 3}));
  EXPECT_TRUE(collinear({1, 2, 3}, {1, 2, 3}, {7, 8, 9}));
  EXPECT_FALSE(collinear({0, 0, 0}, {1, 1, 1}, {3, 3, std::nextafter(3.0, 4.0)}));
  // 0.1 steps are not exactly collinear in binary, and the predicate says so.
  EXPECT_FALSE(collinear({0, 0, 0}, {0.1, 0.1, 0.1}, {0.3, 0.2, 0.1}));
}

}  // namespace
}  // namespace mgf::geometry
