// Colour: (1) cct -> xy, error against a 1 nm reference integration and time per conversion, for
// several grids and methods; (2) cspec -> xy, error against input spacing for several integration
// strategies. All methods use the ratio form of Planck's law except "textbook", which shows what
// 1/(exp(x) - 1) does at high temperatures.
//   usage: color_bench OUT_DIR
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "grammar/color/cie_tables.hpp"
#include "grammar/color/color.hpp"
#include "grammar/color/planck.hpp"
#include "grammar/color/spectrum.hpp"
#include "tests/bench/bench_util.hpp"

namespace {

using namespace mgf::color;
using namespace mgf::bench;

// ---- cct methods -------------------------------------------------------------------------------

// A grid of observer samples: wavelengths with x̄ȳz̄ (interpolated by the library's observer).
struct Grid {
  std::vector<double> nm, x, y, z;
  double sx = 0, sy = 0, sz = 0;  // per-CMF sums, for the reference's normalisation
};

Grid grid(double lo, double hi, double step) {
  Grid g;
  for (double w = lo; w <= hi + 1e-9; w += step) {
    const Xyz o = observer_at(w);
    g.nm.push_back(w);
    g.x.push_back(o.x);
    g.y.push_back(o.y);
    g.z.push_back(o.z);
    g.sx += o.x;
    g.sy += o.y;
    g.sz += o.z;
  }
  return g;
}

Xy sum_on_grid(const Grid& g, double t, bool normalise, bool textbook = false) {
  double x = 0, y = 0, z = 0;
  const double lr = g.nm.back();
  for (std::size_t i = 0; i < g.nm.size(); ++i) {
    double b;
    if (textbook) {
      const double l = g.nm[i] * 1e-9;
      b = 1 / (std::pow(l, 5) * (std::exp(kSecondRadiationConstant / (l * t)) - 1));
    } else {
      b = planck_relative(g.nm[i], lr, t);
    }
    x += b * g.x[i];
    y += b * g.y[i];
    z += b * g.z[i];
  }
  if (normalise) x /= g.sx, y /= g.sy, z /= g.sz;
  const double s = x + y + z;
  if (!(s > 0) || !std::isfinite(s)) return {1.0 / 3, 1.0 / 3};  // what the reference returns
  return {x / s, y / s};
}

Xy ours(double t) {
  return chromaticity(blackbody_xyz(t));
}

// Kim et al. (2002) cubic spline, 1667-25000 K.
Xy kim(double t) {
  const double t1 = 1e3 / t, t2 = t1 * t1, t3 = t2 * t1;
  const double x = t <= 4000 ? -0.2661239 * t3 - 0.2343589 * t2 + 0.8776956 * t1 + 0.179910
                             : -3.0258469 * t3 + 2.1070379 * t2 + 0.2226347 * t1 + 0.240390;
  double y;
  if (t <= 2222)
    y = -1.1063814 * x * x * x - 1.34811020 * x * x + 2.18555832 * x - 0.20219683;
  else if (t <= 4000)
    y = -0.9549476 * x * x * x - 1.37418593 * x * x + 2.09137015 * x - 0.16748867;
  else
    y = 3.0817580 * x * x * x - 5.87338670 * x * x + 3.75112997 * x - 0.37001483;
  return {x, y};
}

// Lookup table over mired 0..1001 (step 1), linear interpolation, built from the default method.
struct Lut {
  std::vector<Xy> v;
  Lut() {
    for (int m = 0; m <= 1001; ++m) v.push_back(ours(m == 0 ? INFINITY : 1e6 / m));
  }
  Xy operator()(double t) const {
    const double m = std::isinf(t) ? 0 : 1e6 / t;
    const int i = std::min(static_cast<int>(m), 1000);
    const double f = m - i;
    return {v[i].x + f * (v[i + 1].x - v[i].x), v[i].y + f * (v[i + 1].y - v[i].y)};
  }
};

double dist(Xy a, Xy b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

// ---- cspec strategies --------------------------------------------------------------------------

double gaussian(double w, double centre, double fwhm) {
  const double s = fwhm / (2 * std::sqrt(2 * std::log(2.0)));
  return std::exp(-0.5 * (w - centre) * (w - centre) / (s * s));
}

// The continuous integral of the Gaussian restricted to [380, 780] against the observer.
Xy gaussian_truth(double centre, double fwhm) {
  double x = 0, y = 0, z = 0;
  const double h = 0.01;
  for (int i = 0; i <= 40000; ++i) {
    const double w = 380 + h * i, g = gaussian(w, centre, fwhm) * (i == 0 || i == 40000 ? 0.5 : 1);
    const Xyz o = observer_at(w);
    x += g * o.x, y += g * o.y, z += g * o.z;
  }
  return {x / (x + y + z), y / (x + y + z)};
}

std::vector<double> sampled(double step, double centre, double fwhm) {
  std::vector<double> v;
  for (int i = 0; 380 + step * i <= 780 + 1e-9; ++i)
    v.push_back(gaussian(380 + step * i, centre, fwhm));
  return v;
}

Xy strategy_ours(const std::vector<double>& s) {
  const SpectrumXyz r = integrate_spectrum(380, 780, s);
  return chromaticity(r.xyz);
}

// Trapezoid on the input grid with the observer interpolated onto it (numerics.md's proposal).
Xy strategy_trapezoid(const std::vector<double>& s, double step) {
  double x = 0, y = 0, z = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double w = (i == 0 || i + 1 == s.size()) ? 0.5 : 1;
    const Xyz o = observer_at(380 + step * static_cast<double>(i));
    x += w * s[i] * o.x, y += w * s[i] * o.y, z += w * s[i] * o.z;
  }
  return {x / (x + y + z), y / (x + y + z)};
}

// The straight-line interpolant of the samples against the observer, integrated finely (accuracy
// only: what "exact integration of the linear interpolant" gives).
Xy strategy_linear(const std::vector<double>& s, double step) {
  double x = 0, y = 0, z = 0;
  const double h = 0.05;
  for (int i = 0; i <= 8000; ++i) {
    const double w = 380 + h * i, f = (w - 380) / step;
    const std::size_t j = std::min(static_cast<std::size_t>(f), s.size() - 2);
    const double t = f - static_cast<double>(j);
    const double v = (s[j] + t * (s[j + 1] - s[j])) * (i == 0 || i == 8000 ? 0.5 : 1);
    const Xyz o = observer_at(w);
    x += v * o.x, y += v * o.y, z += v * o.z;
  }
  return {x / (x + y + z), y / (x + y + z)};
}

// The reference's scheme: the spectrum on its 41-point 10 nm grid (centred 10 nm box averages of
// finer input, linear interpolation of coarser input), then per-CMF normalised sums.
Xy strategy_reference(const std::vector<double>& s, double step, const Grid& g10) {
  double x = 0, y = 0, z = 0;
  for (std::size_t k = 0; k < g10.nm.size(); ++k) {
    const double c = g10.nm[k];
    double v;
    if (step < 10) {
      double sum = 0;
      int n = 0;
      for (std::size_t i = 0; i < s.size(); ++i) {
        const double w = 380 + step * static_cast<double>(i);
        if (w >= c - 5 && w < c + 5) sum += s[i], ++n;
      }
      v = n ? sum / n : 0;
    } else {
      const double f = (c - 380) / step;
      const std::size_t j = std::min(static_cast<std::size_t>(f), s.size() - 2);
      v = s[j] + (f - static_cast<double>(j)) * (s[j + 1] - s[j]);
    }
    x += v * g10.x[k], y += v * g10.y[k], z += v * g10.z[k];
  }
  x /= g10.sx, y /= g10.sy, z /= g10.sz;
  return {x / (x + y + z), y / (x + y + z)};
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = out_dir(argc, argv);

  // ---- cct -> xy ----
  const Grid g1 = grid(360, 830, 1), g5 = grid(360, 830, 5), g5v = grid(380, 780, 5);
  const Grid g10 = grid(380, 780, 10), g10w = grid(360, 830, 10), g20 = grid(380, 780, 20);
  const Lut lut;
  std::vector<double> temps;
  for (int i = 0; i <= 300; ++i) temps.push_back(1000 * std::pow(1000.0, i / 300.0));  // 1e3..1e6
  for (double t : {1e7, 1e9, 1e12, 1e15, 1e17, 1e18, 1e19, 1e20, 1e21, 1e25, 1e50, 1e100, 1e300})
    temps.push_back(t);
  temps.push_back(INFINITY);
  std::vector<Xy> truth;
  for (double t : temps) truth.push_back(sum_on_grid(g1, t, false));

  struct Method {
    std::string name;
    std::string label;  // short, for plots
    std::string samples;
    std::function<Xy(double)> f;
    bool spline = false;
  };
  const std::vector<Method> methods = {
      {"**default: 5 nm, 360-830 nm, ratio-form Planck (library)**", "default_5nm", "95", ours},
      {"5 nm, 360-830 nm, textbook 1/(exp(x)-1)", "textbook_5nm", "95",
       [&](double t) { return sum_on_grid(g5, t, false, true); }},
      {"10 nm, 380-780 nm, per-CMF normalised (the reference's grid)", "reference_grid_10nm_norm",
       "41", [&](double t) { return sum_on_grid(g10, t, true); }},
      {"10 nm, 380-780 nm, not normalised", "10nm_380-780", "41",
       [&](double t) { return sum_on_grid(g10, t, false); }},
      {"10 nm, 360-830 nm", "10nm_360-830", "48",
       [&](double t) { return sum_on_grid(g10w, t, false); }},
      {"20 nm, 380-780 nm, per-CMF normalised", "20nm_norm", "21",
       [&](double t) { return sum_on_grid(g20, t, true); }},
      {"5 nm, 380-780 nm", "5nm_380-780", "81",
       [&](double t) { return sum_on_grid(g5v, t, false); }},
      {"lookup table over mired 0-1001, linear", "mired_LUT", "1002 entries",
       [&](double t) { return lut(t); }},
      {"Kim et al. 2002 cubic spline (1667-25000 K only)", "Kim_spline", "-", kim, true},
      {"1 nm, 360-830 nm (the reference integration)", "1nm", "471",
       [&](double t) { return sum_on_grid(g1, t, false); }},
  };
  // The reference integration against numerics.md's CVRL 1 nm truth (6 decimals).
  const double cvrl[][3] = {{1000, 0.652753, 0.344459},  {1500, 0.585721, 0.393120},
                            {2000, 0.526681, 0.413296},  {2856, 0.447539, 0.407429},
                            {4000, 0.380442, 0.376748},  {6500, 0.313527, 0.323629},
                            {10000, 0.280634, 0.288287}, {20000, 0.256457, 0.257629},
                            {1e5, 0.242581, 0.238024},   {INFINITY, 0.239876, 0.234034}};

  std::vector<std::function<void()>> jobs;
  std::vector<double> calls;
  std::vector<double> bench_t;
  for (int i = 0; i < 64; ++i) bench_t.push_back(1700 * std::pow(14.0, i / 63.0));  // 1700..24000
  for (const Method& m : methods) {
    jobs.push_back([&] {
      for (double t : bench_t) keep(m.f(t));
    });
    calls.push_back(static_cast<double>(bench_t.size()));
  }
  const std::vector<double> ns = min_ns_per_call(jobs, calls, 30);

  std::string header = "T";
  for (const Method& m : methods) header += "," + m.label;
  Csv curve(dir + "/cct_error_vs_T.csv", header);
  std::vector<std::vector<double>> curves(temps.size(), std::vector<double>(methods.size(), NAN));
  Csv pareto(dir + "/cct_pareto.csv", "method,ns,max_dxy");
  Table cct(dir, "color_cct",
            {"method", "samples", "max Δxy vs 1 nm integration, 1000 K … ∞", "same, 1667-25000 K",
             "max Δxy vs CVRL 1 nm truth (10 T)", "ns / conversion", "time vs default"});
  for (std::size_t m = 0; m < methods.size(); ++m) {
    double worst = 0, worst_mid = 0, worst_cvrl = 0;
    for (std::size_t i = 0; i < temps.size(); ++i) {
      const double t = temps[i];
      const bool mid = t >= 1667 && t <= 25000;
      if (methods[m].spline && !mid) continue;
      const double d = dist(methods[m].f(t), truth[i]);
      worst = std::fmax(worst, d);
      if (mid) worst_mid = std::fmax(worst_mid, d);
      curves[i][m] = std::fmax(d, 1e-12);
    }
    for (const auto& row : cvrl) {
      if (methods[m].spline && (row[0] < 1667 || row[0] > 25000)) continue;
      worst_cvrl = std::fmax(worst_cvrl, dist(methods[m].f(row[0]), {row[1], row[2]}));
    }
    pareto.row("{},{:.2f},{:.6e}", methods[m].label, ns[m],
               std::fmax(methods[m].spline ? worst_mid : worst, 1e-12));
    cct.row({methods[m].name, methods[m].samples, methods[m].spline ? "(range)" : sci(worst),
             sci(worst_mid), sci(worst_cvrl), fixed(ns[m], 0), fixed(ns[m] / ns[0], 2) + "×"});
  }
  for (std::size_t i = 0; i < temps.size(); ++i) {
    std::string line = fmt::format("{:.6e}", std::isinf(temps[i]) ? 1e308 : temps[i]);
    for (double v : curves[i]) line += std::isnan(v) ? ",NaN" : fmt::format(",{:.6e}", v);
    curve.row("{}", line);
  }
  // Lookup-table build cost, for the table's note.
  const auto t0 = std::chrono::steady_clock::now();
  const Lut again;
  keep(again);
  const double build_ms = seconds(t0, std::chrono::steady_clock::now()) * 1e3;
  cct.note(fmt::format(
      "Δxy is the Euclidean chromaticity distance to the 1 nm integration (Planck × the 5 nm CIE "
      "table interpolated to 1 nm by Sprague's method, 471 samples) at 314 temperatures from "
      "1000 K to 1e300 K and ∞. The CVRL column compares with the external truth: numerics.md "
      "§1b's "
      "integration with the CVRL 1 nm table at 10 temperatures (6 decimals, so 5e-7 is the floor). "
      "The two references differ by 3.9e-6, which is how far interpolating the 5 nm table moves "
      "the result, whichever interpolation: below that, accuracy claims depend on which 1 nm table "
      "one calls the observer. Time: minimum over 30 interleaved runs "
      "of 64 conversions between 1700 and 24000 K; the lookup table costs {:.1f} ms to build. "
      "Textbook Planck returns grey (1/3, 1/3) from about 1e20 K, as the reference does.",
      build_ms));

  // ---- cmix: exact XYZ mixing of memoised operands ----
  {
    const auto a = Color::make(ChromaticityDef{0.64, 0.33});
    const auto b = Color::make(BlackbodyDef{3000});
    const auto c = Color::make(SpectrumDef{400, 700, {0.1, 0.5, 1, 0.5, 0.1, 0.05, 0.02}});
    a->result(), b->result(), c->result();
    const MixDef two{{{1, a}, {2, b}}};
    const MixDef three{{{1, a}, {2, b}, {0.5, c}}};
    const std::vector<double> t = min_ns_per_call({[&] {
                                                     for (int i = 0; i < 1000; ++i)
                                                       keep(evaluate(two));
                                                   },
                                                   [&] {
                                                     for (int i = 0; i < 1000; ++i)
                                                       keep(evaluate(three));
                                                   }},
                                                  {1000, 1000}, 30);
    Table mixes(dir, "color_cmix", {"cmix", "ns / evaluation"});
    mixes.row({"2 operands (xy + cct)", fixed(t[0], 0)});
    mixes.row({"3 operands (xy + cct + cspec)", fixed(t[1], 0)});
    mixes.note(
        "Operands already evaluated (memoised), as they are when the model asks for the mix; "
        "the locus test runs only for mixes with negative weights.");
  }

  // ---- cspec -> xy against spacing ----
  const std::vector<double> spacings = {1, 2, 5, 10, 20};
  const std::vector<double> centres = {450, 530, 610};
  const std::vector<double> fwhms = {10, 20, 50, 100};
  struct Case {
    double c, w;
    Xy truth;
  };
  std::vector<Case> cases;
  for (double c : centres)
    for (double w : fwhms) cases.push_back({c, w, gaussian_truth(c, w)});
  Csv sp(dir + "/cspec_error_vs_spacing.csv",
         "spacing,default,linear_exact,trapezoid,reference_scheme,default_fwhm10,linear_fwhm10,"
         "trapezoid_fwhm10,reference_fwhm10");
  Table spec(dir, "color_cspec",
             {"input spacing", "default: Sprague spectrum × Sprague observer, exact",
              "linear spectrum × observer, exact", "trapezoid on the input grid",
              "reference scheme (10 nm box/resample, 41 sums)", "ns / sample (default)",
              "ns / sample (trapezoid)"});
  Table narrow(dir, "color_cspec_narrow",
               {"input spacing", "default", "linear, exact", "trapezoid", "reference scheme"});
  for (double step : spacings) {
    double worst[4] = {0, 0, 0, 0}, worst10[4] = {0, 0, 0, 0};
    std::vector<std::vector<double>> inputs;
    for (const Case& cs : cases) {
      const std::vector<double> s = sampled(step, cs.c, cs.w);
      inputs.push_back(s);
      const Xy r[4] = {strategy_ours(s), strategy_linear(s, step), strategy_trapezoid(s, step),
                       strategy_reference(s, step, g10)};
      for (int k = 0; k < 4; ++k) {
        const double d = dist(r[k], cs.truth);
        if (cs.w >= 20)
          worst[k] = std::fmax(worst[k], d);
        else
          worst10[k] = std::fmax(worst10[k], d);
      }
    }
    double samples = 0;
    for (const auto& s : inputs) samples += static_cast<double>(s.size());
    const std::vector<double> t = min_ns_per_call({[&] {
                                                     for (const auto& s : inputs)
                                                       keep(strategy_ours(s));
                                                   },
                                                   [&] {
                                                     for (const auto& s : inputs)
                                                       keep(strategy_trapezoid(s, step));
                                                   }},
                                                  {samples, samples}, 20);
    sp.row("{},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e}", step, worst[0], worst[1],
           worst[2], worst[3], worst10[0], worst10[1], worst10[2], worst10[3]);
    spec.row({fixed(step, 0) + " nm", sci(worst[0]), sci(worst[1]), sci(worst[2]), sci(worst[3]),
              fixed(t[0], 1), fixed(t[1], 1)});
    narrow.row({fixed(step, 0) + " nm", sci(worst10[0]), sci(worst10[1]), sci(worst10[2]),
                sci(worst10[3])});
  }
  spec.note(
      "Maximum Δxy over Gaussian spectra centred at 450, 530 and 610 nm with FWHM 20, 50 and "
      "100 nm, given over 380-780 nm at the spacing shown, against the continuous integral of the "
      "same Gaussian (restricted to 380-780 nm) with the observer. Time per input sample, minimum "
      "over 20 interleaved runs.");
  narrow.note(
      "The same for FWHM 10 nm lines, which 10 and 20 nm spacings cannot resolve whatever "
      "the method (hence the colour library flags spacings above 10 nm as coarse).");
  return 0;
}
