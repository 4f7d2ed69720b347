#include "grammar/geometry/holes.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

#include "grammar/geometry/face.hpp"
#include "grammar/geometry/predicates.hpp"
#include "grammar/numerics/work_counters.hpp"

namespace mgf::geometry {
namespace {

constexpr double kU = 0x1p-53;

// The coordinate pair that keeps the orientation of a polygon with normal n.
bool projection_axes(Vec3 n, int& p, int& q) {
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::fabs(n[i]) > std::fabs(n[k])) k = i;
  if (n[k] == 0) return false;
  p = n[k] > 0 ? (k + 1) % 3 : (k + 2) % 3;
  q = n[k] > 0 ? (k + 2) % 3 : (k + 1) % 3;
  return true;
}

// p lies within the bounding box of segment ab (for points known to be collinear with it).
bool within(Vec2 a, Vec2 b, Vec2 p) {
  return std::fmin(a.x, b.x) <= p.x && p.x <= std::fmax(a.x, b.x) && std::fmin(a.y, b.y) <= p.y &&
         p.y <= std::fmax(a.y, b.y);
}

bool on_segment(Vec2 a, Vec2 b, Vec2 p) {
  return orient2d(a, b, p) == 0 && within(a, b, p);
}

// The bounding boxes of segments ab and cd overlap (closed): segments that share a point must,
// so the exact predicates below run only for segments near each other (a face with hundreds of
// holes compares every edge with every other).
bool boxes_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  return std::max(std::min(a.x, b.x), std::min(c.x, d.x)) <=
             std::min(std::max(a.x, b.x), std::max(c.x, d.x)) &&
         std::max(std::min(a.y, b.y), std::min(c.y, d.y)) <=
             std::min(std::max(a.y, b.y), std::max(c.y, d.y));
}

// Calls `meet(i, j)` for the pairs of segments (from[i], to[i]) whose bounding boxes overlap,
// each pair once, until it returns true; returns whether it did. A sweep in x: segments
// far apart cost nothing, so a face of hundreds of holes costs about its edges, not their square.
template <class Meet>
bool any_overlapping_pair(std::span<const Vec2> from, std::span<const Vec2> to, Meet meet) {
  const std::size_t n = from.size();
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  const auto lo = [&](std::uint32_t i) { return std::min(from[i].x, to[i].x); };
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return lo(a) < lo(b) || (lo(a) == lo(b) && a < b);
  });
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = order[k];
    const double hi = std::max(from[i].x, to[i].x);
    const double ylo = std::min(from[i].y, to[i].y), yhi = std::max(from[i].y, to[i].y);
    for (std::size_t m = k + 1; m < n && lo(order[m]) <= hi; ++m) {
      const std::uint32_t j = order[m];
      if (std::max(from[j].y, to[j].y) < ylo || std::min(from[j].y, to[j].y) > yhi) continue;
      if (meet(std::min(i, j), std::max(i, j))) return true;
    }
  }
  return false;
}

// Closed segments ab and cd share at least one point.
bool segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  if (!boxes_meet(a, b, c, d)) return false;
  const int o1 = orient2d(a, b, c), o2 = orient2d(a, b, d);
  const int o3 = orient2d(c, d, a), o4 = orient2d(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) ||
         (o3 == 0 && within(c, d, a)) || (o4 == 0 && within(c, d, b));
}

// (On positions near_unit_scale() has brought near 1: the products below neither overflow nor
// underflow at any units.)
double signed_area(std::span<const Vec2> pts, std::span<const std::uint32_t> ids) {
  double a = 0;
  const Vec2 o = pts[ids[0]];
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const Vec2 p = pts[ids[i]], q = pts[ids[(i + 1) % ids.size()]];
    a += (p.x - o.x) * (q.y - o.y) - (q.x - o.x) * (p.y - o.y);
  }
  return a / 2;
}

double diameter2(std::span<const Vec2> pts, std::span<const std::uint32_t> ids) {
  Vec2 lo = pts[ids[0]], hi = lo;
  for (std::uint32_t i : ids) {
    lo = {std::fmin(lo.x, pts[i].x), std::fmin(lo.y, pts[i].y)};
    hi = {std::fmax(hi.x, pts[i].x), std::fmax(hi.y, pts[i].y)};
  }
  return (hi.x - lo.x) * (hi.x - lo.x) + (hi.y - lo.y) * (hi.y - lo.y);
}

