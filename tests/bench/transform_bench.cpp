// Arrays: drift of instance k built by repeated products against the direct (closed-form)
// instance, and the time to generate n instance matrices (numerics.md §1d).
//   usage: transform_bench OUT_DIR
#include <cmath>
#include <string>
#include <vector>

#include "grammar/geometry/transform.hpp"
#include "tests/bench/bench_util.hpp"

namespace {

using namespace mgf::geometry;
using namespace mgf::bench;
using mgf::syntax::TransformOption;

// Error of a rotation matrix about z against the exact rotation by k degrees (long double).
double error_vs_exact(const Transform& t, long double degrees) {
  const long double a = std::fmod(degrees, 360.0L) * 3.14159265358979323846264338327950288L / 180;
  const long double c = std::cos(a), s = std::sin(a);
  const long double want[3][3] = {{c, s, 0}, {-s, c, 0}, {0, 0, 1}};
  long double e = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) e = std::fmax(e, std::fabs(t.m[i][j] - want[i][j]));
  return static_cast<double>(e);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = out_dir(argc, argv);
  const XfStep rz1{TransformOption::RotateZ, {1, 0, 0}, 0};
  const Transform step = XfProgram(std::vector{rz1}).instance();
  Csv csv(dir + "/transform_drift.csv", "k,incremental,direct");
  Table drift(dir, "transform_drift",
              {"k (instance of -a n -rz 1)", "incremental M_k = M_(k-1)·R(1°)", "direct (library)",
               "bound 2·k·u"});
  Transform inc;
  const XfProgram arr(std::vector<XfStep>{{TransformOption::Array, {0, 0, 0}, 40000}, rz1});
  long k = 0;
  for (long target : {10L, 90L, 360L, 3600L, 36000L}) {
    while (k < target) inc = compose(inc, step), ++k;
    const double e_inc = error_vs_exact(inc, static_cast<long double>(target));
    const double e_dir = error_vs_exact(arr.instance({{target}}), static_cast<long double>(target));
    csv.row("{},{:.6e},{:.6e}", target, std::fmax(e_inc, 1e-18), std::fmax(e_dir, 1e-18));
    drift.row({std::to_string(target), sci(e_inc), sci(e_dir),
               sci(2.0 * static_cast<double>(target) * 0x1p-53)});
  }
  drift.note("Largest matrix-entry error against the exact rotation (long double).");

  Table cost(dir, "transform_cost",
             {"instances n", "repeated product from scratch (reference)", "incremental",
              "direct (library)", "direct, ns / instance"});
  Csv tc(dir + "/transform_cost.csv", "n,from_scratch_ms,incremental_ms,direct_ms");
  for (long n : {100L, 1000L, 10000L}) {
    const std::vector<double> ns = min_ns_per_call(
        {[&] {
           for (long i = 0; i < n; ++i) {  // instance i by i products, as the reference does
             Transform m;
             for (long j = 0; j < i; ++j) m = compose(m, step);
             keep(m);
           }
         },
         [&] {
           Transform m;
           for (long i = 0; i < n; ++i) {
             keep(m);
             m = compose(m, step);
           }
         },
         [&] {
           for (long i = 0; i < n; ++i) keep(arr.instance({{i}}));
         }},
        {1, 1, 1}, n >= 10000 ? 2 : 5);
    tc.row("{},{:.4f},{:.4f},{:.4f}", n, ns[0] / 1e6, ns[1] / 1e6, ns[2] / 1e6);
    cost.row({std::to_string(n), fixed(ns[0] / 1e6, 2) + " ms", fixed(ns[1] / 1e6, 3) + " ms",
              fixed(ns[2] / 1e6, 3) + " ms", fixed(ns[2] / static_cast<double>(n), 0)});
  }
  cost.note("Total time to produce all n instance matrices of `xf -a n -rz 1`.");
  return 0;
}
