// Plain 2-D and 3-D vectors of doubles for the geometry layer, and the two vector operations whose
// naive forms fail on MGF input: normalisation and length (numerics.md §2 rows 20-22: `n 1e200 0
// 0` overflows |v|², `n 3e-162 4e-162 0` underflows it). Both scale by the largest component
// first, so they are accurate for every finite non-zero vector.
#pragma once

#include <cmath>
#include <optional>

namespace mgf::geometry {

struct Vec2 {
  double x = 0, y = 0;
  friend bool operator==(const Vec2&, const Vec2&) = default;
};

struct Vec3 {
  double x = 0, y = 0, z = 0;

  constexpr double operator[](int i) const { return i == 0 ? x : i == 1 ? y : z; }
  constexpr double& operator[](int i) { return i == 0 ? x : i == 1 ? y : z; }
  friend bool operator==(const Vec3&, const Vec3&) = default;
};

constexpr Vec3 operator+(Vec3 a, Vec3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
constexpr Vec3 operator-(Vec3 a, Vec3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
constexpr Vec3 operator-(Vec3 a) {
  return {-a.x, -a.y, -a.z};
}
constexpr Vec3 operator*(double s, Vec3 a) {
  return {s * a.x, s * a.y, s * a.z};
}
constexpr Vec3 operator*(Vec3 a, double s) {
  return s * a;
}
constexpr double dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
constexpr Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

inline bool is_finite(Vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
inline double max_abs(Vec3 v) {
  return std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z)));
}

// Euclidean length without overflow or underflow of the squares. Returns +inf only when the
// length itself exceeds the double range (an infinite component included, whatever the signs);
// a NaN component gives NaN.
double length(Vec3 v);

// Unit vector in the direction of v, accurate to about 2 ulp for every finite non-zero v
// (T-geom-4). Returns nullopt for the zero vector and for non-finite components.
std::optional<Vec3> normalize(Vec3 v);

}  // namespace mgf::geometry
