#include "grammar/geometry/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "grammar/geometry/face.hpp"
#include "grammar/geometry/transform.hpp"
#include "grammar/numerics/work_counters.hpp"

namespace mgf::geometry {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRelativeTiny = 1e-6;   // near-apex, thin torus, short axis, planarity
constexpr double kReferenceTiny = 1e-6;  // the reference's FTINY

int clamp_divisions(int n) {
  return std::clamp(n, 1, kMaxDivisions);
}

bool finite(double v) {
  return std::isfinite(v);
}

double magnitude(std::initializer_list<Vec3> points) {
  double m = 0;
  for (const Vec3& p : points) m = std::fmax(m, max_abs(p));
  return m;
}

// The primitive's extent (its coordinates plus its diameter, twice `size`) leaves the double
// range: it has no place, or no width, that a double can hold. Products of its sizes (its area,
// a squared radius) overflow long before that, from sizes near 1e154, but the primitive itself
// is still well defined there, and the checks and the tessellation never form them.
bool beyond_range(double magnitude, double size) {
  return !std::isfinite(magnitude + 2 * size);
}

void check_reference_rounding(std::uint32_t& issues, std::initializer_list<double> lengths) {
  for (double l : lengths)
    if (l != 0 && std::fabs(l) <= kReferenceTiny) issues |= kPrimReferenceRounds;
}

std::uint32_t check(const Sphere& s) {
  std::uint32_t i = 0;
  if (!is_finite(s.center) || !finite(s.radius)) return kPrimNonFinite;
  if (s.radius == 0) return kPrimZeroRadius;
  if (beyond_range(max_abs(s.center), std::fabs(s.radius))) return kPrimNonFinite;
  if (s.radius < 0) i |= kPrimInward;
  if (collapses_at(std::fabs(s.radius), max_abs(s.center))) i |= kPrimCollapses;
  check_reference_rounding(i, {s.radius});
  return i;
}

std::uint32_t check(const Cone& c) {
  std::uint32_t i = 0;
  if (!is_finite(c.p1) || !is_finite(c.p2) || !finite(c.r1) || !finite(c.r2)) return kPrimNonFinite;
  if (c.r1 == 0 && c.r2 == 0) i |= kPrimZeroRadius;
  if ((c.r1 < 0 && c.r2 > 0) || (c.r1 > 0 && c.r2 < 0)) i |= kPrimRadiusSigns;
  if (c.p1 == c.p2) i |= kPrimCoincidentEnds;
  if (i) return i;
  const double axis = length(c.p1 - c.p2);
  if (!finite(axis)) return kPrimNonFinite;  // the axis itself exceeds the double range
  const double a1 = std::fabs(c.r1), a2 = std::fabs(c.r2);
  const double big = std::fmax(a1, a2), small = std::fmin(a1, a2);
  if (beyond_range(magnitude({c.p1, c.p2}), std::fmax(axis, big))) return kPrimNonFinite;
  if (c.r1 < 0 || c.r2 < 0) i |= kPrimInward;
  if (small > 0 && small < kRelativeTiny * big) i |= kPrimNearApex;
  if (axis < kRelativeTiny * big) i |= kPrimShortAxis;
  const double at = magnitude({c.p1, c.p2});
  if (collapses_at(axis, at) || collapses_at(big, at) || (small > 0 && collapses_at(small, at)))
    i |= kPrimCollapses;
  check_reference_rounding(i, {c.r1, c.r2});
  return i;
}

std::uint32_t check(const Cylinder& c) {
  if (c.radius == 0 && finite(c.radius) && is_finite(c.p1) && is_finite(c.p2))
    return kPrimZeroRadius | (c.p1 == c.p2 ? kPrimCoincidentEnds : 0u);
  return check(Cone{c.p1, c.radius, c.p2, c.radius});
}

std::uint32_t check(const Ring& r) {
  std::uint32_t i = 0;
  if (!is_finite(r.center) || !is_finite(r.normal) || !finite(r.rmin) || !finite(r.rmax))
    return kPrimNonFinite;
  if (!normalize(r.normal)) i |= kPrimMissingNormal;
  if (r.rmin < 0 || r.rmin >= r.rmax) i |= kPrimBadRadii;
  if (i) return i;
  if (beyond_range(max_abs(r.center), r.rmax)) return kPrimNonFinite;
  const double at = max_abs(r.center);
  if (collapses_at(r.rmax - r.rmin, at) || (r.rmin > 0 && collapses_at(r.rmin, at)))
    i |= kPrimCollapses;
  check_reference_rounding(i, {r.rmin, r.rmax});
  return i;
}

std::uint32_t check(const Torus& t) {
  std::uint32_t i = 0;
  if (!is_finite(t.center) || !is_finite(t.normal) || !finite(t.rmin) || !finite(t.rmax))
    return kPrimNonFinite;
  if (!normalize(t.normal)) i |= kPrimMissingNormal;
  if (t.rmin == 0 && t.rmax == 0) {
    i |= kPrimZeroRadius;
  } else {
    // The reference's rule with exact zero: the orientation sign comes from rmin unless it is 0.
    const double s = t.rmin != 0 ? std::copysign(1.0, t.rmin) : std::copysign(1.0, t.rmax);
    if (s * (t.rmax - t.rmin) <= 0) i |= kPrimBadRadii;
    if (s < 0) i |= kPrimInward;
  }
  if (i & kPrimitiveErrors) return i;
  const double a = std::fabs(t.rmax / 2 - t.rmin / 2), big_r = std::fabs(t.rmin / 2 + t.rmax / 2);
  if (beyond_range(max_abs(t.center), big_r + a)) return kPrimNonFinite;
  if (a < kRelativeTiny * big_r) i |= kPrimThinTorus;
  if (collapses_at(a, max_abs(t.center))) i |= kPrimCollapses;
  check_reference_rounding(i, {t.rmin});
  return i;
}

}  // namespace