// Winding number of p with respect to the closed polygon ids (p not on its boundary).
int winding(std::span<const Vec2> pts, std::span<const std::uint32_t> ids, Vec2 p) {
  int w = 0;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const Vec2 a = pts[ids[i]], b = pts[ids[(i + 1) % ids.size()]];
    if (a.y <= p.y) {
      if (b.y > p.y && orient2d(a, b, p) > 0) ++w;
    } else if (b.y <= p.y && orient2d(a, b, p) < 0) {
      --w;
    }
  }
  return w;
}

struct Splicer {
  std::span<const Vec2> pt;
  std::vector<std::uint32_t> cur;                 // the polygon built so far
  std::vector<std::vector<std::uint32_t>> holes;  // remaining holes, clockwise

  // Direction from vertex position i toward m leaves into the polygon's interior.
  bool in_wedge(std::size_t i, Vec2 m) const {
    const std::size_t n = cur.size();
    const Vec2 p = pt[cur[(i + n - 1) % n]], v = pt[cur[i]], q = pt[cur[(i + 1) % n]];
    const int o = orient2d(p, v, q), a = orient2d(p, v, m), b = orient2d(v, q, m);
    if (o > 0) return a > 0 && b > 0;
    if (o < 0) return a > 0 || b > 0;
    if (p == v || q == v) return false;
    const bool straight = within(p, q, v);  // collinear: v between p and q, else a spike
    return straight && a > 0;
  }

  // Segment m-v meets the edge a-b anywhere other than at the shared endpoint `shared`.
  static bool blocks(Vec2 m, Vec2 v, Vec2 a, Vec2 b, Vec2 shared) {
    if (a == shared || b == shared) {
      const Vec2 other = a == shared ? b : a;
      if (other == shared) return false;
      const Vec2 far = shared == v ? m : v;  // the segment's other end
      return on_segment(m, v, other) || on_segment(a, b, far);
    }
    return segments_meet(m, v, a, b);
  }

  bool visible(std::uint32_t mid, std::size_t i, std::size_t hole) const {
    const Vec2 m = pt[mid], v = pt[cur[i]];
    if (m == v || !in_wedge(i, m)) return false;
    for (std::size_t j = 0; j < cur.size(); ++j)
      if (blocks(m, v, pt[cur[j]], pt[cur[(j + 1) % cur.size()]], v)) return false;
    for (std::size_t h = 0; h < holes.size(); ++h) {
      const auto& c = holes[h];
      for (std::size_t j = 0; j < c.size(); ++j) {
        const Vec2 a = pt[c[j]], b = pt[c[(j + 1) % c.size()]];
        if (h == hole ? blocks(m, v, a, b, m) : segments_meet(m, v, a, b)) return false;
      }
    }
    return true;
  }

  // Bridges hole `h` into `cur`; false if no visible vertex exists (then joined at the nearest).
  bool bridge(std::size_t h) {
    const std::vector<std::uint32_t> hole = holes[h];
    std::size_t mi = 0;
    for (std::size_t j = 1; j < hole.size(); ++j) {
      const Vec2 a = pt[hole[j]], b = pt[hole[mi]];
      if (a.x > b.x || (a.x == b.x && a.y > b.y)) mi = j;
    }
    const Vec2 m = pt[hole[mi]];
    // Candidates nearest first (ties in polygon order), taken from a heap: the first is usually
    // visible, and sorting them all made each hole cost the polygon's size times its logarithm.
    std::vector<std::pair<double, std::size_t>> order(cur.size());
    for (std::size_t i = 0; i < cur.size(); ++i) {
      const Vec2 v = pt[cur[i]];
      order[i] = {(v.x - m.x) * (v.x - m.x) + (v.y - m.y) * (v.y - m.y), i};
    }
    const auto later = std::greater<std::pair<double, std::size_t>>();
    std::make_heap(order.begin(), order.end(), later);
    std::size_t at = order.front().second;
    bool found = false;
    for (auto end = order.end(); end != order.begin(); --end) {
      std::pop_heap(order.begin(), end, later);
      if (visible(hole[mi], end[-1].second, h)) {
        at = end[-1].second;
        found = true;
        break;
      }
    }
    std::vector<std::uint32_t> out;
    out.reserve(cur.size() + hole.size() + 2);
    out.insert(out.end(), cur.begin(), cur.begin() + static_cast<std::ptrdiff_t>(at) + 1);
    for (std::size_t j = 0; j <= hole.size(); ++j) out.push_back(hole[(mi + j) % hole.size()]);
    out.insert(out.end(), cur.begin() + static_cast<std::ptrdiff_t>(at), cur.end());
    cur = std::move(out);
    holes.erase(holes.begin() + static_cast<std::ptrdiff_t>(h));
    return found;
  }
};

}  // namespace

