#include "grammar/color/color.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "grammar/color/cie_tables.hpp"
#include "grammar/color/spectrum.hpp"
#include "grammar/geometry/predicates.hpp"
#include "grammar/numerics/error_free.hpp"
#include "grammar/numerics/work_counters.hpp"

namespace mgf::color {
namespace {

constexpr double kTinyY = 1e-4;
constexpr double kReferenceMinKelvin = 1000;
constexpr double kTypicalMaxKelvin = 1e6;
constexpr double kCancellation = 1e6;

ColorResult from_xyz(const Xyz& v, std::uint32_t issues, bool spectral) {
  ColorResult r;
  r.issues = issues;
  r.spectral = spectral;
  if (!r.valid()) return r;
  bool ok = false;
  const Xy c = chromaticity(v, &ok);
  if (!ok) {
    r.issues |= kColorUndefinedMix;
    return r;
  }
  r.xyz = v;
  r.xy = c;
  return r;
}

ColorResult eval(const DefaultColor&) {
  return {};
}

ColorResult eval(const ChromaticityDef& d) {
  ColorResult r;
  if (!std::isfinite(d.x) || !std::isfinite(d.y)) {
    r.issues = kColorNonFinite;
    return r;
  }
  // A subnormal y has no XYZ either (x / y, or sums of such, overflow): as y = 0.
  if (d.y < std::numeric_limits<double>::min()) r.issues |= kColorXyZeroY;
  if (d.x < 0 || d.y < 0 || d.x + d.y > 1) r.issues |= kColorXyOutOfRange;
  if (!r.valid()) return r;
  if (d.y < kTinyY) r.issues |= kColorTinyY;
  if (!inside_spectral_locus({d.x, d.y})) r.issues |= kColorOutsideLocus;
  r.xyz = xyz_from_chromaticity({d.x, d.y});
  r.xy = {d.x, d.y};
  return r;
}

ColorResult eval(const SpectrumDef& d) {
  const SpectrumXyz s = integrate_spectrum(d.lambda_min, d.lambda_max, d.samples);
  std::uint32_t issues = 0;
  auto map = [&](std::uint32_t from, std::uint32_t to) {
    if (s.issues & from) issues |= to;
  };
  map(kSpectrumBadRange, kColorSpectrumBadRange);
  map(kSpectrumNonFinite, kColorNonFinite);
  map(kSpectrumAllZero, kColorSpectrumAllZero);
  map(kSpectrumNoLuminance, kColorNoLuminance);
  map(kSpectrumNegative, kColorNegativeSamples);
  map(kSpectrumNearBlack, kColorNearBlack);
  map(kSpectrumBeyondObserver, kColorBeyondObserver);
  map(kSpectrumCoarse, kColorCoarseSpectrum);
  map(kSpectrumReferenceClips, kColorReferenceClips);
  if (!std::isfinite(d.lambda_min) || !std::isfinite(d.lambda_max)) issues |= kColorNonFinite;
  ColorResult r = from_xyz({s.xyz.x / s.xyz.y, 1, s.xyz.z / s.xyz.y}, issues, true);
  r.relative_luminance = r.valid() ? s.relative_luminance : 0;
  // Only negative lobes can carry a spectrum outside the locus.
  if (r.valid() && (issues & kColorNegativeSamples) && !inside_spectral_locus(r.xy))
    r.issues |= kColorOutsideLocus;
  return r;
}

ColorResult eval(const BlackbodyDef& d) {
  ColorResult r;
  r.spectral = true;
  if (std::isnan(d.kelvin) || !std::isfinite(d.c2) || !(d.c2 > 0)) {
    r.issues = kColorNonFinite;
    return r;
  }
  if (!(d.kelvin > 0)) {
    r.issues = kColorBadTemperature;
    return r;
  }
  if (d.kelvin < kReferenceMinKelvin) r.issues |= kColorBelowReferenceRange;
  if (d.kelvin > kTypicalMaxKelvin) r.issues |= kColorAboveTypicalRange;
  bool ok = false;
  const Xyz v = blackbody_xyz(d.kelvin, d.c2, &ok);
  if (!ok) {  // unreachable for valid input; kept so that nothing undefined can escape
    r.issues |= kColorNoLuminance;
    return r;
  }
  return from_xyz(v, r.issues, true);
}

ColorResult eval(const MixDef& d) {
  std::uint32_t issues = 0;
  if (d.terms.empty()) return from_xyz({}, kColorEmptyMix, false);
  double wmax = 0;
  bool any_spectral = false, any_xy = false;
  for (const MixTerm& t : d.terms) {
    if (!std::isfinite(t.weight)) issues |= kColorNonFinite;
    if (!t.color) {
      issues |= kColorBadOperand;
      continue;
    }
    const ColorResult& o = t.color->result();
    if (!o.valid()) issues |= kColorBadOperand;
    (o.spectral ? any_spectral : any_xy) = true;
    if (t.weight < 0) issues |= kColorNegativeWeight;
    wmax = std::fmax(wmax, std::fabs(t.weight));
  }
  if (any_spectral && any_xy) issues |= kColorMixesKinds;
  if (issues & kColorErrors) return from_xyz({}, issues, any_spectral);
  if (wmax == 0) return from_xyz({}, issues | kColorWeightSum, any_spectral);
  // Weights relative to the largest, and the operands' XYZ scaled by a power of two near the
  // largest component (exactly): ratios are all that matter, and nothing can overflow (an
  // operand of tiny y has X and Z up to 4.5e307 per unit luminance).
  double cmax = 0;
  for (const MixTerm& t : d.terms) {
    const Xyz& c = t.color->result().xyz;
    cmax = std::fmax(cmax, std::fmax(std::fabs(c.x), std::fmax(std::fabs(c.y), std::fabs(c.z))));
  }
  int e = 0;
  if (cmax > 0) std::frexp(cmax, &e);
  // A product by 2^-e rounds exactly as ldexp(x, -e) does, and costs a ninth of the nine
  // ldexp calls of three operands; 2^-e is a double for every exponent frexp gives but the
  // smallest subnormals' (there, ldexp).
  const bool by_factor = -e <= 1023;
  const double factor = by_factor ? std::ldexp(1.0, -e) : 0;
  const auto scaled = [&](double x) { return by_factor ? x * factor : std::ldexp(x, -e); };
  // The weights are scaled by a power of two (exactly, where dividing by the largest rounded),
  // and the products and sums kept with their rounding errors (an error-free product by fma, a
  // compensated sum): weights that nearly cancel (`cmix 1 w -0.9999999999999999 w`) leave a
  // difference of a few units in the last place, which plain sums lose whole (found by review:
  // that mixture of one colour showed another).
  int ew = 0;
  std::frexp(wmax, &ew);
  numerics::CompensatedSum sum, ax, ay, az;
  double abs_sum = 0;
  for (const MixTerm& t : d.terms) {
    const double w = std::ldexp(t.weight, -ew);
    const Xyz& c = t.color->result().xyz;  // Y = 1: XYZ per unit luminance
    ax.add_product(w, scaled(c.x));
    ay.add_product(w, scaled(c.y));
    az.add_product(w, scaled(c.z));
    sum.add(w);
    abs_sum += std::fabs(w);
  }
  const Xyz acc{ax.value(), ay.value(), az.value()};
  if (!(sum.value() > 0)) return from_xyz({}, issues | kColorWeightSum, any_spectral);
  if (abs_sum > kCancellation * sum.value()) issues |= kColorCancellingWeights;
  if (!(acc.x + acc.y + acc.z > 0) || !std::isfinite(acc.x + acc.y + acc.z))
    return from_xyz({}, issues | kColorUndefinedMix, any_spectral);
  ColorResult r = from_xyz({acc.x / acc.y, 1, acc.z / acc.y}, issues, any_spectral);
  if (r.valid() && (issues & kColorNegativeWeight) && !inside_spectral_locus(r.xy))
    r.issues |= kColorOutsideLocus;
  return r;
}

// The convex hull of the tabulated spectral locus, counter-clockwise (computed once).
const std::vector<geometry::Vec2>& locus_hull() {
  static const std::vector<geometry::Vec2> hull = [] {
    std::vector<geometry::Vec2> pts;
    for (const CmfSample& s : cie1931_2deg()) {
      const double sum = s.x + s.y + s.z;
      pts.push_back({s.x / sum, s.y / sum});
    }
    std::sort(pts.begin(), pts.end(), [](const geometry::Vec2& a, const geometry::Vec2& b) {
      return a.x < b.x || (a.x == b.x && a.y < b.y);
    });
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    // Andrew's monotone chain with exact orientation.
    std::vector<geometry::Vec2> h(2 * pts.size());
    std::size_t k = 0;
    for (const auto& p : pts) {
      while (k >= 2 && geometry::orient2d(h[k - 2], h[k - 1], p) <= 0) --k;
      h[k++] = p;
    }
    for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {
      while (k >= lower && geometry::orient2d(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
      h[k++] = pts[i];
    }
    h.resize(k - 1);
    return h;
  }();
  return hull;
}

}  // namespace

Xy chromaticity(const Xyz& v, bool* ok) {
  const double s = v.x + v.y + v.z;
  const bool good = std::isfinite(s) && s > 0 && std::isfinite(v.x) && std::isfinite(v.y);
  if (ok) *ok = good;
  if (!good) return {};
  return {v.x / s, v.y / s};
}

Xyz xyz_from_chromaticity(const Xy& c, bool* ok) {
  const bool good = std::isfinite(c.x) && std::isfinite(c.y) && c.y > 0;
  if (ok) *ok = good;
  if (!good) return {};
  const Xyz r{c.x / c.y, 1, (1 - c.x - c.y) / c.y};
  if (!std::isfinite(r.x) || !std::isfinite(r.z)) {  // y subnormal: the ratios overflow
    if (ok) *ok = false;
    return {};
  }
  return r;
}

Uv uv_1960(const Xy& c) {
  const double d = -2 * c.x + 12 * c.y + 3;
  return {4 * c.x / d, 6 * c.y / d};
}

bool inside_spectral_locus(const Xy& c) {
  if (!std::isfinite(c.x) || !std::isfinite(c.y)) return false;
  const auto& h = locus_hull();
  for (std::size_t i = 0; i < h.size(); ++i)
    if (geometry::orient2d(h[i], h[(i + 1) % h.size()], {c.x, c.y}) < 0) return false;
  return true;
}

ColorResult evaluate(const ColorDefinition& d) {
  ++numerics::work_counters().color_evaluations;
  return std::visit([](const auto& x) { return eval(x); }, d);
}

Color::~Color() {
  auto* mix = std::get_if<MixDef>(&definition_);
  if (!mix) return;
  std::vector<std::shared_ptr<const Color>> pending;
  for (MixTerm& t : mix->terms) pending.push_back(std::move(t.color));
  while (!pending.empty()) {
    std::shared_ptr<const Color> c = std::move(pending.back());
    pending.pop_back();
    // As the last owner, take the operands before `c` dies, so its destructor has nothing to
    // release recursively.
    if (c.use_count() == 1)
      if (auto* m = std::get_if<MixDef>(&c->definition_))
        for (MixTerm& t : m->terms) pending.push_back(std::move(t.color));
  }
}

const ColorResult& Color::result() const {
  if (const ColorResult* r = memo_.peek()) return *r;
  // Evaluate unevaluated cmix operands first, deepest first, without recursion.
  std::vector<const Color*> stack{this};
  while (!stack.empty()) {
    const Color* c = stack.back();
    if (c->memo_.ready()) {
      stack.pop_back();
      continue;
    }
    bool pushed = false;
    if (const auto* mix = std::get_if<MixDef>(&c->definition_))
      for (const MixTerm& t : mix->terms)
        if (t.color && !t.color->memo_.ready()) {
          stack.push_back(t.color.get());
          pushed = true;
        }
    if (!pushed) {
      c->memo_.get([c] { return evaluate(c->definition_); });
      stack.pop_back();
    }
  }
  return *memo_.peek();
}

}  // namespace mgf::color