bool prism_beyond_range(const Prism& p) {
  if (!finite(p.length)) return true;
  Vec3 lo, hi;
  double at = 0;
  for (std::size_t k = 0; k < p.base.size(); ++k) {
    const Vec3& v = p.base[k];
    if (!is_finite(v)) return true;
    for (int c = 0; c < 3; ++c) {
      lo[c] = k == 0 ? v[c] : std::fmin(lo[c], v[c]);
      hi[c] = k == 0 ? v[c] : std::fmax(hi[c], v[c]);
    }
    at = std::fmax(at, max_abs(v));
  }
  return beyond_range(at, length(hi - lo) + std::fabs(p.length));
}

namespace {

std::uint32_t check(const Prism& p) {
  std::uint32_t i = 0;
  if (prism_beyond_range(p)) return kPrimNonFinite;
  if (p.length == 0) i |= kPrimZeroLength;
  if (p.base.size() < 3) return i | kPrimDegenerateBase;
  const FaceAnalysis f = analyze_face(p.base);
  if (f.issues & kFaceNonFinite) return kPrimNonFinite;
  if (f.issues & (kFaceDegenerate | kFaceNonFinite)) i |= kPrimDegenerateBase;
  if (f.issues & kFaceNonPlanar) i |= kPrimNonPlanarBase;
  if (p.length < 0) i |= kPrimInward;
  double at = 0;
  for (const Vec3& v : p.base) at = std::fmax(at, max_abs(v));
  if (p.length != 0 && collapses_at(std::fabs(p.length), at)) i |= kPrimCollapses;
  check_reference_rounding(i, {p.length});
  return i;
}

// ---- Tessellation
// ----------------------------------------------------------------------------------

// The reference's frame for an axis w: the first coordinate axis with |w_i| < 0.6, u = e_i x w
// normalised, v = w x u. (u, v, w) is right-handed; circles start at u and turn toward v.
void make_axes(Vec3 w, Vec3& u, Vec3& v) {
  int i = 0;
  while (i < 2 && std::fabs(w[i]) >= 0.6) ++i;
  Vec3 e;
  e[i] = 1;
  u = normalize(cross(e, w)).value_or(Vec3{1, 0, 0});
  v = cross(w, u);
}

class Builder {
 public:
  explicit Builder(Mesh& m) : m_(m) {}
  std::uint32_t vertex(Vec3 p) {
    m_.vertices.push_back(p);
    return static_cast<std::uint32_t>(m_.vertices.size() - 1);
  }
  void face(std::initializer_list<std::uint32_t> ids) { face(std::span(ids.begin(), ids.size())); }
  void face(std::span<const std::uint32_t> ids) {
    m_.indices.insert(m_.indices.end(), ids.begin(), ids.end());
    m_.offsets.push_back(static_cast<std::uint32_t>(m_.indices.size()));
  }

