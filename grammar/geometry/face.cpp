#include "grammar/geometry/face.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "grammar/geometry/predicates.hpp"
#include "grammar/numerics/work_counters.hpp"

namespace mgf::geometry {
namespace {

constexpr double kU = 0x1p-53;

// x·2^k, as std::scalbn but as one multiplication when 2^k is a normal double (the product of a
// double and a power of two is rounded exactly as scalbn rounds it); scalbn is a library call.
struct PowerOfTwo {
  explicit PowerOfTwo(int exponent)
      : k(exponent), factor(k >= -1022 && k <= 1023 ? std::ldexp(1.0, k) : 0) {}
  double operator()(double x) const { return factor != 0 ? x * factor : std::scalbn(x, k); }
  int k;
  double factor;
};

Vec3 centroid(std::span<const Vec3> v) {
  // Mean relative to the first vertex: keeps precision when all vertices are far from the origin.
  Vec3 sum;
  for (const Vec3& p : v) sum = sum + (p - v[0]);
  const double n = static_cast<double>(v.size());
  return v[0] + Vec3{sum.x / n, sum.y / n, sum.z / n};
}

}  // namespace

namespace {

// The Newell vector of the polygon divided by 4^e, e the binary exponent of its extent around its
// centroid: of order the polygon's area over its extent squared, so finite and free of underflow
// whatever the units. Zero (e = 0) for fewer than three vertices or no finite extent.
Vec3 scaled_newell(std::span<const Vec3> v, int& e) {
  e = 0;
  if (v.size() < 3) return {};
  const Vec3 c = centroid(v);
  // Relative to the centroid and scaled by a power of two (exact), so that the products cannot
  // overflow or underflow.
  double extent = 0;
  for (const Vec3& p : v) extent = std::fmax(extent, max_abs(p - c));
  if (!(extent > 0) || !std::isfinite(extent)) return {};
  e = std::ilogb(extent);
  auto scaled = [&](const Vec3& p) {
    const Vec3 d = p - c;
    return Vec3{std::scalbn(d.x, -e), std::scalbn(d.y, -e), std::scalbn(d.z, -e)};
  };
  Vec3 n;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec3 a = scaled(v[i]), b = scaled(v[(i + 1) % v.size()]);
    n = n + Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
  }
  return n;
}

}  // namespace

Vec3 newell_vector(std::span<const Vec3> v) {
  int e = 0;
  const Vec3 n = scaled_newell(v, e);
  return {std::scalbn(n.x, 2 * e), std::scalbn(n.y, 2 * e), std::scalbn(n.z, 2 * e)};
}

std::span<const Vec3> rescaled(std::span<const Vec3> points, std::vector<Vec3>& out) {
  double largest = 0;
  for (const Vec3& p : points)
    if (is_finite(p)) largest = std::fmax(largest, max_abs(p));
  const int k = largest > 0 ? std::ilogb(largest) : 0;
  out.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    out[i] = {std::scalbn(points[i].x, -k), std::scalbn(points[i].y, -k),
              std::scalbn(points[i].z, -k)};
  return out;
}

std::span<const Vec3> near_unit_scale(std::span<const Vec3> points, std::vector<Vec3>& out) {
  double largest = 0;
  for (const Vec3& p : points)
    if (is_finite(p)) largest = std::fmax(largest, max_abs(p));
  if (largest > 0x1p500 || (largest > 0 && largest < 0x1p-500)) return rescaled(points, out);
  return points;
}

Vec3 newell_direction(std::span<const Vec3> v) {
  // Positions beyond 2^500 may differ by more than the doubles hold (the centroid overflows):
  // only the direction is asked for, so they are brought near 1 first.
  std::vector<Vec3> near_one;
  int e = 0;
  return scaled_newell(near_unit_scale(v, near_one), e);
}

double resolvable_length(double magnitude) {
  const double m = std::fabs(magnitude);
  if (!std::isfinite(m)) return m;
  // ulp(m) = 2^(ilogb(m) - 52) for normal m; the subnormal spacing below that.
  const double ulp = m < 0x1p-1022 ? 0x1p-1074 : std::scalbn(1.0, std::ilogb(m) - 52);
  return 64 * ulp;
}

