#include "grammar/geometry/transform.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include "grammar/numerics/work_counters.hpp"

namespace mgf::geometry {
namespace {

using syntax::TransformOption;

constexpr double kSqrtHalf = 0.70710678118654752440;   // correctly rounded sqrt(1/2)
constexpr double kSqrt3Half = 0.86602540378443864676;  // correctly rounded sqrt(3)/2
constexpr int kMaxDimensions = 8;                      // the reference's XF_MAXDIM

// sin and cos of d degrees for |d| <= 45 (slightly more after adding a tail).
void small_sincos(double d, double& s, double& c) {
  const double ad = std::fabs(d);
  if (ad == 0) {
    s = 0;
    c = 1;
  } else if (ad == 45) {
    s = std::copysign(kSqrtHalf, d);
    c = kSqrtHalf;
  } else if (ad == 30) {
    s = std::copysign(0.5, d);
    c = kSqrt3Half;
  } else {
    const double r = d * (std::numbers::pi / 180);
    s = std::sin(r);
    c = std::cos(r);
  }
}

// sin and cos of (hi + lo) degrees, where lo is a tail far below ulp(hi) (the rounding error of a
// product k·θ). fmod is exact, and r - 90q is exact by Sterbenz's lemma, so the only rounding is
// in adding the tail and in the final sin/cos of an angle of at most 45°.
void sincos_degrees2(double hi, double lo, double& s, double& c) {
  const double r = std::fmod(hi, 360.0);
  const double q = std::nearbyint(r / 90.0);
  const double d = (r - 90.0 * q) + lo;
  double s0, c0;
  small_sincos(d, s0, c0);
  switch (((static_cast<int>(q) % 4) + 4) % 4) {
    case 0:
      s = s0, c = c0;
      break;
    case 1:
      s = c0, c = -s0;
      break;
    case 2:
      s = -s0, c = -c0;
      break;
    default:
      s = -c0, c = s0;
      break;
  }
  s += 0.0;  // no negative zeros in matrices: -0 + 0 is +0
  c += 0.0;
}

// k·θ degrees as an unevaluated sum hi + lo (exact).
void times_degrees(double k, double theta, double& hi, double& lo) {
  hi = k * theta;
  lo = std::isfinite(hi) ? std::fma(k, theta, -hi) : 0.0;
}

struct Affine {
  double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Vec3 t;
};

// x·first then ·second.
Affine then(const Affine& first, const Affine& second) {
  Affine r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r.m[i][j] = first.m[i][0] * second.m[0][j] + first.m[i][1] * second.m[1][j] +
                  first.m[i][2] * second.m[2][j];
  for (int j = 0; j < 3; ++j)
    r.t[j] = first.t[0] * second.m[0][j] + first.t[1] * second.m[1][j] +
             first.t[2] * second.m[2][j] + second.t[j];
  ++numerics::work_counters().matrix_products;
  return r;
}

Vec3 times(Vec3 v, const double m[3][3]) {
  return {v.x * m[0][0] + v.y * m[1][0] + v.z * m[2][0],
          v.x * m[0][1] + v.y * m[1][1] + v.z * m[2][1],
          v.x * m[0][2] + v.y * m[1][2] + v.z * m[2][2]};
}

// Rotation about `axis` by an angle given as sin/cos, times diag(d), times `s`.
void rotation_matrix(int axis, double sn, double cs, const int d[3], double s, double m[3][3]) {
  double r[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int p = (axis + 1) % 3, q = (axis + 2) % 3;
  r[p][p] = cs;
  r[p][q] = sn;
  r[q][p] = -sn;
  r[q][q] = cs;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = (r[i][j] * d[j]) * s + 0.0;
}

// The elementary matrix of one option (translation in t).
Affine elementary(const XfStep& step) {
  Affine a;
  const int identity_signs[3] = {1, 1, 1};
  switch (step.option) {
    case TransformOption::Translate:
      a.t = {step.operand[0], step.operand[1], step.operand[2]};
      break;
    case TransformOption::RotateX:
    case TransformOption::RotateY:
    case TransformOption::RotateZ: {
      double s, c;
      sincos_degrees2(step.operand[0], 0, s, c);
      rotation_matrix(static_cast<int>(step.option) - static_cast<int>(TransformOption::RotateX), s,
                      c, identity_signs, 1.0, a.m);
      break;
    }
    case TransformOption::Scale:
      for (int i = 0; i < 3; ++i) a.m[i][i] = step.operand[0];
      break;
    case TransformOption::MirrorX:
      a.m[0][0] = -1;
      break;
    case TransformOption::MirrorY:
      a.m[1][1] = -1;
      break;
    case TransformOption::MirrorZ:
      a.m[2][2] = -1;
      break;
    default:
      break;
  }
  return a;
}

// s^n - 1 for s > 0 and integer n >= 0, without cancellation when s^n is near 1.
double pow_minus_one(double s, double n) {
  if (n == 0 || s == 1) return 0;
  const double ls = (s >= 0.5 && s <= 2) ? std::log1p(s - 1) : std::log(s);  // s - 1 exact here
  const double a = n * ls;
  if (std::fabs(a) < 0.7) return std::expm1(a);
  return std::pow(s, n) - 1;
}

// Σ_{j<n} c^j for real c and integer n >= 0.
double geometric_real(double c, double n) {
  if (n == 0) return 0;
  if (n == 1 || c == 0) return 1;  // (also for c = inf: the reflection branch's s² may be)
  if (c == 1) return n;
  if (c > 0) return pow_minus_one(c, n) / (c - 1);
  const double pm1 = pow_minus_one(-c, n);  // |c|^n - 1
  const bool odd = std::fmod(n, 2.0) != 0;
  return (odd ? -(pm1 + 2) : pm1) / (c - 1);
}

// Σ_{j<m} s^(2j) for s > 0 and integer m >= 0: the reflection branch's even and odd series,
// from s^(2m) - 1 itself (squaring s first rounds s², and that rounding is raised to the m-th
// power: 1e-9 off at m = 1e7).
double geometric_even(double s, double m) {
  if (m == 0) return 0;
  if (m == 1) return 1;
  if (s == 1) return m;
  const double sum = pow_minus_one(s, 2 * m) / ((s - 1) * (s + 1));
  if (std::isfinite(sum) || s < 1) return sum;
  // s^(2m) overflows: the sum is s^(2m-2)·(1 - s^-2m)/(1 - s^-2), about its largest term.
  return std::pow(s, 2 * m - 2) / (1 - 1 / (s * s));
}

// The power of two that brings the largest of `v` near 1 (0 for none): near the end of the
// double range, the products of a translation with a series can overflow where their sums do
// not, so they are formed with the translation scaled by it and the result scaled back (which
// changes no rounding away from the subnormals).
int exponent_of(double a, double b, double c = 0) {
  const double m = std::fmax(std::fabs(a), std::fmax(std::fabs(b), std::fabs(c)));
  return m > 0 && std::isfinite(m) ? std::ilogb(m) : 0;
}

struct Complex {
  double re, im;
};

Complex divide(Complex a, Complex b) {  // Smith's algorithm: no needless overflow or underflow
  if (std::fabs(b.re) >= std::fabs(b.im)) {
    const double r = b.im / b.re, d = b.re + b.im * r;
    return {(a.re + a.im * r) / d, (a.im - a.re * r) / d};
  }
  const double r = b.re / b.im, d = b.re * r + b.im;
  return {(a.re * r + a.im) / d, (a.im * r - a.re) / d};
}

// Σ_{j<n} z^j with z = s·e^{iθ} (θ in degrees, s > 0), as (z^n - 1)/(z - 1) with both differences
// written without cancellation:
//   z - 1   = ((s - 1)cos θ - 2 sin²(θ/2)) + i s sin θ
//   z^n - 1 = ((s^n - 1)cos nθ - 2 sin²(nθ/2)) + i s^n sin nθ
Complex geometric_complex(double s, double theta, double n) {
  if (n == 0) return {0, 0};
  const double r = std::fmod(theta, 360.0);
  if (s == 1 && std::fmod(r, 90.0) == 0) {
    // z is 1, i, -1 or -i: the powers repeat every 4 terms and a full period sums to 0 (or to 4
    // for z = 1), so the sum is a small Gaussian integer, computed exactly.
    const int q = ((static_cast<int>(r / 90) % 4) + 4) % 4;
    if (q == 0) return {n, 0};
    const Complex unit[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    Complex sum{0, 0};
    const int rest = static_cast<int>(std::fmod(n, 4.0));
    for (int j = 0; j < rest; ++j) {
      sum.re += unit[(q * j) % 4].re;
      sum.im += unit[(q * j) % 4].im;
    }
    return sum;
  }
  double st, ct, sh, ch;
  sincos_degrees2(theta, 0, st, ct);
  sincos_degrees2(theta / 2, 0, sh, ch);
  const Complex den = {(s - 1) * ct - 2 * sh * sh, s * st};
  if (den.re == 0 && den.im == 0) return {n, 0};  // z == 1 exactly
  double hi, lo, sn, cn, shn, chn;
  times_degrees(n, theta, hi, lo);
  sincos_degrees2(hi, lo, sn, cn);
  times_degrees(n, theta / 2, hi, lo);
  sincos_degrees2(hi, lo, shn, chn);
  const double pm1 = pow_minus_one(s, n);
  const Complex num = {pm1 * cn - 2 * shn * shn, (pm1 + 1) * sn};
  return divide(num, den);
}

// One group's linear part in the closed form s·R_axis(φ)·diag(d), when every rotation in it is
// about one principal axis (the usual MGF case).
struct SingleAxisForm {
  int axis = 2;    // 0 x, 1 y, 2 z (z when the group has no rotation)
  double phi = 0;  // degrees, reduced into (-360, 360)
  int d[3] = {1, 1, 1};
  double s = 1;  // > 0
  Vec3 b;        // translation of one application
};

// Folds a group's options into the single-axis form; false when rotations about two different
// axes make that impossible.
bool single_axis_form(const std::vector<XfStep>& ops, SingleAxisForm& f) {
  bool have_axis = false;
  for (const XfStep& op : ops) {
    switch (op.option) {
      case TransformOption::Translate:
        f.b = f.b + Vec3{op.operand[0], op.operand[1], op.operand[2]};
        break;
      case TransformOption::RotateX:
      case TransformOption::RotateY:
      case TransformOption::RotateZ: {
        const int axis = static_cast<int>(op.option) - static_cast<int>(TransformOption::RotateX);
        if (have_axis && axis != f.axis) {
          if (f.phi != 0) return false;  // a true rotation about another axis
        }
        if (!have_axis || axis != f.axis) {
          f.axis = axis;
          have_axis = true;
        }
        // diag(d)·R(ψ) = R(σψ)·diag(d), σ = product of the in-plane signs.
        const int sigma = f.d[(axis + 1) % 3] * f.d[(axis + 2) % 3];
        f.phi = std::fmod(f.phi + sigma * std::fmod(op.operand[0], 360.0), 360.0);
        f.b = times(f.b, elementary(op).m);
        break;
      }
      case TransformOption::Scale: {
        const double v = op.operand[0];
        f.s *= std::fabs(v);
        if (v < 0)
          for (int& di : f.d) di = -di;
        f.b = v * f.b;
        break;
      }
      case TransformOption::MirrorX:
      case TransformOption::MirrorY:
      case TransformOption::MirrorZ: {
        const int i = static_cast<int>(op.option) - static_cast<int>(TransformOption::MirrorX);
        f.d[i] = -f.d[i];
        f.b[i] = -f.b[i];
        break;
      }
      default:
        break;
    }
  }
  return true;
}

// The group applied n times, in closed form.
Affine power_single_axis(const SingleAxisForm& f, double n) {
  Affine r;
  const int p = (f.axis + 1) % 3, q = (f.axis + 2) % 3, a = f.axis;
  const int sigma = f.d[p] * f.d[q];
  const double sn_pow = std::pow(f.s, n);
  const bool odd = std::fmod(n, 2.0) != 0;
  if (sigma > 0) {
    // The diagonal commutes with the rotation: L^n = s^n R(nφ) diag(d)^n.
    double hi, lo, sn, cs;
    times_degrees(n, f.phi, hi, lo);
    sincos_degrees2(hi, lo, sn, cs);
    const int dn[3] = {odd ? f.d[0] : 1, odd ? f.d[1] : 1, odd ? f.d[2] : 1};
    rotation_matrix(f.axis, sn, cs, dn, sn_pow, r.m);
    // In the rotation plane L acts as multiplication by z = s·e^{iθ}, θ = φ (+180° when both
    // in-plane signs are negative); along the axis as multiplication by s·d[axis].
    const double theta = f.d[p] < 0 ? std::fmod(f.phi + 180.0, 360.0) : f.phi;
    const Complex g = geometric_complex(f.s, theta, n);
    const int e = exponent_of(f.b[p], f.b[q]);
    const double bp = std::ldexp(f.b[p], -e), bq = std::ldexp(f.b[q], -e);
    r.t[p] = std::ldexp(bp * g.re - bq * g.im, e);
    r.t[q] = std::ldexp(bp * g.im + bq * g.re, e);
    r.t[a] = f.b[a] * geometric_real(f.s * f.d[a], n);
  } else {
    // F = R(φ)·diag(d) is a reflection (F² = I): L^n = s^n F^(n mod 2), and the translation
    // series splits into even and odd powers: b·(E·I + O·F).
    double sn, cs;
    sincos_degrees2(f.phi, 0, sn, cs);
    double fm[3][3];
    rotation_matrix(f.axis, sn, cs, f.d, 1.0, fm);
    if (odd) {
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = fm[i][j] * sn_pow + 0.0;
    } else {
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = i == j ? sn_pow : 0.0;
    }
    const double even_sum = geometric_even(f.s, std::ceil(n / 2));
    const double odd_sum = f.s * geometric_even(f.s, std::floor(n / 2));
    // b·(E·I + O·F), the matrix first: along F's -1 directions E and O cancel (a step that
    // translates and mirrors alternates between b and 0), which b·E + b·F·O would only do after
    // overflowing near the end of the range; and b scaled near 1 (exponent_of()).
    double series[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) series[i][j] = odd_sum * fm[i][j] + (i == j ? even_sum : 0.0);
    const int e = exponent_of(f.b.x, f.b.y, f.b.z);
    const Vec3 t =
        times({std::ldexp(f.b.x, -e), std::ldexp(f.b.y, -e), std::ldexp(f.b.z, -e)}, series);
    r.t = {std::ldexp(t.x, e), std::ldexp(t.y, e), std::ldexp(t.z, e)};
  }
  return r;
}

// The group applied n times by binary powering (groups rotating about several axes).
Affine power_general(const std::vector<XfStep>& ops, std::int64_t n) {
  Affine g;
  bool first = true;
  for (const XfStep& op : ops) {
    const Affine e = elementary(op);
    g = first ? e : then(g, e);
    first = false;
  }
  Affine result;
  bool have = false;
  for (std::int64_t k = n; k > 0; k >>= 1) {
    if (k & 1) {
      result = have ? then(result, g) : g;
      have = true;
    }
    if (k > 1) g = then(g, g);
  }
  return result;
}

double log2_abs(double v) {
  return std::log2(std::fabs(v));
}

bool all_finite(const Affine& a) {
  for (const auto& row : a.m)
    for (double v : row)
      if (!std::isfinite(v)) return false;
  return is_finite(a.t);
}

void check_scale(Transform& t, double log2_scale) {
  if (log2_scale > 1023.99) t.issues |= kXfScaleOverflow;
  if (log2_scale < -1022) t.issues |= kXfScaleUnderflow;
  if (std::fabs(log2_scale) > 39.86) t.issues |= kXfExtremeScale;  // 2^39.86 ≈ 1e12
}

// An invalid transform keeps its issues but holds the identity, so nothing non-finite escapes.
Transform finish(Affine a, double scale, bool reversed, std::uint32_t issues, double log2_scale) {
  Transform t;
  t.issues = issues;
  check_scale(t, log2_scale);
  if (t.valid() && (!all_finite(a) || !std::isfinite(scale) || !(scale > 0)))
    // A finite product that is 0 although its factors' logarithms add up to a scale in range:
    // the running scale underflowed on the way (`-s 1e-300 -s 1e-300 -s 1e300 -s 1e300`), as it
    // does in Radiance's parser, which then collapses everything to a point (found by review:
    // called an overflow).
    t.issues |= all_finite(a) && scale == 0 ? kXfScaleUnderflow : kXfNonFiniteResult;
  if (!t.valid()) return t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t.m[i][j] = a.m[i][j];
  t.t = a.t;
  t.scale = scale;
  t.reversed = reversed;
  return t;
}

}  // namespace

void sincos_degrees(double degrees, double& sine, double& cosine) {
  sincos_degrees2(degrees, 0, sine, cosine);
}

Vec3 Transform::point(Vec3 p) const {
  return times(p, m) + t;
}
Vec3 Transform::vector(Vec3 v) const {
  return times(v, m);
}
Vec3 Transform::normal(Vec3 n) const {
  const Vec3 v = times(n, m);
  return {v.x / scale, v.y / scale, v.z / scale};
}

Transform compose(const Transform& inner, const Transform& outer) {
  Affine a, b;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      a.m[i][j] = inner.m[i][j];
      b.m[i][j] = outer.m[i][j];
    }
  a.t = inner.t;
  b.t = outer.t;
  const std::uint32_t issues = (inner.issues | outer.issues) & ~kXfExtremeScale;
  const Affine c = then(a, b);
  return finish(c, inner.scale * outer.scale, inner.reversed != outer.reversed, issues,
                log2_abs(inner.scale) + log2_abs(outer.scale));
}

InstanceCount multiply_instance_counts(InstanceCount a, InstanceCount b) {
  InstanceCount r;
  r.overflow = a.overflow || b.overflow || __builtin_mul_overflow(a.value, b.value, &r.value);
  if (r.overflow) r.value = UINT64_MAX;
  return r;
}

XfProgram::XfProgram(std::span<const XfStep> steps) {
  groups_.emplace_back();
  for (const XfStep& step : steps) {
    switch (step.option) {
      case TransformOption::Iterate:
        groups_.emplace_back();
        if (step.count <= 0) issues_ |= kXfIterateNotPositive;
        groups_.back().repeat = step.count > 0 ? step.count : 0;
        break;
      case TransformOption::Array: {
        groups_.emplace_back();
        if (step.count < 1) issues_ |= kXfArrayCountInvalid;
        const std::int64_t n = step.count < 1 ? 1 : step.count;
        groups_.back().dimension = static_cast<int>(dimension_counts_.size());
        dimension_counts_.push_back(n);
        instance_count_ =
            multiply_instance_counts(instance_count_, {static_cast<std::uint64_t>(n), false});
        break;
      }
      case TransformOption::Multiplier:
        break;  // photometric, not geometric
      default: {
        const int operands =
            step.option == TransformOption::Translate ? 3
            : (step.option == TransformOption::MirrorX || step.option == TransformOption::MirrorY ||
               step.option == TransformOption::MirrorZ)
                ? 0
                : 1;
        for (int i = 0; i < operands; ++i)
          if (!std::isfinite(step.operand[i])) issues_ |= kXfNonFiniteOperand;
        groups_.back().ops.push_back(step);
        break;
      }
    }
  }
  if (dimension_counts_.size() > kMaxDimensions) issues_ |= kXfTooManyDimensions;
  if (instance_count_.overflow) issues_ |= kXfInstanceCountOverflow;
}

TransformContext::~TransformContext() {
  std::shared_ptr<const TransformContext> p = std::move(parent_);
  while (p && p.use_count() == 1) p = std::move(p->parent_);  // the old p dies with no parent
}

const Transform& TransformContext::world() const {
  if (const Transform* w = world_.peek()) return *w;
  std::vector<const TransformContext*> chain;  // this, then enclosing nodes not built yet
  for (const TransformContext* c = this; c && !c->world_.ready(); c = c->parent_.get())
    chain.push_back(c);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const TransformContext* c = *it;
    c->world_.get(
        [c] { return c->parent_ ? compose(c->local(), c->parent_->world()) : c->local(); });
  }
  return *world_.peek();
}

std::vector<std::int64_t> XfProgram::instance_index(std::uint64_t k, bool* ok) const {
  std::vector<std::int64_t> index(dimension_counts_.size(), 0);
  const bool in_range = instance_count_.overflow || k < instance_count_.value;
  if (ok) *ok = in_range;
  if (!in_range) return index;
  for (std::size_t d = dimension_counts_.size(); d-- > 0;) {
    const auto n = static_cast<std::uint64_t>(dimension_counts_[d]);
    index[d] = static_cast<std::int64_t>(k % n);
    k /= n;
  }
  return index;
}

double log2_sum(double a, double b) {
  if (a < b) std::swap(a, b);
  if (b == -std::numeric_limits<double>::infinity()) return a;
  return a + std::log2(1 + std::exp2(b - a)) + 1e-9;
}

XfProgram::Bounds XfProgram::bounds() const {
  Bounds b;
  double lo = 0, hi = 0;  // running scale, as instance() accumulates it
  for (const Group& g : groups_) {
    const bool array = g.dimension >= 0;
    const std::int64_t most =
        array ? dimension_counts_[static_cast<std::size_t>(g.dimension)] - 1 : g.repeat;
    if (most == 0 || g.ops.empty()) continue;
    // One application: its scale, and a bound on its translation (a -t adds |d| <= √3·max|d_i|,
    // the scales after it in the group multiply it, rotations and mirrors keep lengths).
    double glog = 0, offset = -std::numeric_limits<double>::infinity();
    for (const XfStep& op : g.ops) {
      if (op.option == TransformOption::Translate) {
        const double m = std::fmax(std::fabs(op.operand[0]),
                                   std::fmax(std::fabs(op.operand[1]), std::fabs(op.operand[2])));
        if (m > 0) offset = log2_sum(offset, std::log2(m) + 0.8);
      } else if (op.option == TransformOption::Scale) {
        glog += log2_abs(op.operand[0]);
        offset += log2_abs(op.operand[0]);
      }
    }
    const double n = static_cast<double>(most);
    // Applied n times (arrays: 0 to n times): scale factor s^n at most (s^0 = 1 at least); the
    // translation sums n terms of at most |v|·max(1, s^n) each.
    const double g_hi = array ? std::fmax(0.0, n * glog) : n * glog;
    const double g_lo = array ? std::fmin(0.0, n * glog) : n * glog;
    lo += g_lo;
    hi += g_hi;
    if (hi > 1023.99) b.partial_overflow = true;
    if (hi > 1023.99 || lo < -1022) b.partial_out_of_range = true;
    b.log2_offset =
        log2_sum(b.log2_offset + g_hi, offset + std::log2(n) + std::fmax(0.0, n * glog));
  }
  b.log2_scale_lo = lo;
  b.log2_scale_hi = hi;
  return b;
}

Transform XfProgram::instance(std::span<const std::int64_t> index) const {
  ++numerics::work_counters().transform_builds;
  std::uint32_t issues = issues_;
  if (!index.empty() && index.size() != dimension_counts_.size()) issues |= kXfIndexOutOfRange;
  for (std::size_t d = 0; d < index.size() && d < dimension_counts_.size(); ++d)
    if (index[d] < 0 || index[d] >= dimension_counts_[d]) issues |= kXfIndexOutOfRange;
  if (issues & kTransformErrors) return finish({}, 1, false, issues, 0);

  Affine total;
  bool have = false;
  double scale = 1, log2_scale = 0;
  bool reversed = false;
  for (const Group& g : groups_) {
    std::int64_t n = g.repeat;
    if (g.dimension >= 0) n = index.empty() ? 0 : index[static_cast<std::size_t>(g.dimension)];
    if (n == 0 || g.ops.empty()) continue;
    // Scale and parity of one application, from the options themselves (exact bookkeeping, and
    // the binary logarithm catches overflow that a product of doubles would hide).
    double gs = 1, glog = 0;
    bool grev = false;
    for (const XfStep& op : g.ops) {
      if (op.option == TransformOption::Scale) {
        gs *= std::fabs(op.operand[0]);
        glog += log2_abs(op.operand[0]);
        grev ^= op.operand[0] < 0;
      } else if (op.option == TransformOption::MirrorX || op.option == TransformOption::MirrorY ||
                 op.option == TransformOption::MirrorZ) {
        grev = !grev;
      }
    }
    const double nd = static_cast<double>(n);
    log2_scale += nd * glog;
    if (log2_scale > 1023.99 || log2_scale < -1022) return finish({}, 1, false, issues, log2_scale);
    scale *= std::pow(gs, nd);
    reversed ^= grev && (n % 2 != 0);
    SingleAxisForm form;
    const Affine piece =
        single_axis_form(g.ops, form) ? power_single_axis(form, nd) : power_general(g.ops, n);
    total = have ? then(total, piece) : piece;
    have = true;
  }
  return finish(total, scale, reversed, issues, log2_scale);
}

}  // namespace mgf::geometry