 private:
  Mesh& m_;
};

// A cone between local points p1 and p2 in the reference's layout (§8.4): apex, if any, at end 1;
// angle sense from the sign of r2; quads (P1_{i-1}, P2_{i-1}, P2_i, P1_i) or triangles
// (apex, P2_{i-1}, P2_i). Precondition: p1 != p2, not both radii 0, radii of one sign.
void cone_faces(Builder& b, Vec3 p1, double r1, Vec3 p2, double r2, int n) {
  if (r2 == 0) {
    std::swap(p1, p2);
    std::swap(r1, r2);
  }
  const double sense = r2 < 0 ? -1.0 : 1.0;
  const Vec3 w = normalize(p1 - p2).value_or(Vec3{0, 0, 1});
  Vec3 u, v;
  make_axes(w, u, v);
  const int steps = 4 * n;
  std::vector<std::uint32_t> ring1, ring2;
  ring1.reserve(static_cast<std::size_t>(steps));
  ring2.reserve(static_cast<std::size_t>(steps));
  const bool apex = r1 == 0;
  const std::uint32_t tip = apex ? b.vertex(p1) : 0;
  for (int i = 0; i < steps; ++i) {
    double s, c;
    sincos_degrees(sense * (90.0 * i / n), s, c);
    const Vec3 dir = c * u + s * v;
    ring2.push_back(b.vertex(p2 + r2 * dir));
    if (!apex) ring1.push_back(b.vertex(p1 + r1 * dir));
  }
  for (int i = 1; i <= steps; ++i) {
    const auto prev = static_cast<std::size_t>(i - 1), cur = static_cast<std::size_t>(i % steps);
    if (apex)
      b.face({tip, ring2[prev], ring2[cur]});
    else
      b.face({ring1[prev], ring2[prev], ring2[cur], ring1[cur]});
  }
}

void tessellate(const Sphere& s, int n, Mesh& m) {
  m.origin = s.center;
  Builder b(m);
  const double r = s.radius;
  double prev_z = r, prev_rho = 0;
  for (int i = 1; i <= 2 * n; ++i) {
    double sn, cs;
    sincos_degrees(90.0 * i / n, sn, cs);
    const double z = r * cs, rho = r * sn;
    cone_faces(b, {0, 0, prev_z}, prev_rho, {0, 0, z}, rho, n);
    prev_z = z;
    prev_rho = rho;
  }
}

void tessellate(const Cone& c, int n, Mesh& m) {
  m.origin = c.p2;
  Builder b(m);
  cone_faces(b, c.p1 - c.p2, c.r1, {0, 0, 0}, c.r2, n);
}

void tessellate(const Ring& r, int n, Mesh& m) {
  m.origin = r.center;
  Builder b(m);
  const Vec3 w = *normalize(r.normal);
  Vec3 u, v;
  make_axes(w, u, v);
  const int steps = 4 * n;
  std::vector<std::uint32_t> outer, inner;
  const bool disc = r.rmin == 0;
  const std::uint32_t centre = disc ? b.vertex({0, 0, 0}) : 0;
  for (int i = 0; i < steps; ++i) {
    double s, c;
    sincos_degrees(90.0 * i / n, s, c);
    const Vec3 dir = c * u + s * v;
    outer.push_back(b.vertex(r.rmax * dir));
    if (!disc) inner.push_back(b.vertex(r.rmin * dir));
  }
  for (int i = 1; i <= steps; ++i) {
    const auto prev = static_cast<std::size_t>(i - 1), cur = static_cast<std::size_t>(i % steps);
    if (disc)
      b.face({centre, outer[prev], outer[cur]});
    else
      b.face({inner[prev], outer[prev], outer[cur], inner[cur]});
  }
}

void tessellate(const Torus& t, int n, Mesh& m) {
  m.origin = t.center;
  Builder b(m);
  const Vec3 axis = *normalize(t.normal);
  const double s = t.rmin != 0 ? std::copysign(1.0, t.rmin) : std::copysign(1.0, t.rmax);
  const double a = (t.rmax - t.rmin) / 2, big_r = (t.rmin + t.rmax) / 2;
  Vec3 prev_pos = (s * a) * axis;
  double prev_rho = big_r;
  for (int i = 1; i <= 4 * n; ++i) {
    double sn, cs;
    sincos_degrees(90.0 * i / n, sn, cs);
    const Vec3 pos = (s * a * cs) * axis;
    if (i == 2 * n + 1) prev_rho = -big_r;  // inner half: negative radii face the axis
    const double rho = i <= 2 * n ? big_r + a * sn : -big_r - a * sn;
    cone_faces(b, prev_pos, prev_rho, pos, rho, n);
    prev_pos = pos;
    prev_rho = rho;
  }
}

void tessellate(const Prism& p, Mesh& m) {
  m.origin = p.base[0];
  Builder b(m);
  // (The unit normal from the face analysis, which stays finite where the Newell vector of a
  // base too large for its area to be a double overflows.)
  const Vec3 nrm = analyze_face(p.base).normal;
  const Vec3 e = (-p.length) * nrm;
  const std::size_t k = p.base.size();
  std::vector<std::uint32_t> near(k), far(k);
  for (std::size_t i = 0; i < k; ++i) near[i] = b.vertex(p.base[i] - p.base[0]);
  for (std::size_t i = 0; i < k; ++i) far[i] = b.vertex((p.base[i] - p.base[0]) + e);
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t prev = (i + k - 1) % k;
    b.face({far[i], near[i], near[prev], far[prev]});
  }
  std::vector<std::uint32_t> reversed(far.rbegin(), far.rend());
  b.face(reversed);
  b.face(near);
}

