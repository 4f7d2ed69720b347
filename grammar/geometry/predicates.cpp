#include "grammar/geometry/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "grammar/numerics/error_free.hpp"
#include "grammar/numerics/work_counters.hpp"

namespace mgf::geometry {
namespace {

using numerics::fast_two_sum;
using numerics::two_product;
using numerics::two_sum;

constexpr double kU = 0x1p-53;  // unit roundoff
constexpr double kOrient2dBound = (3.0 + 16.0 * kU) * kU;
constexpr double kOrient3dBound = (7.0 + 56.0 * kU) * kU;
// Bounds of the adaptive stages (Shewchuk 1997, §4.3 and §6): B after exact arithmetic on the
// rounded differences, C after adding the first-order effect of their rounding errors.
constexpr double kOrient2dBoundB = (2.0 + 12.0 * kU) * kU;
constexpr double kOrient2dBoundC = (9.0 + 64.0 * kU) * kU * kU;
constexpr double kOrient3dBoundB = (3.0 + 28.0 * kU) * kU;
constexpr double kOrient3dBoundC = (26.0 + 288.0 * kU) * kU * kU;
constexpr double kResultBound = (3.0 + 8.0 * kU) * kU;
// The adaptive stages need products of tails to stay far from underflow.
constexpr double kAdaptivePermanent = 0x1p-600;
// Below this permanent, products may have lost bits to underflow, which the relative bounds
// above do not cover; such calls go to the exact stage.
constexpr double kTinyPermanent = 0x1p-960;
// Coordinates of one call may span at most this many binary orders of magnitude for the scaled
// expansion stage to be exact (triple products of the smallest ulps stay above 2^-1074).
constexpr int kExpansionRange = 300;

// ---- Floating-point expansions -----------------------------------------------------------------
// An expansion is a sum of doubles, nonoverlapping and sorted by increasing magnitude, that
// represents a real number exactly (Priest; Shewchuk 1997). Arithmetic on it is error-free as long
// as no operation overflows or underflows, which the caller's rescaling guarantees.

// The rounding error of x = fl(a - b) (exact).
inline double two_diff_tail(double a, double b, double x) {
  const double bv = a - x;
  const double av = x + bv;
  return (a - av) + (bv - b);
}

// A fixed-capacity expansion; the sizes needed are known statically (at most 96 components for
// orient3d).
template <int Capacity>
struct Expansion {
  double c[Capacity];
  int n = 0;
  void push(double v) { c[n++] = v; }
  double most_significant() const { return n ? c[n - 1] : 0.0; }
};

// h = e + f with zero elimination.
template <int C, int A, int B>
void expansion_sum(const Expansion<A>& e, const Expansion<B>& f, Expansion<C>& h) {
  static_assert(C >= A + B);
  h.n = 0;
  int i = 0, j = 0;
  auto smaller_from_e = [&] {
    // Takes from e when |e[i]| < |f[j]| or f is exhausted.
    if (j >= f.n) return true;
    if (i >= e.n) return false;
    return std::fabs(e.c[i]) < std::fabs(f.c[j]);
  };
  if (e.n == 0 && f.n == 0) return;
  double q = smaller_from_e() ? e.c[i++] : f.c[j++];
  double qnew, hh;
  bool first = true;
  while (i < e.n || j < f.n) {
    const double next = smaller_from_e() ? e.c[i++] : f.c[j++];
    if (first) {
      fast_two_sum(next, q, qnew, hh);  // |next| >= |q| by the merge order
      first = false;
    } else {
      two_sum(q, next, qnew, hh);
    }
    q = qnew;
    if (hh != 0.0) h.push(hh);
  }
  if (q != 0.0 || h.n == 0) h.push(q);
}

// h = e * b with zero elimination.
template <int C, int A>
void scale_expansion(const Expansion<A>& e, double b, Expansion<C>& h) {
  static_assert(C >= 2 * A);
  h.n = 0;
  if (e.n == 0) return;
  double q, hh;
  two_product(e.c[0], b, q, hh);
  if (hh != 0.0) h.push(hh);
  for (int i = 1; i < e.n; ++i) {
    double p1, p0, sum;
    two_product(e.c[i], b, p1, p0);
    two_sum(q, p0, sum, hh);
    if (hh != 0.0) h.push(hh);
    fast_two_sum(p1, sum, q, hh);
    if (hh != 0.0) h.push(hh);
  }
  if (q != 0.0 || h.n == 0) h.push(q);
}

template <int A>
Expansion<A> negated(Expansion<A> e) {
  for (int i = 0; i < e.n; ++i) e.c[i] = -e.c[i];
  return e;
}

// px*qy - qx*py exactly.
Expansion<4> minor2(double px, double py, double qx, double qy) {
  Expansion<2> l, r;
  double hi, lo;
  two_product(px, qy, hi, lo);
  l.push(lo);
  l.push(hi);
  two_product(-qx, py, hi, lo);
  r.push(lo);
  r.push(hi);
  Expansion<4> out;
  expansion_sum(l, r, out);
  return out;
}

inline int sign_of(double v) {
  return (v > 0) - (v < 0);
}

// ---- Scaling
// ---------------------------------------------------------------------------------------

struct Range {
  int emax = INT32_MIN;
  int emin = INT32_MAX;
  bool any = false;
};

void widen(Range& r, double v) {
  if (v == 0) return;
  const int e = std::ilogb(v);
  r.emax = std::max(r.emax, e);
  r.emin = std::min(r.emin, e);
  r.any = true;
}

// ---- Big integers (the last resort for coordinates spanning more than 2^300) --------------------

struct BigInt {
  bool negative = false;
  std::vector<std::uint32_t> mag;  // little-endian magnitude, no leading zero limbs

