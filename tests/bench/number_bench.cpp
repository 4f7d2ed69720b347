// Number parsing: time per number and error for the parsers considered (numerics.md §1e):
// the syntax layer's parse_float (std::from_chars), glibc strtod, and a naive digits × 10^e
// parser, on three corpora. The correctly rounded value is strtod's (glibc rounds correctly).
//   usage: number_bench OUT_DIR
#include <clocale>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "grammar/syntax/lexical.hpp"
#include "tests/bench/bench_util.hpp"

namespace {

using namespace mgf::bench;

// Digits accumulated in 64 bits (excess digits dropped), then one multiplication or division by
// a power of ten: the classic fast and wrong parser.
double naive(std::string_view s) {
  std::size_t i = 0;
  bool neg = false;
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) neg = s[i++] == '-';
  std::uint64_t m = 0;
  int exp10 = 0, digits = 0;
  for (; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i)
    if (digits < 19)
      m = m * 10 + static_cast<std::uint64_t>(s[i] - '0'), ++digits;
    else
      ++exp10;
  if (i < s.size() && s[i] == '.')
    for (++i; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i)
      if (digits < 19) m = m * 10 + static_cast<std::uint64_t>(s[i] - '0'), ++digits, --exp10;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool eneg = false;
    if (i < s.size() && (s[i] == '-' || s[i] == '+')) eneg = s[i++] == '-';
    int e = 0;
    for (; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i)
      e = std::min(e * 10 + (s[i] - '0'), 100000);
    exp10 += eneg ? -e : e;
  }
  double v = static_cast<double>(m);
  if (exp10 < 0)
    v /= std::pow(10.0, -exp10);
  else
    v *= std::pow(10.0, exp10);
  return neg ? -v : v;
}

std::int64_t ulps(double a, double b) {
  if (a == b) return 0;
  if (!std::isfinite(a) || !std::isfinite(b)) return INT64_MAX;
  std::int64_t ia, ib;
  std::memcpy(&ia, &a, 8);
  std::memcpy(&ib, &b, 8);
  if (ia < 0) ia = INT64_MIN - ia;
  if (ib < 0) ib = INT64_MIN - ib;
  return ia > ib ? ia - ib : ib - ia;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = out_dir(argc, argv);
  std::setlocale(LC_NUMERIC, "C");
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1000, 1000);
  char buf[64];
  struct Corpus {
    std::string name;
    std::vector<std::string> words;
  };
  std::vector<Corpus> corpora = {{"MGF-like (%.12g, %.3f, integers, %.6g)", {}},
                                 {"17-digit round trip of random doubles", {}},
                                 {"hard (25-digit near-halfway, subnormal, huge exponents)", {}}};
  constexpr int kWords = 200000;
  for (int i = 0; i < kWords; ++i) {
    const double v = u(rng);
    switch (i % 4) {
      case 0:
        std::snprintf(buf, sizeof buf, "%.12g", v);
        break;
      case 1:
        std::snprintf(buf, sizeof buf, "%.3f", v);
        break;
      case 2:
        std::snprintf(buf, sizeof buf, "%d", static_cast<int>(v));
        break;
      default:
        std::snprintf(buf, sizeof buf, "%.6g", v / 7);
        break;
    }
    corpora[0].words.emplace_back(buf);
    std::uint64_t bits = rng();
    double d;
    std::memcpy(&d, &bits, 8);
    if (!std::isfinite(d)) d = 1.5;
    std::snprintf(buf, sizeof buf, "%.17g", d);
    corpora[1].words.emplace_back(buf);
    // Hard: the exact midpoint between two doubles, printed with 25 digits (then rounded), or
    // subnormals, or large exponents.
    switch (i % 3) {
      case 0: {
        const double a = std::ldexp(1.0 + static_cast<double>(rng() % 1000000) / 1e6,
                                    static_cast<int>(rng() % 200) - 100);
        const long double mid = (static_cast<long double>(a) + std::nextafter(a, INFINITY)) / 2;
        std::snprintf(buf, sizeof buf, "%.25Lg", mid);
        break;
      }
      case 1:
        std::snprintf(buf, sizeof buf, "%.17g",
                      std::ldexp(static_cast<double>(rng() % 1000000), -1074));
        break;
      default:
        std::snprintf(buf, sizeof buf, "%.15ge%d", u(rng) / 1000,
                      static_cast<int>(rng() % 600) - 300);
        break;
    }
    corpora[2].words.emplace_back(buf);
  }
  Table t(dir, "numbers",
          {"corpus (2e5 numbers)", "parser", "ns / number", "not correctly rounded", "max error",
           "time vs from_chars"});
  Csv csv(dir + "/numbers.csv",
          "corpus,from_chars_ns,strtod_ns,naive_ns,from_chars_wrong,naive_wrong");
  const char* short_names[] = {"MGF-like", "17-digit", "hard"};
  for (std::size_t c = 0; c < corpora.size(); ++c) {
    const auto& w = corpora[c].words;
    std::vector<double> ref;
    for (const auto& s : w) ref.push_back(std::strtod(s.c_str(), nullptr));
    int wrong_fc = 0, wrong_naive = 0;
    std::int64_t max_fc = 0, max_naive = 0;
    for (std::size_t i = 0; i < w.size(); ++i) {
      // The syntax layer's float grammar has no "1.5e-3e2"; every corpus word is valid MGF.
      const double a = mgf::syntax::parse_float(w[i]), b = naive(w[i]);
      wrong_fc += a != ref[i];
      wrong_naive += b != ref[i];
      max_fc = std::max(max_fc, ulps(a, ref[i]));
      max_naive = std::max(max_naive, ulps(b, ref[i]));
    }
    const std::vector<double> ns = min_ns_per_call({[&] {
                                                      double s = 0;
                                                      for (const auto& x : w)
                                                        s += mgf::syntax::parse_float(x);
                                                      keep(s);
                                                    },
                                                    [&] {
                                                      double s = 0;
                                                      for (const auto& x : w)
                                                        s += std::strtod(x.c_str(), nullptr);
                                                      keep(s);
                                                    },
                                                    [&] {
                                                      double s = 0;
                                                      for (const auto& x : w) s += naive(x);
                                                      keep(s);
                                                    }},
                                                   {kWords, kWords, kWords}, 9);
    const double n = kWords;
    auto ulp_text = [](std::int64_t m) {
      return m == 0 ? std::string("0") : fmt::format("{} ulp", m);
    };
    t.row({corpora[c].name, "**std::from_chars (syntax::parse_float)**", fixed(ns[0], 1),
           percent(100 * wrong_fc / n), ulp_text(max_fc), "1×"});
    t.row({"", "glibc strtod (locale-dependent)", fixed(ns[1], 1), "0 (reference)", "0",
           fixed(ns[1] / ns[0], 2) + "×"});
    t.row({"", "naive digits × 10^e", fixed(ns[2], 1), percent(100 * wrong_naive / n),
           max_naive > 1000000 ? std::string("> 1e6 ulp") : ulp_text(max_naive),
           fixed(ns[2] / ns[0], 2) + "×"});
    csv.row("{},{:.2f},{:.2f},{:.2f},{:.4f},{:.4f}", short_names[c], ns[0], ns[1], ns[2],
            100 * wrong_fc / n, 100 * wrong_naive / n);
  }
  t.note("Minimum over 9 interleaved runs; the words are in memory, so this is conversion only.");
  return 0;
}
