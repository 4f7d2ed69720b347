// Colour against external truth (numerics.md §3.2): CIE illuminant A and D65, Robertson's
// Planckian locus, the T -> ∞ and T -> 0 limits, a monochromatic line, and the cmix, cxy and cspec
// hard cases of numerics.md §2. Tolerances are those of numerics.md §3.
#include "grammar/color/color.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "grammar/color/cie_tables.hpp"
#include "grammar/color/spectrum.hpp"
#include "grammar/color/srgb.hpp"
#include "grammar/numerics/work_counters.hpp"

namespace mgf::color {
namespace {

ColorResult cct(double t, double c2 = kSecondRadiationConstant) {
  return evaluate(BlackbodyDef{t, c2});
}

void expect_xy(const ColorResult& r, double x, double y, double tol) {
  EXPECT_TRUE(r.valid()) << std::hex << r.issues;
  EXPECT_NEAR(r.xy.x, x, tol);
  EXPECT_NEAR(r.xy.y, y, tol);
}

// CIE 15:2004: illuminant A is Planck at 2848 K with c2 = 1.435e-2 m·K, xy (0.44757, 0.40745).
TEST(Blackbody, IlluminantA) {
  expect_xy(cct(2848, 1.435e-2), 0.44757, 0.40745, 2e-5);
  // The same spectrum with the modern constant: T scales with c2.
  expect_xy(cct(2848 * 1.4388 / 1.435), 0.44757, 0.40745, 2e-5);
}

// CIE 15:2004 D65 white point (0.31271, 0.32902), from the CIE's 5 nm D65 table (committed in
// tests/numerics/data, identical to ../shared/data/cie_d65_5nm.csv).
TEST(Spectrum, IlluminantD65) {
  const std::string path = std::string(MGF_SOURCE_DIR) + "/tests/numerics/data/cie_d65_5nm.csv";
  std::ifstream in(path);
  ASSERT_TRUE(in) << "missing " << path;
  std::string line;
  std::getline(in, line);  // header
  std::vector<double> nm, spd;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::string a, b;
    std::getline(f, a, ',');
    std::getline(f, b, ',');
    nm.push_back(std::stod(a));
    spd.push_back(std::stod(b));
  }
  ASSERT_EQ(nm.size(), 95u);
  const ColorResult r = evaluate(SpectrumDef{nm.front(), nm.back(), spd});
  expect_xy(r, 0.31271, 0.32902, 2e-5);
}

// The 1 nm CVRL integration of numerics.md §1b ("our 1 nm truth values"): 6-decimal values.
TEST(Blackbody, OneNanometreTruthTable) {
  struct Row {
    double t, x, y;
  };
  const Row rows[] = {{1000, 0.652753, 0.344459},  {1500, 0.585721, 0.393120},
                      {2000, 0.526681, 0.413296},  {2856, 0.447539, 0.407429},
                      {4000, 0.380442, 0.376748},  {6500, 0.313527, 0.323629},
                      {10000, 0.280634, 0.288287}, {20000, 0.256457, 0.257629},
                      {1e5, 0.242581, 0.238024},   {INFINITY, 0.239876, 0.234034}};
  // 5e-7 table rounding plus the 3.9e-7 that the 5 nm grid is measured to differ by.
  for (const Row& r : rows) {
    SCOPED_TRACE(r.t);
    expect_xy(cct(r.t), r.x, r.y, 1e-6);
  }
}

// Robertson (1968), Planckian locus in CIE 1960 (u, v) at 0-600 mired (as reproduced in Wyszecki
// & Stiles, with Lindbloom's correction of the 325 mired entry). 5-decimal table: ±1e-5.
TEST(Blackbody, RobertsonPlanckianLocus) {
  struct Row {
    double mired, u, v;
  };
  const Row rows[] = {{0, 0.18006, 0.26352},   {10, 0.18066, 0.26589},  {20, 0.18133, 0.26846},
                      {30, 0.18208, 0.27119},  {40, 0.18293, 0.27407},  {50, 0.18388, 0.27709},
                      {60, 0.18494, 0.28021},  {70, 0.18611, 0.28342},  {80, 0.18740, 0.28668},
                      {90, 0.18880, 0.28997},  {100, 0.19032, 0.29326}, {125, 0.19462, 0.30141},
                      {150, 0.19962, 0.30921}, {175, 0.20525, 0.31647}, {200, 0.21142, 0.32312},
                      {225, 0.21807, 0.32909}, {250, 0.22511, 0.33439}, {275, 0.23247, 0.33904},
                      {300, 0.24010, 0.34308}, {325, 0.24792, 0.34655}, {350, 0.25591, 0.34951},
                      {375, 0.26400, 0.35200}, {400, 0.27218, 0.35407}, {425, 0.28039, 0.35577},
                      {450, 0.28863, 0.35714}, {475, 0.29685, 0.35823}, {500, 0.30505, 0.35907},
                      {525, 0.31320, 0.35968}, {550, 0.32129, 0.36011}, {575, 0.32931, 0.36038},
                      {600, 0.33724, 0.36051}};
  for (const Row& r : rows) {
    SCOPED_TRACE(r.mired);
    const double t = r.mired == 0 ? INFINITY : 1e6 / r.mired;
    const ColorResult c = cct(t);
    ASSERT_TRUE(c.valid());
    const Uv uv = uv_1960(c.xy);
    EXPECT_NEAR(uv.u, r.u, 1e-5);
    EXPECT_NEAR(uv.v, r.v, 1e-5);
  }
}

TEST(Blackbody, Limits) {
  expect_xy(cct(INFINITY), 0.23988, 0.23403, 2e-5);
  expect_xy(cct(1e300), 0.23988, 0.23403, 2e-5);
  expect_xy(cct(1e21), 0.23988, 0.23403, 2e-5);  // the reference returns grey here
  expect_xy(cct(1), 0.73469, 0.26531, 1e-4);
  EXPECT_TRUE(cct(1).issues & kColorBelowReferenceRange);
  EXPECT_TRUE(cct(999).issues & kColorBelowReferenceRange);
  EXPECT_FALSE(cct(1000).issues & kColorBelowReferenceRange);
  EXPECT_TRUE(cct(2e6).issues & kColorAboveTypicalRange);
  EXPECT_TRUE(cct(INFINITY).issues & kColorAboveTypicalRange);
  EXPECT_EQ(cct(0).issues, kColorBadTemperature);
  EXPECT_EQ(cct(-5).issues, kColorBadTemperature);
  EXPECT_EQ(cct(NAN).issues, kColorNonFinite);
  EXPECT_FALSE(cct(0).valid());
}

TEST(Blackbody, FiniteFromMilliKelvinToDoubleMax) {
  for (double e = -3; e <= 308.2; e += 0.05) {
    const double t = std::pow(10.0, e);
    const ColorResult r = cct(t);
    ASSERT_TRUE(r.valid()) << t;
    ASSERT_TRUE(std::isfinite(r.xy.x) && std::isfinite(r.xy.y) && std::isfinite(r.xyz.x) &&
                std::isfinite(r.xyz.z))
        << t;
  }
}

TEST(Blackbody, LocusShape) {
  // x(T) strictly decreasing and y(T) unimodal over 1000 K .. 1e6 K.
  double px = 1, py = 0;
  bool falling = false;
  for (double e = 3; e <= 6; e += 0.002) {
    const ColorResult r = cct(std::pow(10.0, e));
    EXPECT_LT(r.xy.x, px) << e;
    if (r.xy.y < py) falling = true;
    if (falling) {
      EXPECT_LE(r.xy.y, py) << e;
    }
    px = r.xy.x;
    py = r.xy.y;
  }
  EXPECT_TRUE(falling);
}

TEST(Blackbody, Deterministic) {
  const ColorResult first = cct(4321.5);
  for (int i = 0; i < 1000; ++i) {
    const ColorResult r = cct(4321.5);
    ASSERT_EQ(std::memcmp(&r.xy, &first.xy, sizeof r.xy), 0);
    ASSERT_EQ(std::memcmp(&r.xyz, &first.xyz, sizeof r.xyz), 0);
  }
}

// ---- cspec
// -----------------------------------------------------------------------------------------

std::vector<double> gaussian(double lo, double hi, double step, double centre, double fwhm) {
  std::vector<double> v;
  const double sigma = fwhm / (2 * std::sqrt(2 * std::log(2.0)));
  const int n = static_cast<int>(std::lround((hi - lo) / step)) + 1;
  for (int i = 0; i < n; ++i) {
    const double w = lo + step * i;
    v.push_back(std::exp(-0.5 * (w - centre) * (w - centre) / (sigma * sigma)));
  }
  return v;
}

TEST(Spectrum, ObserverInterpolationIsExactAtTablePoints) {
  for (const CmfSample& s : cie1931_2deg()) {
    const Xyz o = observer_at(s.wavelength);
    EXPECT_DOUBLE_EQ(o.x, s.x);
    EXPECT_DOUBLE_EQ(o.y, s.y);
    EXPECT_DOUBLE_EQ(o.z, s.z);
  }
  EXPECT_EQ(observer_at(359.9).y, 0);
  EXPECT_EQ(observer_at(830.1).y, 0);
  // ∫ȳ over 360-830 nm at 1 nm is 106.857 (numerics.md §3.2, T-col-6).
  EXPECT_NEAR(flat_spectrum_luminance(), 106.857, 0.005);
}

TEST(Spectrum, EqualEnergy) {
  // 360-830 nm: (0.33331, 0.33329) ± 2e-5 (the three CMF areas differ by 0.03 %).
  expect_xy(evaluate(SpectrumDef{360, 830, std::vector<double>(471, 1.0)}), 0.33331, 0.33329, 2e-5);
  // Over 380-780 nm: (0.33334, 0.33335).
  expect_xy(evaluate(SpectrumDef{380, 780, std::vector<double>(401, 1.0)}), 0.33334, 0.33335, 2e-5);
}

TEST(Spectrum, Monochromatic520) {
  // A 1 nm-wide line at 520 nm: (0.07430, 0.83380) ± 2e-4, from the CVRL table at 520 nm.
  expect_xy(evaluate(SpectrumDef{519, 521, {0, 1, 0}}), 0.07430, 0.83380, 2e-4);
  // The same line inside a long 1 nm spectrum.
  std::vector<double> v(401, 0.0);
  v[140] = 1;
  expect_xy(evaluate(SpectrumDef{380, 780, v}), 0.07430, 0.83380, 2e-4);
}

TEST(Spectrum, SameGaussianAtDifferentSpacings) {
  // FWHM >= 50 nm given at 1, 5 and 10 nm agrees within 1e-4 (the reference fails by 3e-3).
  for (double centre : {450.0, 530.0, 610.0})
    for (double fwhm : {50.0, 100.0}) {
      SCOPED_TRACE(centre);
      SCOPED_TRACE(fwhm);
      const ColorResult fine = evaluate(SpectrumDef{380, 780, gaussian(380, 780, 1, centre, fwhm)});
      for (double step : {5.0, 10.0}) {
        const ColorResult c =
            evaluate(SpectrumDef{380, 780, gaussian(380, 780, step, centre, fwhm)});
        EXPECT_NEAR(c.xy.x, fine.xy.x, 1e-4) << step;
        EXPECT_NEAR(c.xy.y, fine.xy.y, 1e-4) << step;
      }
    }
}

TEST(Spectrum, HardCases) {
  // numerics.md §2 rows 6-11.
  EXPECT_TRUE(evaluate(SpectrumDef{380, 780, {0, 0, 0, 0}}).issues & kColorSpectrumAllZero);
  EXPECT_TRUE(evaluate(SpectrumDef{380, 780, {-1, -1}}).issues & kColorNoLuminance);
  // Negative lobes with positive luminance: a warning, not an error.
  const ColorResult lobes = evaluate(SpectrumDef{380, 780, {0.2, -0.1, 1, 1, 1, -0.1, 0.2}});
  EXPECT_TRUE(lobes.issues & kColorNegativeSamples);
  EXPECT_TRUE(lobes.valid());
  // The reference rejects this bright ramp (its luminance check pairs samples with the wrong ȳ).
  const ColorResult ramp = evaluate(SpectrumDef{380, 780, {1, 0}});
  EXPECT_TRUE(ramp.valid());
  EXPECT_EQ(ramp.issues, kColorCoarseSpectrum);  // two samples 400 nm apart
  EXPECT_TRUE(evaluate(SpectrumDef{380, 780, {1, INFINITY}}).issues & kColorNonFinite);
  EXPECT_TRUE(evaluate(SpectrumDef{380, 780, {1, NAN}}).issues & kColorNonFinite);
  EXPECT_TRUE(evaluate(SpectrumDef{380, 780, {1}}).issues & kColorSpectrumBadRange);
  EXPECT_TRUE(evaluate(SpectrumDef{500, 500, {1, 1}}).issues & kColorSpectrumBadRange);
  EXPECT_TRUE(evaluate(SpectrumDef{600, 500, {1, 1}}).issues & kColorSpectrumBadRange);
  EXPECT_TRUE(evaluate(SpectrumDef{900, 1000, {1, 1}}).issues & kColorNoLuminance);
  const ColorResult wide = evaluate(SpectrumDef{300, 900, {1, 1, 1, 1, 1, 1, 1}});
  EXPECT_TRUE(wide.valid());
  EXPECT_TRUE(wide.issues & kColorBeyondObserver);
  EXPECT_TRUE(wide.issues & kColorReferenceClips);
  EXPECT_TRUE(wide.issues & kColorCoarseSpectrum);  // 100 nm steps
  // Invisible light: all the energy in the deep red where ȳ is tiny.
  const ColorResult deep_red = evaluate(SpectrumDef{790, 830, {1, 1}});
  EXPECT_TRUE(deep_red.valid());
  EXPECT_TRUE(deep_red.issues & kColorNearBlack);
  // A huge sample (1e38 overflows float, 1e300 squares to inf) is as good as 1.
  const ColorResult huge = evaluate(SpectrumDef{380, 780, {1e300, 1e300}});
  const ColorResult one = evaluate(SpectrumDef{380, 780, {1, 1}});
  EXPECT_NEAR(huge.xy.x, one.xy.x, 1e-15);
  EXPECT_NEAR(huge.xy.y, one.xy.y, 1e-15);
}

// Samples that are not negative give a spectrum that is not negative: a colour with luminance,
// inside the spectral locus. Sprague's curve through sparse samples rings below zero (through
// 0.5 0 0 0 0.5 0.5 to Y < 0, through a lone spike to a point outside the locus); such pieces
// are drawn straight.
TEST(Spectrum, SamplesThatAreNotNegativeStayInsideTheLocus) {
  const auto check = [](const std::vector<double>& v, double lo, double hi) {
    const ColorResult r = evaluate(SpectrumDef{lo, hi, v});
    ASSERT_TRUE(r.valid()) << std::hex << r.issues;
    EXPECT_GT(r.xyz.y, 0);
    EXPECT_TRUE(inside_spectral_locus(r.xy)) << r.xy.x << " " << r.xy.y;
  };
  check({0.5, 0, 0, 0, 0.5, 0.5}, 380, 780);
  check({0, 1, 0, 0, 0, 0}, 380, 780);
  check({2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, 380, 780);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (double step : {100.0, 50.0, 25.0, 20.0, 10.0})
    for (int trial = 0; trial < 300; ++trial) {
      SCOPED_TRACE(step);
      SCOPED_TRACE(trial);
      std::vector<double> v(static_cast<std::size_t>(400 / step) + 1);
      for (double& s : v) s = u(gen) < 0.6 ? 0 : u(gen);
      if (std::all_of(v.begin(), v.end(), [](double s) { return s == 0; })) v[v.size() / 2] = 1;
      check(v, 380, 780);
    }
}

// Extreme but valid inputs: a range as wide as the doubles allow (its step overflows when
// computed as (hi - lo) / (n - 1)), and subnormal samples (1 / peak overflows). Both are flat.
TEST(Spectrum, ExtremeRangesAndSamplesAreFlat) {
  const ColorResult flat = evaluate(SpectrumDef{300, 900, {1, 1}});  // flat over the observer
  for (const SpectrumDef& d :
       {SpectrumDef{-1e308, 1e308, {1, 1}},
        SpectrumDef{-1.7976931348623157e308, DBL_MAX, {1, 1, 1}},
        SpectrumDef{300, 900, {4e-320, 4e-320}}, SpectrumDef{300, 900, {5e-324, 5e-324}}}) {
    const ColorResult r = evaluate(d);
    ASSERT_TRUE(r.valid()) << d.lambda_min << " " << std::hex << r.issues;
    EXPECT_NEAR(r.xy.x, flat.xy.x, 1e-12);
    EXPECT_NEAR(r.xy.y, flat.xy.y, 1e-12);
  }
}

TEST(Spectrum, PowerOfTwoScaleIsBitIdentical) {
  const std::vector<double> g = gaussian(380, 780, 5, 560, 80);
  const ColorResult a = evaluate(SpectrumDef{380, 780, g});
  for (int k : {-300, -1, 1, 300}) {
    std::vector<double> s = g;
    for (double& v : s) v = std::ldexp(v, k);
    const ColorResult b = evaluate(SpectrumDef{380, 780, s});
    EXPECT_EQ(std::memcmp(&a.xy, &b.xy, sizeof a.xy), 0) << k;
  }
}

// ---- cxy
// -------------------------------------------------------------------------------------------

TEST(Chromaticity, Values) {
  const ColorResult r = evaluate(ChromaticityDef{0.3127, 0.3290});
  EXPECT_EQ(r.issues, 0u);
  EXPECT_EQ(r.xy, (Xy{0.3127, 0.3290}));
  EXPECT_DOUBLE_EQ(r.xyz.x, 0.3127 / 0.3290);
  EXPECT_EQ(r.xyz.y, 1);
  EXPECT_DOUBLE_EQ(r.xyz.z, (1 - 0.3127 - 0.3290) / 0.3290);
}

TEST(Chromaticity, HardCases) {
  // numerics.md §2 rows 12-13: y = 0 must not reach a division.
  EXPECT_TRUE(evaluate(ChromaticityDef{0.5, 0}).issues & kColorXyZeroY);
  EXPECT_TRUE(evaluate(ChromaticityDef{0, 0}).issues & kColorXyZeroY);
  // y so small that x / y overflows: no XYZ either, never an infinite or zero stand-in.
  EXPECT_TRUE(evaluate(ChromaticityDef{0.5, 1e-310}).issues & kColorXyZeroY);
  EXPECT_FALSE(evaluate(ChromaticityDef{0.5, 1e-300}).issues & kColorXyZeroY);
  EXPECT_FALSE(evaluate(ChromaticityDef{0.5, 0}).valid());
  const ColorResult tiny = evaluate(ChromaticityDef{0.3, 1e-30});
  EXPECT_TRUE(tiny.issues & kColorTinyY);
  EXPECT_TRUE(tiny.issues & kColorOutsideLocus);
  EXPECT_TRUE(evaluate(ChromaticityDef{-0.1, 0.3}).issues & kColorXyOutOfRange);
  EXPECT_TRUE(evaluate(ChromaticityDef{0.6, 0.5}).issues & kColorXyOutOfRange);
  EXPECT_TRUE(evaluate(ChromaticityDef{NAN, 0.3}).issues & kColorNonFinite);
  EXPECT_TRUE(evaluate(ChromaticityDef{0.7, 0.1}).issues & kColorOutsideLocus);
  EXPECT_FALSE(evaluate(ChromaticityDef{0.64, 0.33}).issues & kColorOutsideLocus);
  // A subnormal y: the ratios overflow, which must not give inf.
  const ColorResult sub = evaluate(ChromaticityDef{0.3, 1e-310});
  EXPECT_TRUE(std::isfinite(sub.xyz.x) && std::isfinite(sub.xyz.z));
}

TEST(Chromaticity, SpectralLocus) {
  // Every tabulated spectral colour is on or inside the locus; white and the primaries are
  // inside; points just beyond the 520 nm point and below the purple line are outside.
  for (const CmfSample& s : cie1931_2deg()) {
    const double sum = s.x + s.y + s.z;
    EXPECT_TRUE(inside_spectral_locus({s.x / sum, s.y / sum})) << s.wavelength;
  }
  EXPECT_TRUE(inside_spectral_locus({1.0 / 3, 1.0 / 3}));
  EXPECT_FALSE(inside_spectral_locus({0.0743, 0.8438}));
  EXPECT_FALSE(inside_spectral_locus({0.5, 0.1}));
  EXPECT_FALSE(inside_spectral_locus({NAN, 0.3}));
}

// ---- cmix
// ------------------------------------------------------------------------------------------

std::shared_ptr<const Color> xy(double x, double y) {
  return Color::make(ChromaticityDef{x, y});
}
std::shared_ptr<const Color> spec(double centre) {
  return Color::make(SpectrumDef{380, 780, gaussian(380, 780, 5, centre, 60)});
}
std::shared_ptr<const Color> bb(double t) {
  return Color::make(BlackbodyDef{t});
}
ColorResult mix(std::initializer_list<MixTerm> terms) {
  return evaluate(MixDef{terms});
}

TEST(Mix, SameColourTwice) {
  for (const auto& a : {xy(0.45, 0.41), spec(600), bb(3000)}) {
    const ColorResult r = mix({{2.5, a}, {2.5, a}});
    EXPECT_NEAR(r.xy.x, a->result().xy.x, 1e-12);
    EXPECT_NEAR(r.xy.y, a->result().xy.y, 1e-12);
  }
}

TEST(Mix, TinyWeightKeepsColourForEveryKind) {
  // The reference moves an xy colour by up to 0.33 when it mixes it with a spectral one.
  const std::vector<std::shared_ptr<const Color>> kinds = {xy(0.64, 0.33), xy(0.3127, 0.329),
                                                           spec(520), bb(2000)};
  for (const auto& a : kinds)
    for (const auto& b : kinds) {
      const ColorResult r = mix({{1, a}, {1e-9, b}});
      EXPECT_NEAR(r.xy.x, a->result().xy.x, 1e-8);
      EXPECT_NEAR(r.xy.y, a->result().xy.y, 1e-8);
    }
}

TEST(Mix, RgbPrimariesToWhite) {
  // REFERENCE.md §5.6: these primaries and luminance weights give (0.3331, 0.3330) in the
  // reference (4 decimals); the exact additive mixture must agree.
  const ColorResult r =
      mix({{0.265, xy(0.640, 0.330)}, {0.670, xy(0.290, 0.600)}, {0.065, xy(0.150, 0.060)}});
  expect_xy(r, 0.3331, 0.3330, 1e-4);
}

TEST(Mix, AlgebraicProperties) {
  const auto a = xy(0.45, 0.41), b = spec(480), c = bb(9000);
  const ColorResult ab = mix({{1, a}, {2, b}}), ba = mix({{2, b}, {1, a}});
  EXPECT_NEAR(ab.xy.x, ba.xy.x, 1e-15);
  EXPECT_NEAR(ab.xy.y, ba.xy.y, 1e-15);
  // Associativity: mixing (a, b) first with its total weight, then c.
  const auto ab_color = Color::make(MixDef{{{1, a}, {2, b}}});
  const ColorResult nested = mix({{3, ab_color}, {4, c}});
  const ColorResult flat = mix({{1, a}, {2, b}, {4, c}});
  EXPECT_NEAR(nested.xy.x, flat.xy.x, 1e-14);
  EXPECT_NEAR(nested.xy.y, flat.xy.y, 1e-14);
  // Linearity: scaling every weight changes nothing.
  const ColorResult scaled = mix({{1e-200, a}, {2e-200, b}, {4e-200, c}});
  EXPECT_NEAR(scaled.xy.x, flat.xy.x, 1e-14);
  const ColorResult huge = mix({{1e300, a}, {2e300, b}, {4e300, c}});
  EXPECT_NEAR(huge.xy.x, flat.xy.x, 1e-14);
  EXPECT_TRUE(huge.valid());
  EXPECT_TRUE(flat.issues & kColorMixesKinds);
}

TEST(Mix, HardCases) {
  const auto a = xy(0.3, 0.3), b = xy(0.4, 0.4);
  // numerics.md §2 rows 14-17.
  EXPECT_TRUE(mix({{1, a}, {-1, b}}).issues & kColorWeightSum);
  const ColorResult neg = mix({{1, a}, {-0.5, b}});
  EXPECT_TRUE(neg.valid());
  EXPECT_TRUE(neg.issues & kColorNegativeWeight);
  EXPECT_TRUE(mix({{1, a}, {INFINITY, b}}).issues & kColorNonFinite);
  EXPECT_TRUE(mix({{1, a}, {NAN, b}}).issues & kColorNonFinite);
  // Positive total weight, but X+Y+Z <= 0: chromaticity undefined.
  const ColorResult undefined = mix({{1, xy(0.3, 0.5)}, {-0.9, xy(0.3, 0.1)}});
  EXPECT_TRUE(undefined.issues & kColorUndefinedMix);
  EXPECT_EQ(undefined.xy, Xy{});  // default grey, never NaN
  EXPECT_TRUE(mix({{1, a}, {-0.999999999, b}}).issues & kColorCancellingWeights);
  EXPECT_TRUE(evaluate(MixDef{}).issues & kColorEmptyMix);
  EXPECT_TRUE(mix({{1, a}, {1, nullptr}}).issues & kColorBadOperand);
  EXPECT_TRUE(mix({{1, a}, {1, xy(0.5, 0)}}).issues & kColorBadOperand);
  // Outside the locus through subtraction.
  EXPECT_TRUE(mix({{1, xy(0.64, 0.33)}, {-0.5, xy(0.3, 0.6)}}).issues & kColorOutsideLocus);
}

// Weights that nearly cancel: the products and sums keep their rounding errors, so what is left
// is the right colour (exact truth: a mixture of one colour is that colour; of r - r + 1e-15 g,
// g), within a few units in the last place (found by review: 0.10 and 0.06 off).
TEST(Mix, NearlyCancellingWeightsGiveTheRightColour) {
  const auto w = xy(0.3127, 0.329), r = xy(0.64, 0.33), g = xy(0.3, 0.6);
  const ColorResult one = mix({{1, w}, {-0.9999999999999999, w}});
  ASSERT_TRUE(one.valid());
  EXPECT_TRUE(one.issues & kColorCancellingWeights);
  EXPECT_NEAR(one.xy.x, 0.3127, 1e-15);
  EXPECT_NEAR(one.xy.y, 0.329, 1e-15);
  for (const double big : {1e12, 1e15, 1e16}) {
    const ColorResult left = mix({{big, r}, {1, g}, {-big, r}});
    ASSERT_TRUE(left.valid()) << big;
    EXPECT_NEAR(left.xy.x, 0.3, 1e-15) << big;
    EXPECT_NEAR(left.xy.y, 0.6, 1e-15) << big;
  }
}

TEST(Mix, LongChainEvaluatesIterativelyAndOnce) {
  // 100000 chained cmix versions (each mixing the previous one): evaluating the last one must not
  // recurse 100000 deep, and evaluates every version exactly once.
  std::vector<std::shared_ptr<const Color>> chain{xy(0.4, 0.4)};
  for (int i = 0; i < 100000; ++i)
    chain.push_back(Color::make(MixDef{{{1, chain.back()}, {1e-6, xy(0.2, 0.3)}}}));
  numerics::WorkScope scope;
  const ColorResult& r = chain.back()->result();
  EXPECT_TRUE(r.valid());
  EXPECT_EQ(scope.delta().color_evaluations, chain.size() + 100000);  // + the xy operands
  EXPECT_TRUE(chain.front()->evaluated());
}

TEST(Mix, DefaultColourIsEqualEnergyXy) {
  const ColorResult r = evaluate(DefaultColor{});
  EXPECT_EQ(r.xy, (Xy{1.0 / 3, 1.0 / 3}));
  EXPECT_EQ(r.xyz, (Xyz{1, 1, 1}));
  EXPECT_FALSE(r.spectral);
}

// ---- sRGB
// ------------------------------------------------------------------------------------------

TEST(Srgb, Whites) {
  const Srgb grey = to_srgb(Xyz{1, 1, 1});  // MGF default grey, adapted E -> D65
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(grey.linear[i], 1, 1e-12);
  EXPECT_FALSE(grey.out_of_gamut);
  EXPECT_EQ(grey.rgb8[0], 255);
  const Srgb d65 = to_srgb(xyz_from_chromaticity({0.3127, 0.3290}), {.adapt_white = false});
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(d65.linear[i], 1, 1e-12);
}

TEST(Srgb, PrimariesAndGamut) {
  const Srgb red = to_srgb(xyz_from_chromaticity({0.64, 0.33}), {.adapt_white = false});
  EXPECT_NEAR(red.linear[0], 1, 1e-12);
  EXPECT_NEAR(red.linear[1], 0, 1e-12);
  EXPECT_NEAR(red.linear[2], 0, 1e-12);
  EXPECT_FALSE(red.out_of_gamut);
  const Srgb green520 = to_srgb(xyz_from_chromaticity({0.0743, 0.8338}));
  EXPECT_TRUE(green520.out_of_gamut);
  EXPECT_GE(green520.encoded[0], 0);  // clipped for display
  const Srgb bad = to_srgb(Xyz{NAN, 1, 1});
  EXPECT_FALSE(bad.valid);
}

}  // namespace
}  // namespace mgf::color
