#include "grammar/geometry/vec.hpp"

#include <cmath>

namespace mgf::geometry {

namespace {

// Between these, squares and their sums stay normal doubles, so scaling by a power of two first
// (exact) cannot change a bit of the result: the rounding of every product, sum and square root
// commutes with it, and a component whose square would be subnormal is too small to change the
// rounded sum. Inside the range the scaling (library calls) is skipped.
bool squares_in_range(double m) {
  return m >= 0x1p-400 && m <= 0x1p400;
}

}  // namespace

double length(Vec3 v) {
  // NaN for a NaN component (which max_abs() would skip); +inf for an infinite one, whatever
  // the signs of the others.
  if (std::isnan(v.x) || std::isnan(v.y) || std::isnan(v.z)) return std::nan("");
  const double m = max_abs(v);
  if (m == 0) return 0;
  if (!std::isfinite(m)) return HUGE_VAL;
  if (squares_in_range(m)) return std::sqrt(dot(v, v));
  // Scaling by a power of two near 1/m is exact and keeps the squares in range.
  const int e = std::ilogb(m);
  const Vec3 s = {std::scalbn(v.x, -e), std::scalbn(v.y, -e), std::scalbn(v.z, -e)};
  return std::scalbn(std::sqrt(dot(s, s)), e);
}

std::optional<Vec3> normalize(Vec3 v) {
  const double m = max_abs(v);
  if (!(m > 0) || !std::isfinite(m)) return std::nullopt;
  if (squares_in_range(m)) {
    const double len = std::sqrt(dot(v, v));
    return Vec3{v.x / len, v.y / len, v.z / len};
  }
  const int e = std::ilogb(m);
  // Components below 2^-1074 relative to m vanish here; they cannot affect a unit vector anyway.
  const Vec3 s = {std::scalbn(v.x, -e), std::scalbn(v.y, -e), std::scalbn(v.z, -e)};
  const double len = std::sqrt(dot(s, s));
  return Vec3{s.x / len, s.y / len, s.z / len};
}

}  // namespace mgf::geometry
