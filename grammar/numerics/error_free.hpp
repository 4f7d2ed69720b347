// Error-free transformations of doubles: a sum or a product as its rounded value plus the exact
// rounding error, and a compensated sum built on them. Shared by the exact geometric predicates
// (expansion arithmetic) and by the colour mixer and the fold, which sum weights that may nearly
// cancel. Header-only; nothing here allocates or fails (overflow gives infinities, as `+` does).
#pragma once

#include <cmath>

namespace mgf::numerics {

// a + b = x + y exactly, |y| <= ulp(x)/2.
inline void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  y = (a - av) + (b - bv);
}

// The same where |a| >= |b| (or a == 0) is known.
inline void fast_two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  y = b - (x - a);
}

// a * b = x + y exactly (fused multiply-add gives the rounding error directly).
inline void two_product(double a, double b, double& x, double& y) {
  x = a * b;
  y = std::fma(a, b, -x);
}

// A sum of terms with the rounding errors kept beside it: as accurate as summing in twice the
// precision, then rounding once (so terms that cancel leave their true difference).
struct CompensatedSum {
  double sum = 0, error = 0;
  void add(double v) {
    double e;
    two_sum(sum, v, sum, e);
    error += e;
  }
  void add_product(double a, double b) {
    double p, e;
    two_product(a, b, p, e);
    add(p);
    error += e;
  }
  double value() const { return sum + error; }
};

}  // namespace mgf::numerics