SplicedFace splice_holes(std::span<const Vec3> vertices,
                         std::span<const std::uint32_t> contour_sizes) {
  ++numerics::work_counters().hole_splices;
  SplicedFace r;
  std::size_t total = 0;
  for (std::uint32_t n : contour_sizes) {
    if (n < 3) r.issues |= kHoleTooFewVertices;
    total += n;
  }
  if (contour_sizes.empty() || total > vertices.size()) r.issues |= kHoleTooFewVertices;
  for (const Vec3& v : vertices)
    if (!is_finite(v)) r.issues |= kHoleNonFinite;
  if (r.issues) return r;
  // Far from 1, the differences and products below could overflow or underflow (the squared
  // distances that choose a bridge, at 1e-200): the verdicts are about the shape, so the face is
  // brought near 1 by a power of two first (only then, to keep every bit).
  std::vector<Vec3> near_one;
  vertices = near_unit_scale(vertices, near_one);

  std::vector<std::vector<std::uint32_t>> contours;
  std::uint32_t next = 0;
  for (std::uint32_t n : contour_sizes) {
    std::vector<std::uint32_t> c(n);
    std::iota(c.begin(), c.end(), next);
    next += n;
    contours.push_back(std::move(c));
  }
  int p = 0, q = 1;
  if (!projection_axes(newell_direction(vertices.first(contour_sizes[0])), p, q)) {
    r.issues |= kHoleDegenerate;
    return r;
  }
  std::vector<Vec2> pt(total);
  for (std::size_t i = 0; i < total; ++i) pt[i] = {vertices[i][p], vertices[i][q]};

  // Outline counter-clockwise by construction of the projection; holes must be clockwise.
  for (std::size_t c = 0; c < contours.size(); ++c) {
    const double a = signed_area(pt, contours[c]);
    const double m = static_cast<double>(contours[c].size());
    if (!(std::fabs(2 * a) > 8 * m * kU * diameter2(pt, contours[c]))) {
      r.issues |= kHoleDegenerate;
      if (c == 0) return r;
      continue;
    }
    if (c > 0 && a > 0) {
      r.issues |= kHoleReversed;
      std::reverse(contours[c].begin(), contours[c].end());
    }
  }
  // Contours must be disjoint, and every hole inside the outline and outside the other holes.
  {
    std::vector<Vec2> from, to;
    std::vector<std::uint32_t> contour_of;
    for (std::size_t c = 0; c < contours.size(); ++c)
      for (std::size_t i = 0; i < contours[c].size(); ++i) {
        from.push_back(pt[contours[c][i]]);
        to.push_back(pt[contours[c][(i + 1) % contours[c].size()]]);
        contour_of.push_back(static_cast<std::uint32_t>(c));
      }
    if (any_overlapping_pair(from, to, [&](std::uint32_t i, std::uint32_t j) {
          return contour_of[i] != contour_of[j] && segments_meet(from[i], to[i], from[j], to[j]);
        }))
      r.issues |= kHoleContoursCross;
  }
  if (!(r.issues & kHoleContoursCross)) {
    // (A point outside a hole's bounding box is outside the hole: most pairs of holes of a face
    // with hundreds cost four comparisons.)
    std::vector<std::pair<Vec2, Vec2>> box(contours.size());
    for (std::size_t c = 0; c < contours.size(); ++c) {
      box[c] = {pt[contours[c][0]], pt[contours[c][0]]};
      for (std::uint32_t i : contours[c]) {
        box[c].first = {std::fmin(box[c].first.x, pt[i].x), std::fmin(box[c].first.y, pt[i].y)};
        box[c].second = {std::fmax(box[c].second.x, pt[i].x), std::fmax(box[c].second.y, pt[i].y)};
      }
    }
    const auto in_box = [&](std::size_t c, Vec2 at) {
      return box[c].first.x <= at.x && at.x <= box[c].second.x && box[c].first.y <= at.y &&
             at.y <= box[c].second.y;
    };
    for (std::size_t c = 1; c < contours.size(); ++c) {
      const Vec2 probe = pt[contours[c][0]];
      if (winding(pt, contours[0], probe) == 0) r.issues |= kHoleOutside;
      for (std::size_t o = 1; o < contours.size(); ++o)
        if (o != c && in_box(o, probe) && winding(pt, contours[o], probe) != 0)
          r.issues |= kHoleOutside;
    }
  }

  Splicer s{pt, contours[0], {contours.begin() + 1, contours.end()}};
  while (!s.holes.empty()) {
    // The hole whose extreme vertex lies furthest in +x (then +y) goes first.
    std::size_t best = 0;
    auto extreme = [&](const std::vector<std::uint32_t>& h) {
      Vec2 e = pt[h[0]];
      for (std::uint32_t i : h)
        if (pt[i].x > e.x || (pt[i].x == e.x && pt[i].y > e.y)) e = pt[i];
      return e;
    };
    for (std::size_t h = 1; h < s.holes.size(); ++h) {
      const Vec2 a = extreme(s.holes[h]), b = extreme(s.holes[best]);
      if (a.x > b.x || (a.x == b.x && a.y > b.y)) best = h;
    }
    if (!s.bridge(best)) r.issues |= kHoleBridgeFailed;
  }
  r.order = std::move(s.cur);
  return r;
}