  void trim() {
    while (!mag.empty() && mag.back() == 0) mag.pop_back();
    if (mag.empty()) negative = false;
  }
  int sign() const { return mag.empty() ? 0 : (negative ? -1 : 1); }
};

int compare_magnitude(const BigInt& a, const BigInt& b) {
  if (a.mag.size() != b.mag.size()) return a.mag.size() < b.mag.size() ? -1 : 1;
  for (std::size_t i = a.mag.size(); i-- > 0;)
    if (a.mag[i] != b.mag[i]) return a.mag[i] < b.mag[i] ? -1 : 1;
  return 0;
}

BigInt add_magnitudes(const BigInt& a, const BigInt& b) {
  BigInt r;
  const std::size_t n = std::max(a.mag.size(), b.mag.size());
  r.mag.resize(n + 1);
  std::uint64_t carry = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t s =
        carry + (i < a.mag.size() ? a.mag[i] : 0u) + (i < b.mag.size() ? b.mag[i] : 0u);
    r.mag[i] = static_cast<std::uint32_t>(s);
    carry = s >> 32;
  }
  r.mag[n] = static_cast<std::uint32_t>(carry);
  r.trim();
  return r;
}

// |a| - |b| with |a| >= |b|.
BigInt subtract_magnitudes(const BigInt& a, const BigInt& b) {
  BigInt r;
  r.mag.resize(a.mag.size());
  std::int64_t borrow = 0;
  for (std::size_t i = 0; i < a.mag.size(); ++i) {
    std::int64_t d = static_cast<std::int64_t>(a.mag[i]) - borrow -
                     static_cast<std::int64_t>(i < b.mag.size() ? b.mag[i] : 0u);
    borrow = d < 0;
    if (d < 0) d += std::int64_t{1} << 32;
    r.mag[i] = static_cast<std::uint32_t>(d);
  }
  r.trim();
  return r;
}

BigInt add(const BigInt& a, const BigInt& b) {
  if (a.negative == b.negative) {
    BigInt r = add_magnitudes(a, b);
    r.negative = a.negative && !r.mag.empty();
    return r;
  }
  if (compare_magnitude(a, b) >= 0) {
    BigInt r = subtract_magnitudes(a, b);
    r.negative = a.negative && !r.mag.empty();
    return r;
  }
  BigInt r = subtract_magnitudes(b, a);
  r.negative = b.negative && !r.mag.empty();
  return r;
}

BigInt negate(BigInt a) {
  if (!a.mag.empty()) a.negative = !a.negative;
  return a;
}

BigInt subtract(const BigInt& a, const BigInt& b) {
  return add(a, negate(b));
}

BigInt multiply(const BigInt& a, const BigInt& b) {
  BigInt r;
  if (a.mag.empty() || b.mag.empty()) return r;
  r.mag.assign(a.mag.size() + b.mag.size(), 0);
  for (std::size_t i = 0; i < a.mag.size(); ++i) {
    std::uint64_t carry = 0;
    for (std::size_t j = 0; j < b.mag.size(); ++j) {
      const std::uint64_t t =
          static_cast<std::uint64_t>(a.mag[i]) * b.mag[j] + r.mag[i + j] + carry;
      r.mag[i + j] = static_cast<std::uint32_t>(t);
      carry = t >> 32;
    }
    r.mag[i + b.mag.size()] = static_cast<std::uint32_t>(carry);
  }
  r.negative = a.negative != b.negative;
  r.trim();
  return r;
}

// Exact integer value of v / 2^ulp_exponent, where 2^ulp_exponent divides every input.
BigInt to_bigint(double v, int ulp_exponent) {
  BigInt r;
  if (v == 0) return r;
  const int e = std::ilogb(v);
  // The 53-bit integer significand and the shift that places it above the common unit.
  const double m = std::scalbn(std::fabs(v), 52 - e);  // integer in [2^52, 2^53) (or fewer bits)
  std::uint64_t bits = static_cast<std::uint64_t>(m);
  int shift = e - 52 - ulp_exponent;
  // Subnormals: the significand has trailing zeros below 2^-1074, strip them so shift >= 0.
  while (shift < 0) {
    bits >>= 1;
    ++shift;
  }
  const std::size_t limb = static_cast<std::size_t>(shift / 32);
  const unsigned bit = static_cast<unsigned>(shift % 32);
  r.mag.assign(limb + 4, 0);
  // bits < 2^53 shifted by < 32 bits: a value below 2^85, spread over three limbs.
  const std::uint64_t lo = bits << bit;
  const std::uint64_t hi = bit ? bits >> (64 - bit) : 0;
  r.mag[limb] = static_cast<std::uint32_t>(lo);
  r.mag[limb + 1] = static_cast<std::uint32_t>(lo >> 32);
  r.mag[limb + 2] = static_cast<std::uint32_t>(hi);
  r.negative = v < 0;
  r.trim();
  return r;
}

// The exponent of the smallest ulp among the inputs (every input is an integer multiple of
// 2^result).
int common_ulp_exponent(std::initializer_list<double> values) {
  int lowest = INT32_MAX;
  for (double v : values) {
    if (v == 0) continue;
    // Exponent of the lowest set bit: ilogb minus the significand bits that are in use.
    const int e = std::ilogb(v);
    const double m = std::scalbn(std::fabs(v), 52 - e);
    std::uint64_t bits = static_cast<std::uint64_t>(m);
    int low = e - 52;
    while ((bits & 1u) == 0) {
      bits >>= 1;
      ++low;
    }
    lowest = std::min(lowest, std::max(low, -1074));
  }
  return lowest == INT32_MAX ? 0 : lowest;
}

bool finite2(Vec2 a) {
  return std::isfinite(a.x) && std::isfinite(a.y);
}

template <int A>
double estimate(const Expansion<A>& e) {
  double s = 0;
  for (int i = 0; i < e.n; ++i) s += e.c[i];
  return s;
}

// p*q - r*t exactly (four components at most).
Expansion<4> two_two_diff(double p, double q, double r, double t) {
  Expansion<2> l, m;
  double hi, lo;
  two_product(p, q, hi, lo);
  l.push(lo);
  l.push(hi);
  two_product(-r, t, hi, lo);
  m.push(lo);
  m.push(hi);
  Expansion<4> out;
  expansion_sum(l, m, out);
  return out;
}

constexpr int kUndecided = 2;

// Stages B and C of orient2d for det[a-c; b-c] (the filter's form); kUndecided if they cannot
// certify the sign.
int orient2d_adaptive(Vec2 a, Vec2 b, Vec2 c, double permanent) {
  const double acx = a.x - c.x, bcx = b.x - c.x, acy = a.y - c.y, bcy = b.y - c.y;
  const Expansion<4> b4 = two_two_diff(acx, bcy, acy, bcx);
  double det = estimate(b4);
  if (std::fabs(det) >= kOrient2dBoundB * permanent) return sign_of(det);
  const double acxt = two_diff_tail(a.x, c.x, acx), bcxt = two_diff_tail(b.x, c.x, bcx);
  const double acyt = two_diff_tail(a.y, c.y, acy), bcyt = two_diff_tail(b.y, c.y, bcy);
  if (acxt == 0 && acyt == 0 && bcxt == 0 && bcyt == 0) return sign_of(det);  // B was exact
  const double bound = kOrient2dBoundC * permanent + kResultBound * std::fabs(det);
  det += (acx * bcyt + bcy * acxt) - (acy * bcxt + bcx * acyt);
  if (std::fabs(det) >= bound) return sign_of(det);
  return kUndecided;
}

// Stages B and C of orient3d for det[a-d; b-d; c-d] (the filter's form).
int orient3d_adaptive(Vec3 a, Vec3 b, Vec3 c, Vec3 d, double permanent) {
  const double adx = a.x - d.x, bdx = b.x - d.x, cdx = c.x - d.x;
  const double ady = a.y - d.y, bdy = b.y - d.y, cdy = c.y - d.y;
  const double adz = a.z - d.z, bdz = b.z - d.z, cdz = c.z - d.z;
  // B: the determinant of the rounded differences, exactly.
  Expansion<8> at, bt, ct;
  scale_expansion(two_two_diff(bdx, cdy, cdx, bdy), adz, at);
  scale_expansion(two_two_diff(cdx, ady, adx, cdy), bdz, bt);
  scale_expansion(two_two_diff(adx, bdy, bdx, ady), cdz, ct);
  Expansion<16> abt;
  expansion_sum(at, bt, abt);
  Expansion<24> fin;
  expansion_sum(abt, ct, fin);
  double det = estimate(fin);
  if (std::fabs(det) >= kOrient3dBoundB * permanent) return sign_of(det);
  const double adxt = two_diff_tail(a.x, d.x, adx), bdxt = two_diff_tail(b.x, d.x, bdx),
               cdxt = two_diff_tail(c.x, d.x, cdx);
  const double adyt = two_diff_tail(a.y, d.y, ady), bdyt = two_diff_tail(b.y, d.y, bdy),
               cdyt = two_diff_tail(c.y, d.y, cdy);
  const double adzt = two_diff_tail(a.z, d.z, adz), bdzt = two_diff_tail(b.z, d.z, bdz),
               cdzt = two_diff_tail(c.z, d.z, cdz);
  if (adxt == 0 && bdxt == 0 && cdxt == 0 && adyt == 0 && bdyt == 0 && cdyt == 0 && adzt == 0 &&
      bdzt == 0 && cdzt == 0)
    return sign_of(det);  // the differences were exact, so B was exact
  // C: add the terms linear in the tails.
  const double bound = kOrient3dBoundC * permanent + kResultBound * std::fabs(det);
  det += (adz * ((bdx * cdyt + cdy * bdxt) - (bdy * cdxt + cdx * bdyt)) +
          adzt * (bdx * cdy - bdy * cdx)) +
         (bdz * ((cdx * adyt + ady * cdxt) - (cdy * adxt + adx * cdyt)) +
          bdzt * (cdx * ady - cdy * adx)) +
         (cdz * ((adx * bdyt + bdy * adxt) - (ady * bdxt + bdx * adyt)) +
          cdzt * (adx * bdy - ady * bdx));
  if (std::fabs(det) >= bound) return sign_of(det);
  return kUndecided;
}

}  // namespace