Box point_box(Vec3 p) {
  return {p, p};
}

void include(Box& b, Vec3 lo, Vec3 hi) {
  for (int k = 0; k < 3; ++k) {
    b.lo[k] = std::fmin(b.lo[k], lo[k]);
    b.hi[k] = std::fmax(b.hi[k], hi[k]);
  }
}

// Box of a circle of radius r centred at c in the plane with unit normal w.
Box disc_box(Vec3 c, Vec3 w, double r) {
  Vec3 h;
  for (int k = 0; k < 3; ++k) h[k] = std::fabs(r) * std::sqrt(std::fmax(0.0, 1 - w[k] * w[k]));
  return {c - h, c + h};
}

}  // namespace

std::uint32_t check_primitive(const Primitive& p) {
  return std::visit([](const auto& x) { return check(x); }, p);
}

double surface_area(const Primitive& prim) {
  if (check_primitive(prim) & kPrimitiveErrors) return 0;
  struct V {
    double operator()(const Sphere& s) const { return 4 * kPi * s.radius * s.radius; }
    double operator()(const Cylinder& c) const {
      return 2 * kPi * std::fabs(c.radius) * length(c.p1 - c.p2);
    }
    double operator()(const Cone& c) const {
      const double a1 = std::fabs(c.r1), a2 = std::fabs(c.r2);
      return kPi * (a1 + a2) * std::hypot(length(c.p1 - c.p2), a1 - a2);
    }
    double operator()(const Ring& r) const { return kPi * (r.rmax - r.rmin) * (r.rmax + r.rmin); }
    double operator()(const Torus& t) const {
      return 4 * kPi * kPi * std::fabs((t.rmin + t.rmax) / 2) * std::fabs((t.rmax - t.rmin) / 2);
    }
    double operator()(const Prism& p) const {
      double perimeter = 0;
      for (std::size_t i = 0; i < p.base.size(); ++i)
        perimeter += length(p.base[(i + 1) % p.base.size()] - p.base[i]);
      return length(newell_vector(p.base)) + perimeter * std::fabs(p.length);
    }
  };
  return std::visit(V{}, prim);
}

Box surface_extent(const Primitive& prim) {
  struct V {
    Box operator()(const Sphere& s) const {
      const Vec3 h{std::fabs(s.radius), std::fabs(s.radius), std::fabs(s.radius)};
      return {s.center - h, s.center + h};
    }
    Box operator()(const Cylinder& c) const {
      return (*this)(Cone{c.p1, c.radius, c.p2, c.radius});
    }
    Box operator()(const Cone& c) const {
      const Vec3 w = normalize(c.p1 - c.p2).value_or(Vec3{0, 0, 1});
      Box b = disc_box(c.p1, w, c.r1);
      const Box b2 = disc_box(c.p2, w, c.r2);
      include(b, b2.lo, b2.hi);
      return b;
    }
    Box operator()(const Ring& r) const {
      return disc_box(r.center, normalize(r.normal).value_or(Vec3{0, 0, 1}), r.rmax);
    }
    Box operator()(const Torus& t) const {
      const Vec3 w = normalize(t.normal).value_or(Vec3{0, 0, 1});
      const double a = std::fabs(t.rmax - t.rmin) / 2, big_r = std::fabs(t.rmin + t.rmax) / 2;
      Vec3 h;
      for (int k = 0; k < 3; ++k) h[k] = big_r * std::sqrt(std::fmax(0.0, 1 - w[k] * w[k])) + a;
      return {t.center - h, t.center + h};
    }
    Box operator()(const Prism& p) const {
      const Vec3 e = (-p.length) * normalize(newell_direction(p.base)).value_or(Vec3{});
      Box b = point_box(p.base[0]);
      for (const Vec3& v : p.base) include(b, v, v), include(b, v + e, v + e);
      return b;
    }
  };
  if (check_primitive(prim) & kPrimitiveErrors) {
    // A point of the primitive, or the origin when even that is not finite.
    const Vec3 at = std::visit(
        [](const auto& x) -> Vec3 {
          if constexpr (requires { x.center; })
            return x.center;
          else if constexpr (requires { x.p1; })
            return x.p1;
          else
            return x.base.empty() ? Vec3{} : x.base[0];
        },
        prim);
    return point_box(is_finite(at) ? at : Vec3{});
  }
  return std::visit(V{}, prim);
}