FaceAnalysis analyze_face(std::span<const Vec3> v, FaceTolerances tol) {
  ++numerics::work_counters().face_analyses;
  FaceAnalysis r;
  if (v.size() < 3) {
    r.issues |= kFaceTooFewVertices | kFaceDegenerate;
    return r;
  }
  for (const Vec3& p : v)
    if (!is_finite(p)) {
      r.issues |= kFaceNonFinite;
      return r;
    }
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i] == v[(i + 1) % v.size()]) r.issues |= kFaceRepeatedVertex;

  // Work relative to the centroid and scaled by a power of two so that the largest offset is
  // about 1: exact, and it keeps squares and products in range for any face size.
  const Vec3 c = centroid(v);
  double extent = 0;
  for (const Vec3& p : v) extent = std::fmax(extent, max_abs(p - c));
  if (!std::isfinite(extent)) {
    r.issues |= kFaceNonFinite;  // offsets beyond the double range
    return r;
  }
  const int e = extent > 0 ? std::ilogb(extent) : 0;
  const PowerOfTwo down(-e);
  std::vector<Vec3> s(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec3 d = v[i] - c;
    s[i] = {down(d.x), down(d.y), down(d.z)};
  }
  Vec3 lo = s[0], hi = s[0];
  for (const Vec3& p : s)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::fmin(lo[k], p[k]);
      hi[k] = std::fmax(hi[k], p[k]);
    }
  const double diameter = length(hi - lo);
  Vec3 n;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec3 a = s[i], b = s[(i + 1) % s.size()];
    n = n + Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
  }
  const double area = length(n) / 2;
  // Results in the caller's units; saturated rather than infinite for faces beyond 1e154.
  auto unscale = [](double x, int k) {
    const double y = std::scalbn(x, k);
    return std::isfinite(y) ? y : std::numeric_limits<double>::max();
  };
  r.area = unscale(area, 2 * e);
  r.diameter = unscale(diameter, e);

  const double m = static_cast<double>(v.size());
  const double d2 = diameter * diameter;
  if (2 * area <= 8 * m * kU * d2)
    r.issues |= kFaceDegenerate;
  else if (area < tol.sliver * d2)
    r.issues |= kFaceSliver;

  // Exact collinearity, on the caller's coordinates (the predicates rescale by themselves).
  std::size_t j = 1;
  while (j < v.size() && v[j] == v[0]) ++j;
  bool all_collinear = true;
  for (std::size_t i = j + 1; i < v.size() && all_collinear; ++i)
    if (!collinear(v[0], v[j], v[i])) all_collinear = false;
  if (all_collinear) r.issues |= kFaceCollinear | kFaceDegenerate;
  if (collinear(v[0], v[1], v[2])) r.issues |= kFaceFirstThreeCollinear;

  if (!(r.issues & kFaceDegenerate)) {
    if (const auto unit = normalize(n)) {
      r.normal = *unit;
      double dmax = 0;
      for (const Vec3& p : s) dmax = std::fmax(dmax, std::fabs(dot(p, r.normal)));
      r.max_plane_distance = unscale(dmax, e);
      if (dmax > tol.plane * diameter) r.issues |= kFaceNonPlanar;
    }
  }
  if (r.issues & kFaceDegenerate) r.issues &= ~kFaceSliver;
  return r;
}

bool reference_fan_normal_is_zero(std::span<const Vec3> vertices) {
  if (vertices.empty()) return false;
  double largest = 0;
  for (const Vec3& p : vertices) {
    const Vec3 d = p - vertices[0];
    largest =
        std::fmax(largest, std::fmax(std::fabs(d.x), std::fmax(std::fabs(d.y), std::fabs(d.z))));
  }
  if (!std::isfinite(largest)) return false;
  const double scale = largest > 0 ? std::ldexp(1.0, -std::ilogb(largest)) : 1;
  Vec3 normal{0, 0, 0};
  for (std::size_t i = 1; i + 1 < vertices.size(); ++i)
    normal = normal +
             cross((vertices[i] - vertices[0]) * scale, (vertices[i + 1] - vertices[0]) * scale);
  return dot(normal, normal) == 0;
}

}  // namespace mgf::geometry
