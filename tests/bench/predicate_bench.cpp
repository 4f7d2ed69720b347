// Predicates: wrong-sign rate and time per call, plain doubles against the exact predicate, on
// the near-degenerate input families of numerics.md §1c (the truth is GMP rationals), and the
// wrong-sign rate against coordinate magnitude with and without the power-of-two rescaling.
//   usage: predicate_bench OUT_DIR
#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "grammar/geometry/predicates.hpp"
#include "grammar/numerics/work_counters.hpp"
#include "tests/bench/bench_util.hpp"

namespace {

using namespace mgf::geometry;
using namespace mgf::bench;

struct Quad {
  Vec3 a, b, c, d;
};

int exact(const Quad& q) {
  auto r = [](double v) { return mpq_class(v); };
  const mpq_class m00 = r(q.b.x) - r(q.a.x), m01 = r(q.b.y) - r(q.a.y), m02 = r(q.b.z) - r(q.a.z);
  const mpq_class m10 = r(q.c.x) - r(q.a.x), m11 = r(q.c.y) - r(q.a.y), m12 = r(q.c.z) - r(q.a.z);
  const mpq_class m20 = r(q.d.x) - r(q.a.x), m21 = r(q.d.y) - r(q.a.y), m22 = r(q.d.z) - r(q.a.z);
  return sgn(m00 * (m11 * m22 - m12 * m21) - m01 * (m10 * m22 - m12 * m20) +
             m02 * (m10 * m21 - m11 * m20));
}

inline int sign(double v) {
  return (v > 0) - (v < 0);
}

// The two common plain-double forms.
inline int naive_abc(const Quad& q) {
  return sign(dot(cross(q.b - q.a, q.c - q.a), q.d - q.a));
}
inline int naive_d(const Quad& q) {
  const Vec3 a = q.a - q.d, b = q.b - q.d, c = q.c - q.d;
  return -sign(a.z * (b.x * c.y - c.x * b.y) + b.z * (c.x * a.y - a.x * c.y) +
               c.z * (a.x * b.y - b.x * a.y));
}

class Gen {
 public:
  explicit Gen(unsigned seed) : rng_(seed) {}
  double u(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  Vec3 p(double lo = -1, double hi = 1) { return {u(lo, hi), u(lo, hi), u(lo, hi)}; }
  double jitter(double v, int ulps) {
    const int k = std::uniform_int_distribution<int>(-ulps, ulps)(rng_);
    for (int i = 0; i < std::abs(k); ++i) v = std::nextafter(v, k > 0 ? INFINITY : -INFINITY);
    return v;
  }
  Quad random() { return {p(), p(), p(), p()}; }
  Quad near_coplanar(double offset) {
    const Vec3 o{offset, offset, offset};
    const Vec3 a = o + p(), b = o + p(), c = o + p();
    const Vec3 d = a + u(-1, 2) * (b - a) + u(-1, 2) * (c - a);
    return {a, b, c, {jitter(d.x, 2), jitter(d.y, 2), jitter(d.z, 2)}};
  }
  Quad integer_coplanar() {
    auto i = [&](double r) { return std::round(u(-r, r)); };
    const Vec3 a{i(0x1p29), i(0x1p29), i(0x1p29)};
    const Vec3 uu{i(32768), i(32768), i(32768)}, vv{i(32768), i(32768), i(32768)};
    return {a, a + uu, a + vv, a + i(8192) * uu + i(8192) * vv};
  }
  Quad collinear_triple() {
    const Vec3 a = p(), c = p();
    const Vec3 b = a + u(-1, 2) * (c - a);
    return {a, {jitter(b.x, 1), jitter(b.y, 1), jitter(b.z, 1)}, c, p()};
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = out_dir(argc, argv);
  constexpr int kCases = 100000;
  Gen g(20240601);
  struct Family {
    std::string name;
    std::vector<Quad> q;
    std::vector<int> truth;
  };
  std::vector<Family> families = {{"random, coordinates in [-1, 1]", {}, {}},
                                  {"d on plane(abc) ± 2 ulp", {}, {}},
                                  {"same, coordinates ≈ 1e3 ± 1", {}, {}},
                                  {"exactly coplanar integers below 2^30", {}, {}},
                                  {"a, b, c collinear ± 1 ulp, d random", {}, {}}};
  for (int i = 0; i < kCases; ++i) {
    families[0].q.push_back(g.random());
    families[1].q.push_back(g.near_coplanar(0));
    families[2].q.push_back(g.near_coplanar(1e3));
    families[3].q.push_back(g.integer_coplanar());
    families[4].q.push_back(g.collinear_triple());
  }
  for (Family& f : families)
    for (const Quad& q : f.q) f.truth.push_back(exact(q));

  Csv csv(dir + "/predicates.csv",
          "family,plain_wrong_percent,exact_wrong_percent,plain_ns,exact_ns,gmp_ns");
  const char* short_names[] = {"random", "near-coplanar", "near-coplanar@1e3", "integer-coplanar",
                               "collinear-triple"};
  Table t(dir, "predicates",
          {"input family (1e5 cases)", "exact sign 0", "plain (b−a)×(c−a)·(d−a) wrong",
           "plain d-relative wrong", "exact predicate wrong", "filter undecided",
           "full exact evaluation", "ns plain", "ns exact predicate", "ns GMP rationals",
           "exact / plain"});
  for (std::size_t fi = 0; fi < families.size(); ++fi) {
    const Family& f = families[fi];
    int w1 = 0, w2 = 0, w3 = 0, zero = 0;
    mgf::numerics::WorkScope scope;
    for (std::size_t i = 0; i < f.q.size(); ++i) {
      w1 += naive_abc(f.q[i]) != f.truth[i];
      w2 += naive_d(f.q[i]) != f.truth[i];
      w3 += orient3d(f.q[i].a, f.q[i].b, f.q[i].c, f.q[i].d) != f.truth[i];
      zero += f.truth[i] == 0;
    }
    const double fallbacks = 100.0 * static_cast<double>(scope.delta().exact_fallbacks) / kCases;
    const double full = 100.0 * static_cast<double>(scope.delta().full_exact_evaluations) / kCases;
    const std::size_t gmp_n = 2000;  // GMP is slow: time it on a prefix
    const std::vector<double> ns = min_ns_per_call({[&] {
                                                      int s = 0;
                                                      for (const Quad& q : f.q) s += naive_abc(q);
                                                      keep(s);
                                                    },
                                                    [&] {
                                                      int s = 0;
                                                      for (const Quad& q : f.q)
                                                        s += orient3d(q.a, q.b, q.c, q.d);
                                                      keep(s);
                                                    },
                                                    [&] {
                                                      int s = 0;
                                                      for (std::size_t i = 0; i < gmp_n; ++i)
                                                        s += exact(f.q[i]);
                                                      keep(s);
                                                    }},
                                                   {kCases, kCases, static_cast<double>(gmp_n)}, 7);
    auto pct = [](int w) { return 100.0 * w / kCases; };
    t.row({f.name, percent(100.0 * zero / kCases), percent(pct(w1)), percent(pct(w2)),
           std::to_string(w3), percent(fallbacks), percent(full), fixed(ns[0], 1), fixed(ns[1], 1),
           fixed(ns[2], 0), fixed(ns[1] / ns[0], 1) + "×"});
    csv.row("{},{:.4f},{:.4f},{:.2f},{:.2f},{:.2f}", short_names[fi], pct(w1), pct(w3), ns[0],
            ns[1], ns[2]);
  }
  t.note(
      "Truth: GMP rationals on the exact binary values. Times are per call, minimum over 7 "
      "interleaved runs over the whole family (GMP over its first 2000 cases). The exact predicate "
      "is the library's orient3d: an error-bounded double filter; when it cannot decide, the "
      "adaptive stages (exact determinant of the rounded differences, then their first-order "
      "error terms); only then the full exact expansion after power-of-two rescaling (big "
      "integers when one call's coordinates span more than 2^300).");

  // Wrong-sign rate against magnitude: the near-coplanar family scaled by 10^k.
  Csv range(dir + "/predicates_range.csv", "exponent,plain,unscaled_expansion,exact");
  Table r(dir, "predicates_range",
          {"coordinate magnitude", "plain doubles wrong",
           "exact expansions without rescaling wrong", "library predicate wrong"});
  const std::vector<Quad> base(families[1].q.begin(), families[1].q.begin() + 5000);
  for (int k = -300; k <= 300; k += 25) {
    const double s = std::pow(10.0, k);
    int w1 = 0, w2 = 0, w3 = 0, n = 0;
    for (const Quad& q0 : base) {
      const Quad q{s * q0.a, s * q0.b, s * q0.c, s * q0.d};
      if (!is_finite(q.a) || !is_finite(q.b) || !is_finite(q.c) || !is_finite(q.d)) continue;
      const int truth = exact(q);
      w1 += naive_abc(q) != truth;
      w2 += detail::orient3d_expansion(q.a, q.b, q.c, q.d, false) != truth;
      w3 += orient3d(q.a, q.b, q.c, q.d) != truth;
      ++n;
    }
    const double d = n;
    range.row("{},{:.4f},{:.4f},{:.4f}", k, 100 * w1 / d, 100 * w2 / d, 100 * w3 / d);
    if (k % 50 == 0)
      r.row({fmt::format("1e{}", k), percent(100 * w1 / d), percent(100 * w2 / d),
             percent(100 * w3 / d)});
  }
  r.note("5000 near-coplanar cases (± 2 ulp) scaled by 10^k; truth by GMP on the scaled values.");
  return 0;
}
