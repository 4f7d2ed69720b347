// Transforms (numerics.md §3.4, T-xf-1..5; REFERENCE.md §4): exact quarter turns and degree
// reduction, the reference's verified examples, mirror parity, arrays in closed form, overflow and
// singularity, and the work each instance costs.
#include "grammar/geometry/transform.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "grammar/geometry/xf_steps.hpp"
#include "grammar/numerics/work_counters.hpp"

namespace mgf::geometry {
namespace {

using syntax::TransformOption;
using enum syntax::TransformOption;
constexpr double kU = 0x1p-53;

XfStep op(TransformOption o, double a = 0, double b = 0, double c = 0) {
  return {o, {a, b, c}, 0};
}
XfStep count(TransformOption o, std::int64_t n) {
  return {o, {0, 0, 0}, n};
}

Transform xf(std::vector<XfStep> steps, std::vector<std::int64_t> index = {}) {
  return XfProgram(steps).instance(index);
}

double max_error(const Transform& t, const double m[3][3]) {
  double e = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) e = std::fmax(e, std::fabs(t.m[i][j] - m[i][j]));
  return e;
}

double distance_to_identity(const Transform& t) {
  const double id[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  return std::fmax(max_error(t, id), max_abs(t.t));
}

TEST(Transform, QuarterTurnsAreExact) {
  for (TransformOption axis : {RotateX, RotateY, RotateZ})
    for (int j = -8; j <= 8; ++j) {
      const Transform t = xf({op(axis, 90.0 * j)});
      ASSERT_TRUE(t.valid());
      for (const auto& row : t.m)
        for (double v : row) EXPECT_TRUE(v == 0 || v == 1 || v == -1) << j << " " << v;
    }
  // The reference gives 6.123233995736766e-17 here.
  EXPECT_EQ(xf({op(RotateZ, 90)}).point({1, 0, 0}), (Vec3{0, 1, 0}));
}

TEST(Transform, AnglesReducedInDegrees) {
  EXPECT_EQ(xf({op(RotateZ, 1e20)}), xf({op(RotateZ, 280)}));  // the reference rotates ~162°
  EXPECT_EQ(xf({op(RotateX, -1e300)}), xf({op(RotateX, std::fmod(-1e300, 360.0))}));
  EXPECT_EQ(xf({op(RotateZ, 30), op(RotateZ, 60)}), xf({op(RotateZ, 90)}));
  double s, c;
  sincos_degrees(30, s, c);
  EXPECT_EQ(s, 0.5);
  sincos_degrees(45, s, c);
  EXPECT_EQ(s, c);
  sincos_degrees(-135, s, c);
  EXPECT_EQ(s, c);
  EXPECT_LT(s, 0);
}

TEST(Transform, ReferenceExamples) {
  // REFERENCE.md §4.2 [verified]: options apply in the order written.
  EXPECT_EQ(xf({op(Translate, 1, 0, 0), op(RotateZ, 90)}).point({1, 0, 0}), (Vec3{0, 2, 0}));
  EXPECT_EQ(xf({op(RotateZ, 90), op(Translate, 1, 0, 0)}).point({1, 0, 0}), (Vec3{1, 1, 0}));
  // `-i 2 -t 1 0 0` translates by 2; groups repeat as a unit: (T·R)^2, not T^2·R^2.
  EXPECT_EQ(xf({count(Iterate, 2), op(Translate, 1, 0, 0)}).t, (Vec3{2, 0, 0}));
  const Transform tr = xf({count(Iterate, 2), op(Translate, 1, 0, 0), op(RotateZ, 90)});
  EXPECT_EQ(tr.point({0, 0, 0}), (Vec3{-1, 1, 0}));
  // Row-vector conventions of the elementary matrices.
  EXPECT_EQ(xf({op(RotateX, 90)}).point({0, 1, 0}), (Vec3{0, 0, 1}));
  EXPECT_EQ(xf({op(RotateY, 90)}).point({0, 0, 1}), (Vec3{1, 0, 0}));
  EXPECT_EQ(xf({op(Scale, 2.5)}).length(2), 5);
}

TEST(Transform, ComposeAppliesInnerFirst) {
  const Transform inner = xf({op(RotateZ, 90)}), outer = xf({op(Translate, 5, 0, 0)});
  EXPECT_EQ(compose(inner, outer).point({1, 0, 0}), (Vec3{5, 1, 0}));
  EXPECT_EQ(compose(outer, inner).point({1, 0, 0}), (Vec3{0, 6, 0}));
}

TEST(Transform, MirrorParity) {
  // REFERENCE.md §4.3 [verified]: -s -2 reverses, -s 2 -mx -my does not.
  EXPECT_TRUE(xf({op(Scale, -2)}).reversed);
  EXPECT_FALSE(xf({op(Scale, 2), op(MirrorX), op(MirrorY)}).reversed);
  EXPECT_TRUE(xf({op(MirrorX)}).reversed);
  EXPECT_TRUE(xf({op(MirrorX), op(MirrorY), op(MirrorZ)}).reversed);
  EXPECT_FALSE(xf({count(Iterate, 2), op(MirrorZ)}).reversed);
  EXPECT_TRUE(xf({count(Iterate, 3), op(MirrorZ)}).reversed);
  EXPECT_EQ(xf({op(Scale, -2)}).scale, 2);
  // The sign of the determinant agrees with the flag.
  for (const auto& steps :
       std::vector<std::vector<XfStep>>{{op(MirrorX), op(RotateZ, 33)},
                                        {op(RotateX, 10), op(MirrorY), op(Scale, -3)},
                                        {op(RotateY, 71), op(MirrorZ), op(MirrorX)}}) {
    const Transform t = xf(steps);
    const double det = t.m[0][0] * (t.m[1][1] * t.m[2][2] - t.m[1][2] * t.m[2][1]) -
                       t.m[0][1] * (t.m[1][0] * t.m[2][2] - t.m[1][2] * t.m[2][0]) +
                       t.m[0][2] * (t.m[1][0] * t.m[2][1] - t.m[1][1] * t.m[2][0]);
    EXPECT_EQ(det < 0, t.reversed);
  }
  // Normals are rotated and mirrored, keeping unit length under scaling.
  const Vec3 n = xf({op(Scale, 4), op(MirrorZ)}).normal({0, 0, 1});
  EXPECT_EQ(n, (Vec3{0, 0, -1}));
}

// T-xf-1: k incremental steps of 360°/k return to identity within 2·k·u; the direct instance
// (closed form) within 4u for every k.
TEST(Transform, IdentityReturn) {
  for (int k : {4, 360, 3600}) {
    const Transform step = xf({op(RotateZ, 360.0 / k)});
    Transform m;
    for (int i = 0; i < k; ++i) m = compose(m, step);
    EXPECT_LE(distance_to_identity(m), 2 * k * kU) << k;
    const Transform direct = xf({count(Iterate, k), op(RotateZ, 360.0 / k)});
    EXPECT_LE(distance_to_identity(direct), 4 * kU) << k;
  }
}

TEST(Transform, ArrayInstanceIsDirect) {
  // Instance 359 of `-a 360 -rz 1` is an exact 359° rotation (the reference is 1.07e-14 off).
  const XfProgram p(std::vector<XfStep>{count(Array, 360), op(RotateZ, 1)});
  double s, c;
  sincos_degrees(359, s, c);
  const double want[3][3] = {{c, s, 0}, {-s, c, 0}, {0, 0, 1}};
  EXPECT_LE(max_error(p.instance({{359}}), want), 4 * kU);
  // Instance k of `-a n -rz θ -t 1 0 0`: rotation kθ; translation Σ_{j<k} R(jθ)·(1,0,0) against a
  // long-double sum.
  const XfProgram q(
      std::vector<XfStep>{count(Array, 100000), op(RotateZ, 7.3), op(Translate, 1, 0, 0)});
  for (std::int64_t k : {1, 2, 17, 999, 54321, 99999}) {
    long double sx = 0, sy = 0;
    // The translation accumulated by k applications of (R, t): b_k = Σ_{j<k} t·R^j with R^j a
    // rotation by j·7.3°; as complex numbers (1, 0)·e^{i·j·θ}.
    for (std::int64_t j = 0; j < k; ++j) {
      const long double a = std::fmod(static_cast<long double>(j) * 7.3L, 360.0L) *
                            3.14159265358979323846264338327950288L / 180;
      sx += std::cos(a);
      sy += std::sin(a);
    }
    const Transform t = q.instance({{k}});
    EXPECT_NEAR(t.t.x, static_cast<double>(sx), 1e-12 * static_cast<double>(k)) << k;
    EXPECT_NEAR(t.t.y, static_cast<double>(sy), 1e-12 * static_cast<double>(k)) << k;
  }
}

TEST(Transform, ClosedFormsAgreeWithRepeatedComposition) {
  // For every kind of group: spirals (scale and rotation), mirrors that commute with the rotation
  // and mirrors that do not (reflections), rotations about several axes (binary powering).
  const std::vector<std::vector<XfStep>> groups = {
      {op(Scale, 0.9), op(RotateZ, 30), op(Translate, 1, 0, 0)},
      {op(Translate, 1, 2, 3), op(RotateY, 17), op(Scale, 1.01)},
      {op(MirrorZ), op(RotateZ, 30), op(Translate, 1, 2, 3)},
      {op(MirrorX), op(RotateZ, 30), op(Translate, 1, 2, 3)},
      {op(MirrorX), op(Translate, 0.5, 2, 3), op(Scale, -1.1)},
      {op(RotateX, 10), op(RotateZ, 20), op(Translate, 0, 1, 0)},
      {op(Translate, 1, 0, 0), op(Scale, 2)},
      {op(Scale, -1), op(Translate, 3, 0, 0)},
  };
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (int n : {0, 1, 2, 3, 7, 50}) {
      std::vector<XfStep> steps{count(Iterate, n)};
      steps.insert(steps.end(), groups[g].begin(), groups[g].end());
      const Transform direct = xf(steps);
      const Transform one = xf(groups[g]);
      Transform inc;
      for (int i = 0; i < n; ++i) inc = compose(inc, one);
      const double scale = std::fmax(1.0, max_abs(inc.t));
      EXPECT_LE(max_error(direct, inc.m), 1e-13 * std::fmax(1.0, inc.scale)) << g << " " << n;
      EXPECT_LE(max_abs(direct.t - inc.t), 1e-13 * scale) << g << " " << n;
      EXPECT_EQ(direct.reversed, inc.reversed) << g << " " << n;
      EXPECT_NEAR(direct.scale, inc.scale, 1e-13 * inc.scale) << g << " " << n;
    }
}

TEST(Transform, HugeRepeatCountsInClosedForm) {
  // 360·10^9 + 90 quarter... degrees: exactly a quarter turn, without 3.6e11 products.
  numerics::WorkScope scope;
  const Transform t = xf({count(Iterate, 360'000'000'090), op(RotateZ, 1)});
  EXPECT_EQ(t.point({1, 0, 0}), (Vec3{0, 1, 0}));
  EXPECT_LE(scope.delta().matrix_products, 2u);
}

// T-xf-4: instance counts are products computed without loops; invalid counts are diagnosed.
TEST(Transform, InstanceCounts) {
  // REFERENCE.md §4.6 example: 3 x 4 x 5 = 60 instances, the last -a varies fastest.
  const XfProgram p(std::vector<XfStep>{
      count(Array, 3), op(Translate, 1, 0, 0), count(Array, 4), op(Translate, 0, 1, 0),
      count(Array, 5), op(Translate, 0, 0, 1), count(Iterate, 1), op(Translate, 15, 30, 45)});
  EXPECT_EQ(p.instance_count().value, 60u);
  EXPECT_EQ(p.instance_index(0), (std::vector<std::int64_t>{0, 0, 0}));
  EXPECT_EQ(p.instance_index(1), (std::vector<std::int64_t>{0, 0, 1}));
  EXPECT_EQ(p.instance_index(59), (std::vector<std::int64_t>{2, 3, 4}));
  bool ok = true;
  p.instance_index(60, &ok);
  EXPECT_FALSE(ok);
  EXPECT_EQ(p.instance(p.instance_index(59)).t, (Vec3{17, 33, 49}));
  EXPECT_EQ(p.instance().t, (Vec3{15, 30, 45}));  // instance 0

  EXPECT_EQ(XfProgram(std::vector{count(Array, 1'000'000)}).instance_count().value, 1'000'000u);
  EXPECT_TRUE(XfProgram(std::vector{count(Array, 0)}).issues() & kXfArrayCountInvalid);
  EXPECT_TRUE(XfProgram(std::vector{count(Array, -5)}).issues() & kXfArrayCountInvalid);
  // A warning: the one instance the reference makes is instance 0, a valid transform.
  EXPECT_TRUE(XfProgram(std::vector{count(Array, 0)}).instance().valid());
  EXPECT_EQ(XfProgram(std::vector{count(Array, 0)}).instance_count().value, 1u);
  std::vector<XfStep> eight(8, count(Array, 10));
  EXPECT_EQ(XfProgram(eight).instance_count().value, 100'000'000u);
  EXPECT_FALSE(XfProgram(eight).issues() & kXfTooManyDimensions);
  eight.push_back(count(Array, 2));
  EXPECT_TRUE(XfProgram(eight).issues() & kXfTooManyDimensions);
  std::vector<XfStep> huge(3, count(Array, std::int64_t{1} << 31));
  EXPECT_TRUE(XfProgram(huge).instance_count().overflow);
  EXPECT_TRUE(XfProgram(huge).issues() & kXfInstanceCountOverflow);
  EXPECT_TRUE(XfProgram(huge).instance().valid()) << "a count too large is not a bad transform";
  const InstanceCount nested = multiply_instance_counts({1000, false}, {1u << 20, false});
  EXPECT_EQ(nested.value, 1000u << 20);
  EXPECT_TRUE(multiply_instance_counts({UINT64_MAX / 2, false}, {3, false}).overflow);
  // Index outside a dimension.
  EXPECT_TRUE(p.instance({{3, 0, 0}}).issues & kXfIndexOutOfRange);
  EXPECT_TRUE(p.instance({{0, 0}}).issues & kXfIndexOutOfRange);
}

TEST(Transform, InstancesCostConstantWork) {
  // 1e5 instance matrices cost 1e5 builds and O(1) products each, checked by counters.
  const XfProgram p(std::vector<XfStep>{op(Scale, 2), count(Array, 100000), op(RotateZ, 1),
                                        op(Translate, 1, 0, 0), count(Iterate, 1),
                                        op(Translate, 5, 0, 0)});
  numerics::WorkScope scope;
  for (std::uint64_t k = 0; k < 100000; ++k) {
    const Transform t = p.instance(p.instance_index(k));
    ASSERT_TRUE(t.valid());
  }
  EXPECT_EQ(scope.delta().transform_builds, 100000u);
  EXPECT_LE(scope.delta().matrix_products, 2u * 100000u);
}

TEST(Transform, BinaryPoweringIsLogarithmic) {
  numerics::WorkScope scope;
  const Transform t = xf({count(Iterate, 1'000'000), op(RotateX, 0.001), op(RotateZ, 0.002)});
  EXPECT_TRUE(t.valid());
  EXPECT_LE(scope.delta().matrix_products, 2u * 20u + 2u);
}

// T-xf-5: overflow and singularity give diagnostics, never NaN geometry.
TEST(Transform, OverflowAndSingularity) {
  auto finite = [](const Transform& t) {
    for (const auto& row : t.m)
      for (double v : row)
        if (!std::isfinite(v)) return false;
    return is_finite(t.t) && std::isfinite(t.scale);
  };
  const Transform over = xf({op(Scale, 1e200), op(Scale, 1e200)});
  EXPECT_TRUE(over.issues & kXfScaleOverflow);
  EXPECT_FALSE(over.valid());
  EXPECT_TRUE(finite(over));
  const Transform inf = xf({op(Translate, INFINITY, 0, 0)});
  EXPECT_TRUE(inf.issues & kXfNonFiniteOperand);
  EXPECT_TRUE(finite(inf));
  const Transform nan = xf({op(RotateZ, NAN)});
  EXPECT_TRUE(nan.issues & kXfNonFiniteOperand);
  EXPECT_TRUE(finite(nan));
  const Transform under = xf({op(Scale, 1e-200), op(Scale, 1e-200)});
  EXPECT_TRUE(under.issues & kXfScaleUnderflow);
  EXPECT_TRUE(finite(under));
  // A running scale that underflows on the way to one in range: an underflow, as in Radiance's
  // parser, whose matrix is then 0 too (found by review: reported as a non-finite result).
  const Transform dip =
      xf({op(Scale, 1e-300), op(Scale, 1e-300), op(Scale, 1e300), op(Scale, 1e300)});
  EXPECT_TRUE(dip.issues & kXfScaleUnderflow);
  EXPECT_FALSE(dip.issues & kXfNonFiniteResult);
  EXPECT_TRUE(finite(dip));
  const Transform tiny = xf({op(Scale, 1e-300)});
  EXPECT_TRUE(tiny.valid());
  EXPECT_TRUE(tiny.issues & kXfExtremeScale);
  EXPECT_TRUE(xf({count(Iterate, 1000), op(Scale, 2)}).valid());
  EXPECT_TRUE(xf({count(Iterate, 2000), op(Scale, 2)}).issues & kXfScaleOverflow);
  // A translation that overflows only through repetition.
  const Transform far = xf({count(Iterate, 1'000'000), op(Translate, 1e303, 0, 0)});
  EXPECT_TRUE(far.issues & kXfNonFiniteResult);
  EXPECT_TRUE(finite(far));
  // Composition overflow.
  const Transform big = xf({op(Scale, 1e200)});
  EXPECT_TRUE(compose(big, big).issues & kXfScaleOverflow);
}

TEST(Transform, IterateCounts) {
  const Transform zero = xf({count(Iterate, 0), op(Translate, 1, 0, 0)});
  EXPECT_TRUE(zero.issues & kXfIterateNotPositive);
  EXPECT_EQ(zero.t, (Vec3{0, 0, 0}));  // dropped, as the reference does
  const Transform neg = xf({count(Iterate, -3), op(Translate, 1, 0, 0)});
  EXPECT_EQ(neg.t, (Vec3{0, 0, 0}));  // not an inverse
  EXPECT_TRUE(neg.valid());
}

}  // namespace
}  // namespace mgf::geometry

// The bridge from the syntax layer: real transform words through parse_transform_words() and
// xf_steps() give the matrices the reference documents.

namespace mgf::geometry {
namespace {

Transform from_text(std::string_view words, std::vector<std::int64_t> index = {}) {
  const std::string text = "xf " + std::string(words);
  syntax::Scanner scanner(text);
  syntax::LogicalLine line;
  EXPECT_TRUE(scanner.next(line));
  std::vector<Diagnostic> diagnostics;
  DiagnosticSink sink(&diagnostics);
  std::vector<syntax::TransformStep> steps;
  const auto tokens = line.tokens.subspan(1);
  EXPECT_TRUE(syntax::parse_transform_words(tokens, text, false, &steps, sink));
  return XfProgram(xf_steps(tokens, text, steps)).instance(index);
}

TEST(Transform, NoSpuriousOverflowNearTheEndOfTheRange) {
  // Closed forms whose parts overflowed where the result does not (a review's differential test
  // against 60-digit arithmetic): a mirror with a scale whose square overflows,
  const Transform mirror = xf({op(MirrorX), op(Scale, 1e155)});
  ASSERT_TRUE(mirror.valid());
  EXPECT_EQ(mirror.m[0][0], -1e155);
  EXPECT_EQ(mirror.m[1][1], 1e155);
  // a step that translates and mirrors (its instances alternate between b and 0),
  const std::vector<XfStep> flip{count(Array, 4), op(Translate, 1e308, 0, 0), op(MirrorX)};
  for (std::int64_t k = 0; k < 4; ++k) {
    const Transform t = xf(flip, {k});
    ASSERT_TRUE(t.valid()) << k;
    EXPECT_EQ(t.t.x, k % 2 ? -1e308 : 0.0) << k;
  }
  const Transform repeated = xf({count(Iterate, 1000), op(MirrorY), op(Translate, 0, 1e306, 0)});
  ASSERT_TRUE(repeated.valid());
  EXPECT_EQ(repeated.t.y, 0.0);
  // a translation mirrored and rotated, whose terms cancel only after b multiplies them (exact
  // results from 90-digit arithmetic: (7.5e307, 1.299e308, 0) and (1.7e308, -2.6e307, 0)),
  const Transform cancel =
      xf({count(Iterate, 2), op(Translate, 1.5e308, 0, 0), op(RotateZ, 60), op(MirrorX)});
  ASSERT_TRUE(cancel.valid());
  EXPECT_NEAR(cancel.t.x / 7.5e307, 1, 1e-14);
  EXPECT_NEAR(cancel.t.y / (1.5e308 / 2 * std::sqrt(3.0)), 1, 1e-14);
  ASSERT_TRUE(xf({count(Iterate, 3), op(MirrorX), op(RotateZ, 90), op(Scale, 2),
                  op(Translate, 3.8e307, 1e307, 0)})
                  .valid());
  ASSERT_TRUE(
      xf({count(Iterate, 13), op(RotateZ, 2.5), op(Scale, 4), op(Translate, 1e301, 3e300, 0)})
          .valid());
  // and a rotating step whose instance is 1.785e308 long, just inside the range.
  const Transform near = xf({count(Array, 3), op(Translate, 0, 0, -1e308), op(RotateX, 17)}, {2});
  ASSERT_TRUE(near.valid());
  const long double c = std::cos(17.0L * 3.14159265358979323846264338327950288L / 180);
  const long double expected = 1e308L * std::sqrt(2 + 2 * c);  // |1 + e^{i17°}|
  const long double x = near.t.x, y = near.t.y, z = near.t.z;  // (squares overflow doubles)
  EXPECT_NEAR(static_cast<double>(std::sqrt(x * x + y * y + z * z) / expected), 1.0, 1e-13);
}

TEST(Transform, MirroredSeriesKeepTheirAccuracy) {
  // The mirror does not touch y: the series along it is the same with and without (squaring the
  // scale first made it 8e-10 off at 2e7 terms).
  for (const std::int64_t n : {32767, 20000000}) {
    const Transform plain = xf({count(Iterate, n), op(Scale, 1.000001), op(Translate, 0, 1, 0)});
    const Transform mirrored =
        xf({count(Iterate, n), op(MirrorX), op(Scale, 1.000001), op(Translate, 0, 1, 0)});
    ASSERT_TRUE(plain.valid() && mirrored.valid());
    EXPECT_NEAR(mirrored.t.y / plain.t.y, 1, 1e-14) << n;
  }
}

TEST(Transform, BoundsHoldForEveryInstance) {
  // External truth: every instance built. The scale range is exact (some instance reaches each
  // end), the translation bound is an upper bound, and a running scale out of range is flagged
  // exactly when some instance is invalid for it.
  std::mt19937_64 rng(20261225);
  std::uniform_int_distribution<int> pick(0, 6), counts(1, 6);
  std::uniform_real_distribution<double> value(-3, 3), angle(-180, 180), exponent(-60, 60);
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<XfStep> steps;
    const int n = 1 + trial % 7;
    for (int k = 0; k < n; ++k) {
      switch (pick(rng)) {
        case 0:
          steps.push_back(count(Array, counts(rng)));
          break;
        case 1:
          steps.push_back(op(Translate, value(rng), value(rng), value(rng)));
          break;
        case 2:
          steps.push_back(op(RotateZ, angle(rng)));
          break;
        case 3:
          steps.push_back(op(RotateX, angle(rng)));
          break;
        case 4:
          steps.push_back(op(Scale, std::exp2(exponent(rng) / 10)));
          break;
        case 5:
          steps.push_back(count(Iterate, counts(rng)));
          break;
        default:
          steps.push_back(op(MirrorY));
          break;
      }
    }
    const XfProgram p(steps);
    const XfProgram::Bounds b = p.bounds();
    double lo = INFINITY, hi = -INFINITY, far = 0;
    for (std::uint64_t k = 0; k < p.instance_count().value; ++k) {
      const Transform t = p.instance(p.instance_index(k));
      ASSERT_TRUE(t.valid());
      lo = std::fmin(lo, std::log2(t.scale));
      hi = std::fmax(hi, std::log2(t.scale));
      far = std::fmax(far, length(t.t));
    }
    EXPECT_NEAR(lo, b.log2_scale_lo, 1e-9) << trial;
    EXPECT_NEAR(hi, b.log2_scale_hi, 1e-9) << trial;
    EXPECT_FALSE(b.partial_out_of_range) << trial;
    if (far > 0) {
      EXPECT_LE(std::log2(far), b.log2_offset + 1e-9) << trial;
    }
  }
  // A scale out of range while an instance is built, though no whole instance is.
  EXPECT_TRUE(XfProgram(std::vector<XfStep>{count(Array, 100), op(Scale, 1e-5), count(Array, 100),
                                            op(Scale, 1e5)})
                  .bounds()
                  .partial_out_of_range);
  // Two dimensions scaling in opposite senses: the extreme is at neither end.
  const XfStep opposite[] = {op(Scale, 1e200), count(Array, 2), op(Scale, 1e-200), count(Array, 2),
                             op(Scale, 1e200)};
  const XfProgram::Bounds b = XfProgram(opposite).bounds();
  EXPECT_NEAR(b.log2_scale_hi, 2 * std::log2(1e200), 1e-9);
  EXPECT_NEAR(b.log2_scale_lo, 0, 1e-9);
  const std::vector<std::int64_t> corner{0, 1};
  EXPECT_FALSE(XfProgram(opposite).instance(corner).valid());
  // No translation at all: no offset.
  EXPECT_EQ(XfProgram(std::vector<XfStep>{count(Array, 3), op(RotateZ, 10)}).bounds().log2_offset,
            -INFINITY);
}

TEST(XfSteps, FromTransformWords) {
  EXPECT_EQ(from_text("-t 1 0 0 -rz 90").point({1, 0, 0}), (Vec3{0, 2, 0}));
  EXPECT_EQ(from_text("-rz 1e20"), from_text("-rz 280"));
  EXPECT_EQ(from_text("-i 2 -t 1 0 0").t, (Vec3{2, 0, 0}));
  const Transform t =
      from_text("-a 3 -t 1 0 0 -a 4 -t 0 1 0 -a 5 -t 0 0 1 -i 1 -t 15 30 45", {2, 3, 4});
  EXPECT_EQ(t.t, (Vec3{17, 33, 49}));
  EXPECT_TRUE(from_text("-s -2 -mx -my").reversed);
  EXPECT_EQ(from_text("-s .0254").scale, 0.0254);
}

}  // namespace
}  // namespace mgf::geometry

namespace mgf::geometry {
namespace {

TEST(TransformContext, WorldIsBuiltOnceAndInnerFirst) {
  using enum syntax::TransformOption;
  auto outer = std::make_shared<const TransformContext>(
      XfProgram(std::vector<XfStep>{{Translate, {5, 0, 0}, 0}}), nullptr);
  auto inner = std::make_shared<const TransformContext>(
      XfProgram(std::vector<XfStep>{{RotateZ, {90, 0, 0}, 0}}), outer);
  numerics::WorkScope scope;
  EXPECT_FALSE(inner->built());
  EXPECT_EQ(inner->world().point({1, 0, 0}), (Vec3{5, 1, 0}));
  EXPECT_EQ(inner->world().point({1, 0, 0}), (Vec3{5, 1, 0}));
  EXPECT_TRUE(outer->built());
  EXPECT_EQ(scope.delta().transform_builds, 2u);  // one per context, however often asked
  EXPECT_EQ(scope.delta().matrix_products, 1u);
  // Deep nesting is built without recursion.
  std::shared_ptr<const TransformContext> deep = outer;
  for (int i = 0; i < 100000; ++i)
    deep = std::make_shared<const TransformContext>(
        XfProgram(std::vector<XfStep>{{Translate, {1, 0, 0}, 0}}), deep);
  EXPECT_EQ(deep->world().t, (Vec3{100005, 0, 0}));
}

}  // namespace
}  // namespace mgf::geometry