int divisions_for_deviation(const Primitive& p, double relative) {
  if (!(relative > 0)) return kMaxDivisions;
  if (std::holds_alternative<Prism>(p)) return 1;
  double n;
  if (std::holds_alternative<Sphere>(p)) {
    n = kPi / (4 * std::asin(std::sqrt(std::fmin(relative, 0.5))));
  } else {
    double rel = relative;
    if (const auto* t = std::get_if<Torus>(&p)) {
      // The torus deviates by (R + 2a)(1 - cos(π/4N)); measured against rmax = R + a.
      const double a = std::fabs(t->rmax - t->rmin) / 2, r = std::fabs(t->rmin + t->rmax) / 2;
      if (r + 2 * a > 0) rel = relative * (r + a) / (r + 2 * a);
    }
    n = kPi / (4 * std::acos(1 - std::fmin(rel, 1.0)));
  }
  if (!(n < kMaxDivisions)) return kMaxDivisions;
  return clamp_divisions(static_cast<int>(std::ceil(n)));
}

std::size_t Mesh::triangle_count() const {
  std::size_t t = 0;
  for (std::size_t i = 0; i < face_count(); ++i) t += offsets[i + 1] - offsets[i] == 3;
  return t;
}

double Mesh::area() const {
  double a = 0;
  std::vector<Vec3> poly;
  for (std::size_t i = 0; i < face_count(); ++i) {
    poly.clear();
    for (std::uint32_t id : face(i)) poly.push_back(vertices[id]);
    a += length(newell_vector(poly)) / 2;
  }
  return a;
}

Box Mesh::extent() const {
  if (vertices.empty()) return point_box(origin);
  Box b = point_box(vertices[0]);
  for (const Vec3& v : vertices) include(b, v, v);
  return {origin + b.lo, origin + b.hi};
}

Mesh tessellate(const Primitive& p, int divisions) {
  Mesh m;
  if (check_primitive(p) & kPrimitiveErrors) return m;
  const int n = clamp_divisions(divisions);
  struct V {
    int n;
    Mesh& m;
    void operator()(const Sphere& s) const { tessellate(s, n, m); }
    void operator()(const Cylinder& c) const {
      tessellate(Cone{c.p1, c.radius, c.p2, c.radius}, n, m);
    }
    void operator()(const Cone& c) const { tessellate(c, n, m); }
    void operator()(const Ring& r) const { tessellate(r, n, m); }
    void operator()(const Torus& t) const { tessellate(t, n, m); }
    void operator()(const Prism& pr) const { tessellate(pr, m); }
  };
  // Reserve the known sizes: at most 8N vertices and 4N quads per cone, 4N² cones per torus.
  const auto un = static_cast<std::size_t>(n);
  std::size_t cones = 1;
  if (std::holds_alternative<Sphere>(p)) cones = 2 * un;
  if (std::holds_alternative<Torus>(p)) cones = 4 * un;
  if (const auto* pr = std::get_if<Prism>(&p)) {
    m.vertices.reserve(2 * pr->base.size());
  } else {
    m.vertices.reserve(cones * (8 * un + 1));
    m.indices.reserve(cones * 16 * un);
    m.offsets.reserve(cones * 4 * un + 1);
  }
  std::visit(V{n, m}, p);
  numerics::WorkCounters& w = numerics::work_counters();
  ++w.tessellations;
  w.faces_tessellated += m.face_count();
  return m;
}

}  // namespace mgf::geometry
