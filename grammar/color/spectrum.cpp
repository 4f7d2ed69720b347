#include "grammar/color/spectrum.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "grammar/color/cie_tables.hpp"
#include "grammar/numerics/work_counters.hpp"

namespace mgf::color {
namespace {

// Sprague (1880) quintic interpolation through equally spaced values p[0..n) (n >= 6), the method
// of CIE 167:2005 (equations 6-7 and table V), written out from the published formulas: on
// interval k, with t in [0, 1], value = Σ c[k][j]·t^j. Two extra points are extrapolated beyond
// each end with the CIE's boundary coefficients.
using Quintic = std::array<double, 6>;

void sprague(std::span<const double> v, std::vector<Quintic>& out) {
  const std::size_t n = v.size();
  std::vector<double> p(n + 4);
  for (std::size_t i = 0; i < n; ++i) p[i + 2] = v[i];
  const std::size_t m = n - 1;
  p[0] = (884 * v[0] - 1960 * v[1] + 3033 * v[2] - 2648 * v[3] + 1080 * v[4] - 180 * v[5]) / 209;
  p[1] = (508 * v[0] - 540 * v[1] + 488 * v[2] - 367 * v[3] + 144 * v[4] - 24 * v[5]) / 209;
  p[n + 2] = (-24 * v[m - 5] + 144 * v[m - 4] - 367 * v[m - 3] + 488 * v[m - 2] - 540 * v[m - 1] +
              508 * v[m]) /
             209;
  p[n + 3] = (-180 * v[m - 5] + 1080 * v[m - 4] - 2648 * v[m - 3] + 3033 * v[m - 2] -
              1960 * v[m - 1] + 884 * v[m]) /
             209;
  out.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    const double* a = p.data() + k;  // a[0..5] = P_{k-2} .. P_{k+3}
    Quintic& c = out[k];
    c[0] = a[2];
    c[1] = (2 * a[0] - 16 * a[1] + 16 * a[3] - 2 * a[4]) / 24;
    c[2] = (-a[0] + 16 * a[1] - 30 * a[2] + 16 * a[3] - a[4]) / 24;
    c[3] = (-9 * a[0] + 39 * a[1] - 70 * a[2] + 66 * a[3] - 33 * a[4] + 7 * a[5]) / 24;
    c[4] = (13 * a[0] - 64 * a[1] + 126 * a[2] - 124 * a[3] + 61 * a[4] - 12 * a[5]) / 24;
    c[5] = (-5 * a[0] + 25 * a[1] - 50 * a[2] + 50 * a[3] - 25 * a[4] + 5 * a[5]) / 24;
  }
}

double horner(const Quintic& c, double t) {
  return c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
}

struct Observer {
  std::vector<Quintic> channel[3];
};

const Observer& observer() {
  static const Observer o = [] {
    Observer r;
    const auto t = cie1931_2deg();
    std::vector<double> v(t.size());
    for (int ch = 0; ch < 3; ++ch) {
      for (std::size_t i = 0; i < t.size(); ++i)
        v[i] = ch == 0 ? t[i].x : ch == 1 ? t[i].y : t[i].z;
      sprague(v, r.channel[ch]);
    }
    return r;
  }();
  return o;
}

// The observer at wavelength w inside table interval k.
void cmf_at(int k, double w, double& x, double& y, double& z) {
  const double t = (w - (kCmfFirst + kCmfStep * k)) / kCmfStep;
  const auto i = static_cast<std::size_t>(k);
  x = horner(observer().channel[0][i], t);
  y = horner(observer().channel[1][i], t);
  z = horner(observer().channel[2][i], t);
}

// 6-point Gauss-Legendre on [-1, 1]: exact for polynomials up to degree 11 (spectrum and observer
// are both quintic on each piece, their product of degree 10).
constexpr double kNode[6] = {-0.93246951420315202781, -0.66120938646626451366,
                             -0.23861918608319690863, 0.23861918608319690863,
                             0.66120938646626451366,  0.93246951420315202781};
constexpr double kWeight[6] = {0.17132449237917034504, 0.36076157130873135736,
                               0.46791393631209771747, 0.46791393631209771747,
                               0.36076157130873135736, 0.17132449237917034504};

}  // namespace

Xyz observer_at(double w) {
  if (!(w >= kCmfFirst && w <= kCmfLast)) return {0, 0, 0};
  if (w == kCmfLast) {
    const CmfSample& last = cie1931_2deg()[kCmfCount - 1];
    return {last.x, last.y, last.z};
  }
  const int k =
      std::clamp(static_cast<int>(std::floor((w - kCmfFirst) / kCmfStep)), 0, kCmfCount - 2);
  Xyz r;
  cmf_at(k, w, r.x, r.y, r.z);
  return r;
}

double flat_spectrum_luminance() {
  static const double total = [] {
    double s = 0;
    for (const Quintic& c : observer().channel[1])
      for (int j = 0; j < 6; ++j) s += c[static_cast<std::size_t>(j)] / (j + 1);
    return s * kCmfStep;
  }();
  return total;
}

