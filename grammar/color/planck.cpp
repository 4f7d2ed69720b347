#include "grammar/color/planck.hpp"

#include <cmath>

#include "grammar/color/cie_tables.hpp"
#include "grammar/numerics/work_counters.hpp"

namespace mgf::color {

double planck_relative(double lambda, double lambda_r, double kelvin, double c2) {
  if (!(kelvin > 0) || !(lambda > 0) || !(lambda_r > 0) || !(c2 > 0)) return 0;
  if (lambda == lambda_r) return 1;
  const double q = lambda_r / lambda, q2 = q * q;
  const double ratio5 = q2 * q2 * q;
  if (std::isinf(kelvin)) return ratio5 * (lambda / lambda_r);
  const double c2_nm = c2 * 1e9;    // nm·K
  const double a = c2_nm / kelvin;  // may be +inf for subnormal temperatures: handled below
  const double x = a / lambda, xr = a / lambda_r;
  double g;
  if (x <= 1) {
    g = std::expm1(xr) / std::expm1(x);
  } else {
    const double d = a * (1 / lambda_r - 1 / lambda);  // xr - x, negative when lambda < lambda_r
    g = std::exp(d) * (-std::expm1(-xr)) / (-std::expm1(-x));
  }
  const double r = ratio5 * g;
  return std::isfinite(r) ? r : 0;
}

Xyz blackbody_xyz(double kelvin, double c2, bool* ok) {
  if (ok) *ok = false;
  if (!(kelvin > 0) || !(c2 > 0) || !std::isfinite(c2)) return {};
  const auto cmf = cie1931_2deg();
  const double lambda_r = kCmfLast;
  double x = 0, y = 0, z = 0;
  for (const CmfSample& s : cmf) {
    const double b = planck_relative(s.wavelength, lambda_r, kelvin, c2);
    x += b * s.x;
    y += b * s.y;
    z += b * s.z;
  }
  numerics::work_counters().spectral_samples += cmf.size();
  if (!(y > 0) || !std::isfinite(x + y + z)) return {};
  if (ok) *ok = true;
  return {x / y, 1, z / y};
}

}  // namespace mgf::color