namespace detail {

int orient2d_expansion(Vec2 a, Vec2 b, Vec2 c, bool rescale) {
  if (rescale) {
    Range r;
    for (double v : {a.x, a.y, b.x, b.y, c.x, c.y}) widen(r, v);
    if (!r.any) return 0;
    if (r.emax - r.emin > kExpansionRange) return orient2d_bigint(a, b, c);
    const int s = -r.emax;
    a = {std::scalbn(a.x, s), std::scalbn(a.y, s)};
    b = {std::scalbn(b.x, s), std::scalbn(b.y, s)};
    c = {std::scalbn(c.x, s), std::scalbn(c.y, s)};
  }
  // det[b-a; c-a] = ab + bc - ac with pq = px*qy - qx*py.
  const Expansion<4> ab = minor2(a.x, a.y, b.x, b.y);
  const Expansion<4> bc = minor2(b.x, b.y, c.x, c.y);
  const Expansion<4> ca = minor2(c.x, c.y, a.x, a.y);
  Expansion<8> t;
  expansion_sum(ab, bc, t);
  Expansion<12> d;
  expansion_sum(t, ca, d);
  return sign_of(d.most_significant());
}

int orient3d_expansion(Vec3 a, Vec3 b, Vec3 c, Vec3 d, bool rescale) {
  if (rescale) {
    Range r;
    for (const Vec3& p : {a, b, c, d}) {
      widen(r, p.x);
      widen(r, p.y);
      widen(r, p.z);
    }
    if (!r.any) return 0;
    if (r.emax - r.emin > kExpansionRange) return orient3d_bigint(a, b, c, d);
    const int s = -r.emax;
    auto scaled = [s](Vec3 p) {
      return Vec3{std::scalbn(p.x, s), std::scalbn(p.y, s), std::scalbn(p.z, s)};
    };
    a = scaled(a);
    b = scaled(b);
    c = scaled(c);
    d = scaled(d);
  }
  // The 4x4 determinant D of rows (p, 1), expanded along the z column:
  //   D = az*M(bcd) - bz*M(acd) + cz*M(abd) - dz*M(abc),  M(pqr) = pq + qr + rp,
  // and det[b-a; c-a; d-a] = -D.
  const Expansion<4> ab = minor2(a.x, a.y, b.x, b.y);
  const Expansion<4> ac = minor2(a.x, a.y, c.x, c.y);
  const Expansion<4> ad = minor2(a.x, a.y, d.x, d.y);
  const Expansion<4> bc = minor2(b.x, b.y, c.x, c.y);
  const Expansion<4> bd = minor2(b.x, b.y, d.x, d.y);
  const Expansion<4> cd = minor2(c.x, c.y, d.x, d.y);
  auto three = [](const Expansion<4>& p, const Expansion<4>& q, const Expansion<4>& r_neg) {
    Expansion<8> t;
    expansion_sum(p, q, t);
    Expansion<12> m;
    expansion_sum(t, negated(r_neg), m);
    return m;
  };
  const Expansion<12> m_bcd = three(bc, cd, bd);  // bc + cd + db
  const Expansion<12> m_acd = three(ac, cd, ad);  // ac + cd + da
  const Expansion<12> m_abd = three(ab, bd, ad);  // ab + bd + da
  const Expansion<12> m_abc = three(ab, bc, ac);  // ab + bc + ca
  Expansion<24> ta, tb, tc, td;
  scale_expansion(m_bcd, a.z, ta);
  scale_expansion(m_acd, -b.z, tb);
  scale_expansion(m_abd, c.z, tc);
  scale_expansion(m_abc, -d.z, td);
  Expansion<48> s1, s2;
  expansion_sum(ta, tb, s1);
  expansion_sum(tc, td, s2);
  Expansion<96> det;
  expansion_sum(s1, s2, det);
  return -sign_of(det.most_significant());
}

int orient2d_bigint(Vec2 a, Vec2 b, Vec2 c) {
  const int u = common_ulp_exponent({a.x, a.y, b.x, b.y, c.x, c.y});
  const BigInt ax = to_bigint(a.x, u), ay = to_bigint(a.y, u);
  const BigInt bax = subtract(to_bigint(b.x, u), ax), bay = subtract(to_bigint(b.y, u), ay);
  const BigInt cax = subtract(to_bigint(c.x, u), ax), cay = subtract(to_bigint(c.y, u), ay);
  return subtract(multiply(bax, cay), multiply(bay, cax)).sign();
}

int orient3d_bigint(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  const int u = common_ulp_exponent({a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z});
  auto diff = [u](double p, double q) { return subtract(to_bigint(p, u), to_bigint(q, u)); };
  const BigInt m00 = diff(b.x, a.x), m01 = diff(b.y, a.y), m02 = diff(b.z, a.z);
  const BigInt m10 = diff(c.x, a.x), m11 = diff(c.y, a.y), m12 = diff(c.z, a.z);
  const BigInt m20 = diff(d.x, a.x), m21 = diff(d.y, a.y), m22 = diff(d.z, a.z);
  const BigInt t0 = multiply(m00, subtract(multiply(m11, m22), multiply(m12, m21)));
  const BigInt t1 = multiply(m01, subtract(multiply(m10, m22), multiply(m12, m20)));
  const BigInt t2 = multiply(m02, subtract(multiply(m10, m21), multiply(m11, m20)));
  return add(subtract(t0, t1), t2).sign();
}

}  // namespace detail