SpectrumXyz integrate_spectrum(double lo, double hi, std::span<const double> s) {
  SpectrumXyz r;
  numerics::work_counters().spectral_samples += s.size();
  if (s.size() < 2 || !std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
    r.issues |= kSpectrumBadRange;
    return r;
  }
  double peak = 0;
  bool negative = false;
  for (double v : s) {
    if (!std::isfinite(v)) {
      r.issues |= kSpectrumNonFinite;
      return r;
    }
    peak = std::fmax(peak, std::fabs(v));
    negative |= v < 0;
  }
  if (peak == 0) {
    r.issues |= kSpectrumAllZero;
    return r;
  }
  if (negative) r.issues |= kSpectrumNegative;
  if (lo < kCmfFirst || hi > kCmfLast) r.issues |= kSpectrumBeyondObserver;
  if (lo < 380 || hi > 780) r.issues |= kSpectrumReferenceClips;
  const std::size_t n = s.size();
  // Wavelengths are computed in halves, so that a range as wide as the doubles allow
  // (-1e308..1e308) has a finite step: half_step and every difference of halves are finite.
  const double half_step = (hi / 2 - lo / 2) / static_cast<double>(n - 1);
  const auto wavelength = [&](std::size_t j) {
    if (j + 1 == n) return hi;
    const double d = half_step * static_cast<double>(j);
    const double twice = 2 * d;  // exactly j·step, which overflows only for such ranges
    return std::isfinite(twice) ? lo + twice : lo + d + d;
  };
  if (half_step > 5) r.issues |= kSpectrumCoarse;

  // Scaled by a power of two that brings the peak to [1, 2): exact, and finite for any peak
  // (1/peak overflows for subnormal samples).
  const int exponent = std::ilogb(peak);
  // Sprague through the samples when there are enough of them (6), linear otherwise. Between two
  // samples that are not negative the spectrum never is: where Sprague's curve rings below zero
  // it is cut off at zero, and between two zero samples it is zero. Otherwise sparse samples
  // could give light no luminance, or a colour outside the locus, which no spectrum without
  // negative parts has. (Cutting keeps the curve's accuracy where the samples are smooth; a
  // straight piece instead loses a factor of 3 at 10 nm, tests/bench/ACCURACY.md.) Should the cut
  // curve still have no luminance (its light all in slivers between integration points), the
  // samples are joined by straight lines instead, which have light wherever a sample does.
  std::vector<double> scaled(s.begin(), s.end());
  for (double& v : scaled) v = std::ldexp(v, -exponent);
  std::vector<Quintic> pieces;
  if (n >= 6) sprague(scaled, pieces);
  for (bool sprague_spectrum = n >= 6;; sprague_spectrum = false) {
    double X = 0, Y = 0, Z = 0;
    const double a_lo = std::fmax(lo, kCmfFirst), a_hi = std::fmin(hi, kCmfLast);
    if (a_lo < a_hi) {
      // Walk the spectrum's intervals that overlap the observer; split each at table wavelengths.
      // (One piece early, in case rounding put the estimate past the one holding a_lo: a piece
      // wholly below a_lo adds nothing.)
      const auto first = static_cast<std::size_t>(std::clamp(
          std::floor((a_lo / 2 - lo / 2) / half_step) - 1, 0.0, static_cast<double>(n - 2)));
      for (std::size_t j = first; j + 1 < n; ++j) {
        const double w0 = wavelength(j), w1 = wavelength(j + 1);
        if (w0 >= a_hi) break;
        const double s0 = scaled[j], s1 = scaled[j + 1];
        auto spec = [&](double w) {
          const double t = (w / 2 - w0 / 2) / (w1 / 2 - w0 / 2);
          if (!sprague_spectrum) return s0 + t * (s1 - s0);
          if (s0 < 0 || s1 < 0) return horner(pieces[j], t);
          return s0 == 0 && s1 == 0 ? 0.0 : std::fmax(horner(pieces[j], t), 0.0);
        };
        double a = std::fmax(w0, a_lo);
        const double end = std::fmin(w1, a_hi);
        while (a < end) {
          int k = static_cast<int>(std::floor((a - kCmfFirst) / kCmfStep));
          k = std::clamp(k, 0, kCmfCount - 2);
          // Guard against a landing just below a table point through rounding.
          if (kCmfFirst + kCmfStep * (k + 1) <= a && k < kCmfCount - 2) ++k;
          const double b = std::fmin(end, kCmfFirst + kCmfStep * (k + 1));
          if (!(b > a)) break;
          const double mid = (a + b) / 2, half = (b - a) / 2;
          for (int g = 0; g < 6; ++g) {
            const double w = mid + half * kNode[g];
            double cx, cy, cz;
            cmf_at(k, w, cx, cy, cz);
            const double f = kWeight[g] * half * spec(w);
            X += f * cx;
            Y += f * cy;
            Z += f * cz;
          }
          a = b;
        }
      }
    }
    if (!(Y > 0) && !negative && sprague_spectrum) continue;  // the straight lines, then
    r.relative_luminance = Y / flat_spectrum_luminance();
    if (!(Y > 0)) {
      r.issues |= kSpectrumNoLuminance;
      return r;
    }
    if (r.relative_luminance < 1e-4) r.issues |= kSpectrumNearBlack;
    r.xyz = {X, Y, Z};
    return r;
  }
}

}  // namespace mgf::color