std::vector<std::uint32_t> reference_hole_splice(std::span<const std::uint32_t> contour_sizes) {
  std::vector<std::uint32_t> out;
  if (contour_sizes.empty()) return out;
  for (std::uint32_t i = 0; i < contour_sizes[0]; ++i) out.push_back(i);
  std::uint32_t start = contour_sizes[0];
  for (std::size_t c = 1; c < contour_sizes.size(); ++c) {
    const std::uint32_t n = contour_sizes[c];
    if (n == 0) continue;
    out.push_back(start + n - 1);
    for (std::uint32_t i = 0; i < n; ++i) out.push_back(start + i);
    start += n;
  }
  if (contour_sizes.size() > 1 && contour_sizes[0] > 0) out.push_back(contour_sizes[0] - 1);
  return out;
}

bool has_proper_crossing(std::span<const Vec3> vertices, std::span<const std::uint32_t> order,
                         std::span<const std::uint32_t> contour_sizes) {
  const std::size_t n = order.size();
  if (n < 4) return false;
  // The contour of each vertex, where the contours are known: an edge between two is a seam.
  std::vector<std::uint32_t> contour(vertices.size(), 0);
  for (std::uint32_t c = 0, first = 0; c < contour_sizes.size(); first += contour_sizes[c++])
    for (std::uint32_t k = first; k < first + contour_sizes[c] && k < contour.size(); ++k)
      contour[k] = c;
  const auto seam = [&](std::size_t e) { return contour[order[e]] != contour[order[(e + 1) % n]]; };
  std::vector<Vec3> poly;
  for (std::uint32_t i : order) poly.push_back(vertices[i]);
  int p = 0, q = 1;
  if (!projection_axes(newell_direction(poly), p, q)) return false;
  std::vector<Vec2> from(n), to(n);
  for (std::size_t i = 0; i < n; ++i) {
    from[i] = {poly[i][p], poly[i][q]};
    to[(i + n - 1) % n] = from[i];
  }
  // Vertex k strictly inside `edge` where a seam is involved, the edge or one of the vertex's
  // own (a seam through a corner of a hole: the polygon touches itself there, and past the
  // corner the seam runs inside the hole), unless one of the vertex's seams runs along the edge:
  // a seam retraced, as collinear seams of several holes are. (Contours that touch each other
  // are MGF318's, found before this.)
  const auto along = [&](std::size_t e, Vec2 s, Vec2 t) {
    return seam(e) && orient2d(s, t, from[e]) == 0 && orient2d(s, t, to[e]) == 0;
  };
  const auto touches = [&](std::uint32_t edge, std::size_t k) {
    const std::size_t before = (k + n - 1) % n;
    if (!seam(edge) && !seam(k) && !seam(before)) return false;
    const Vec2 s = from[edge], t = to[edge], x = from[k];
    if (x == s || x == t || orient2d(s, t, x) != 0 || !within(s, t, x)) return false;
    return !along(k, s, t) && !along(before, s, t);
  };
  return any_overlapping_pair(from, to, [&](std::uint32_t i, std::uint32_t j) {
    if (j == i + 1 || (i == 0 && j == n - 1)) return false;  // adjacent edges
    const Vec2 a = from[i], b = to[i], c = from[j], d = to[j];
    const int o1 = orient2d(a, b, c), o2 = orient2d(a, b, d);
    const int o3 = orient2d(c, d, a), o4 = orient2d(c, d, b);
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;
    return touches(i, j) || touches(i, (j + 1) % n) || touches(j, i) || touches(j, (i + 1) % n);
  });
}

}  // namespace mgf::geometry
