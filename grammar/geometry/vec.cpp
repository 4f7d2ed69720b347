#include "grammar/geometry/vec.hpp"

namespace mgf::geometry {

double length(Vec3 v) {
  const double m = max_abs(v);
  if (m == 0 || !std::isfinite(m)) return m == 0 ? 0.0 : m + v.x + v.y + v.z;  // 0, inf or NaN
  // Scaling by a power of two near 1/m is exact and keeps the squares in range.
  const int e = std::ilogb(m);
  const Vec3 s = {std::scalbn(v.x, -e), std::scalbn(v.y, -e), std::scalbn(v.z, -e)};
  return std::scalbn(std::sqrt(dot(s, s)), e);
}

std::optional<Vec3> normalize(Vec3 v) {
  const double m = max_abs(v);
  if (!(m > 0) || !std::isfinite(m)) return std::nullopt;
  const int e = std::ilogb(m);
  // Components below 2^-1074 relative to m vanish here; they cannot affect a unit vector anyway.
  const Vec3 s = {std::scalbn(v.x, -e), std::scalbn(v.y, -e), std::scalbn(v.z, -e)};
  const double len = std::sqrt(dot(s, s));
  return Vec3{s.x / len, s.y / len, s.z / len};
}

}  // namespace mgf::geometry