int orient2d(Vec2 a, Vec2 b, Vec2 c) {
  numerics::WorkCounters& w = numerics::work_counters();
  ++w.predicate_calls;
  if (!finite2(a) || !finite2(b) || !finite2(c)) return 0;
  const double acx = a.x - c.x, bcx = b.x - c.x, acy = a.y - c.y, bcy = b.y - c.y;
  const double l = acx * bcy, r = acy * bcx;
  const double det = l - r;
  const double permanent = std::fabs(l) + std::fabs(r);
  if (std::isfinite(permanent) && permanent >= kTinyPermanent &&
      std::fabs(det) > kOrient2dBound * permanent)
    return sign_of(det);
  if (permanent == 0 && std::isfinite(det)) {
    // Both products are exactly zero only if a factor is exactly zero (no underflow: the
    // differences would be tiny but non-zero, and then permanent could still be 0 through
    // underflow, which the exact stage handles).
    if ((acx == 0 || bcy == 0) && (acy == 0 || bcx == 0)) return 0;
  }
  ++w.exact_fallbacks;
  if (std::isfinite(permanent) && permanent >= kAdaptivePermanent) {
    const int s = orient2d_adaptive(a, b, c, permanent);
    if (s != kUndecided) return s;
  }
  ++w.full_exact_evaluations;
  Range rg;
  for (double v : {a.x, a.y, b.x, b.y, c.x, c.y}) widen(rg, v);
  if (rg.any && rg.emax - rg.emin > kExpansionRange) ++w.bigint_fallbacks;
  return detail::orient2d_expansion(a, b, c, true);
}

int orient3d(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  numerics::WorkCounters& w = numerics::work_counters();
  ++w.predicate_calls;
  if (!is_finite(a) || !is_finite(b) || !is_finite(c) || !is_finite(d)) return 0;
  const double adx = a.x - d.x, bdx = b.x - d.x, cdx = c.x - d.x;
  const double ady = a.y - d.y, bdy = b.y - d.y, cdy = c.y - d.y;
  const double adz = a.z - d.z, bdz = b.z - d.z, cdz = c.z - d.z;
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  // det[a-d; b-d; c-d], which is -det[b-a; c-a; d-a].
  const double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * std::fabs(adz) +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * std::fabs(bdz) +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * std::fabs(cdz);
  if (std::isfinite(permanent) && permanent >= kTinyPermanent &&
      std::fabs(det) > kOrient3dBound * permanent)
    return -sign_of(det);
  ++w.exact_fallbacks;
  if (std::isfinite(permanent) && permanent >= kAdaptivePermanent) {
    const int s = orient3d_adaptive(a, b, c, d, permanent);
    if (s != kUndecided) return -s;
  }
  ++w.full_exact_evaluations;
  Range rg;
  for (const Vec3& p : {a, b, c, d}) {
    widen(rg, p.x);
    widen(rg, p.y);
    widen(rg, p.z);
  }
  if (rg.any && rg.emax - rg.emin > kExpansionRange) ++w.bigint_fallbacks;
  return detail::orient3d_expansion(a, b, c, d, true);
}

bool collinear(Vec3 a, Vec3 b, Vec3 c) {
  return orient2d({a.x, a.y}, {b.x, b.y}, {c.x, c.y}) == 0 &&
         orient2d({a.y, a.z}, {b.y, b.z}, {c.y, c.z}) == 0 &&
         orient2d({a.z, a.x}, {b.z, b.x}, {c.z, c.x}) == 0;
}

}  // namespace mgf::geometry
