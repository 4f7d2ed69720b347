#include "grammar/model/face_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "grammar/geometry/face.hpp"
#include "grammar/geometry/holes.hpp"
#include "grammar/geometry/predicates.hpp"
#include "grammar/geometry/primitives.hpp"
#include "grammar/numerics/work_counters.hpp"
#include "grammar/quoted.hpp"

namespace mgf::model {
namespace {

using syntax::Token;

// How far from its plane writing the coordinates with 6 significant digits (%g, as converters
// do) moves a vertex of a planar face whose largest coordinate is `big`, where the plane only
// shifts (plane_tolerance() adds its tilt): each coordinate by up to half a unit in its sixth
// digit, which is at most 5e-6 of the power of ten of `big` (11.3 is written to 1e-4, so off by
// up to 5e-5: 4.4e-6 of it), and the vertex and the plane by √3 times that each.
double written_tolerance(double big) {
  if (!(big > 0) || !std::isfinite(big)) return 0;
  double decade = std::pow(10.0, std::floor(std::log10(big)));
  if (decade * 10 <= big) decade *= 10;  // (log10 rounds either way next to a power of ten)
  if (decade > big) decade /= 10;
  return 2 * std::sqrt(3.0) * 5e-6 * decade;
}
// The allowance before written_tolerance(), 4e-6 of the magnitude: never less is allowed, so
// that what was planar stays so (and the filter's first test needs no logarithm).
constexpr double kWrittenPerMagnitude = 4e-6;

// The allowance for the distances of a polygon's vertices (or of points measured against its
// plane, from up to `diameter` away) from its Newell plane through its vertices' average, with
// its area `area` and largest coordinate `big`. Rounding moves each vertex by up to e (half of
// written_tolerance()), and the plane more than that: a vertex moved by d changes the Newell
// vector by d × (next - previous), summed over the places the vertex has in the polygon (a seam
// there and back cancels), so the normal tilts by up to e·P/(2A) with P the sum of those
// lengths, which a thin or non-convex polygon makes large (an L of thin arms tilts it by 14 e/D);
// that tilt times the distance from the centre adds to it.
double plane_tolerance(std::span<const geometry::Vec3> polygon, double area, double diameter,
                       double big) {
  const double e = written_tolerance(big) / 2;
  const std::size_t m = polygon.size();
  // (No allocation for the faces most files have: this runs for every face near a threshold.)
  std::uint32_t small[64];
  std::vector<std::uint32_t> large(m > 64 ? m : 0);
  const std::span<std::uint32_t> order =
      m > 64 ? std::span<std::uint32_t>(large) : std::span<std::uint32_t>(small, m);
  for (std::uint32_t i = 0; i < m; ++i) order[i] = i;
  const auto key = [&](std::uint32_t i) {
    return std::tuple(polygon[i].x, polygon[i].y, polygon[i].z);
  };
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
  double sweep = 0;
  for (std::size_t k = 0; k < m;) {
    geometry::Vec3 sum;
    std::size_t j = k;
    for (; j < m && key(order[j]) == key(order[k]); ++j) {
      const std::uint32_t i = order[j];
      sum = sum + (polygon[(i + 1) % m] - polygon[(i + m - 1) % m]);
    }
    sweep += geometry::length(sum);
    k = j;
  }
  const double tilt = area > 0 ? e * sweep / (2 * area) : 0;
  return std::max(kWrittenPerMagnitude * big, 2 * e + tilt * diameter);
}

// Token index of the k-th vertex of a face (fh words include the `-` separators).
std::size_t token_of(std::string_view text, std::span<const Token> t, bool holes, std::size_t k) {
  if (!holes) return k + 1;
  std::size_t seen = 0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i].text(text).starts_with('-')) continue;
    if (seen++ == k) return i;
  }
  return 1;
}

// A filter in plain doubles with an error bound, so that the common face (planar, with an
// area far from zero) costs a few dozen operations instead of the full analysis: true only
// when neither MGF315 nor MGF316 can apply, whatever the rounding; anything near a threshold,
// or at extreme magnitudes, goes to analyze_face(). Triangles need no planarity test.
bool clearly_fine(std::span<const geometry::Vec3> v) {
  const std::size_t m = v.size();
  if (m < 3 || m > 64) return false;
  constexpr double u = 0x1p-53;
  double big = 0;
  for (const geometry::Vec3& p : v)
    big = std::max({big, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  if (!(big > 0x1p-300 && big < 0x1p300)) return false;  // also rejects NaN
  // Relative to the first vertex; the bounding box of the offsets.
  geometry::Vec3 d[64], lo, hi, sum;
  for (std::size_t i = 0; i < m; ++i) {
    d[i] = v[i] - v[0];
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], d[i][k]);
      hi[k] = std::max(hi[k], d[i][k]);
    }
    sum = sum + d[i];
  }
  const geometry::Vec3 span = hi - lo;
  const double diameter2 = span.x * span.x + span.y * span.y + span.z * span.z;
  // Newell's vector of the fan from vertex 0 (twice the vector area) and a bound on its error:
  // offsets are off by at most 2u·big per coordinate, each cross product by a few u·D·(D+big).
  geometry::Vec3 n;
  for (std::size_t i = 1; i + 1 < m; ++i) n = n + geometry::cross(d[i], d[i + 1]);
  const double n2 = n.x * n.x + n.y * n.y + n.z * n.z;
  const double diameter = std::sqrt(diameter2), area2 = std::sqrt(n2);
  const double error = 16 * static_cast<double>(m) * u * diameter * (diameter + big);
  // Not degenerate with room to spare (the analysis's bound is 2A <= 8·m·u·D²).
  if (!(area2 > 4 * error + 32 * static_cast<double>(m) * u * diameter2)) return false;
  if (m == 3) return true;
  const geometry::Vec3 unit{n.x / area2, n.y / area2, n.z / area2};
  const double inv_m = 1.0 / static_cast<double>(m);
  const geometry::Vec3 centre{sum.x * inv_m, sum.y * inv_m, sum.z * inv_m};
  double far = 0;
  for (std::size_t i = 0; i < m; ++i)
    far = std::max(far, std::abs(geometry::dot(d[i] - centre, unit)));
  // The normal's direction is off by at most error/area2 radians.
  const double slack = diameter * (error / area2) + 8 * u * (diameter + big);
  // (Both allowances are at most plane_tolerance()'s.)
  const double need = far + slack;
  if (need < 0.5 * std::max(1e-6 * diameter, kWrittenPerMagnitude * big)) return true;
  return need < 0.5 * std::max(1e-6 * diameter, written_tolerance(big));
}

}  // namespace

FaceChecker::FaceChecker(FindingSink& sink, std::uint64_t& numbers_parsed, bool eager)
    : sink_(sink), numbers_parsed_(numbers_parsed), eager_(eager) {}

// Slots are chosen by the key, which is dense and follows the text.
geometry::Vec3 FaceChecker::point_of(const PointRef& p) {
  if (!p.point.valid()) return {};
  PointSlot& slot = point_cache_[p.key & (kPointCacheSize - 1)];
  if (slot.file != p.point.file || slot.offset != p.point.offset) {
    const auto xyz = read_three_numbers(sink_.file_text(p.point.file), p.point.offset);
    numbers_parsed_ += 3;
    slot = {p.point.file, p.point.offset,
            xyz ? geometry::Vec3{(*xyz)[0], (*xyz)[1], (*xyz)[2]} : geometry::Vec3{}};
  }
  return slot.point;
}

bool FaceChecker::gather(FileId f, const Token& keyword, std::span<const PointRef> points,
                         const geometry::Transform* w) {
  local_.clear();
  world_.clear();
  for (const PointRef& p : points) local_.push_back(point_of(p));
  if (!w) {
    world_ = local_;
    return true;
  }
  for (const geometry::Vec3& p : local_) {
    world_.push_back(w->point(p));
    if (!geometry::is_finite(world_.back())) {
      beyond_range(f, keyword);
      return false;
    }
  }
  return true;
}

void FaceChecker::beyond_range(FileId f, const Token& keyword) {
  report_once(
      f, RuleId::TransformOutOfRange, keyword.range(),
      "in world space (after the enclosing transforms) this {} reaches beyond the double range, "
      "or is wider than it (a sphere of radius 1e308 has no diameter a double can hold)",
      word(f, keyword));
  sink_.note_sensitive();
}

double FaceChecker::magnitude_of(std::span<const geometry::Vec3> points) {
  double m = 0;
  for (const geometry::Vec3& p : points) {
    const double a = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    if (a > m) m = a;
  }
  return m;
}

bool FaceChecker::collapses(FileId f, const Token& keyword, std::string_view what, double feature,
                            double magnitude) {
  sink_.note_world(magnitude, feature);
  if (!(feature > 0) || !geometry::collapses_at(feature, magnitude)) return false;
  report_once(
      f, RuleId::FeatureCollapses, keyword.range(),
      "the {} ({:.3g} in world space) spans fewer than 64 of the steps between doubles at its "
      "coordinates (about {:.3g}, where positions are {:.3g} apart): its shape is lost to "
      "rounding",
      what, feature, magnitude, geometry::resolvable_length(magnitude) / 64);
  sink_.note_sensitive();
  return true;
}

void FaceChecker::check_face(FileId f, std::span<const Token> t, bool holes,
                             std::span<const std::uint32_t> sizes, std::span<const PointRef> points,
                             const geometry::Transform* w, bool has_normals) {
  if (!gather(f, t[0], points, w)) return;
  const std::size_t outline = sizes.empty() ? 0 : sizes[0];
  if (outline < 3) return;  // MGF106 / MGF102 said why
  const std::string_view text = sink_.file_text(f);
  // Two names at one position in a row (the same name twice is MGF313's other half).
  for (std::size_t c = 0, base = 0; c < sizes.size(); base += sizes[c++])
    for (std::size_t i = 0; i < sizes[c]; ++i) {
      const std::size_t a = base + i, b = base + (i + 1) % sizes[c];
      if (local_[a] == local_[b]) {
        const Token& ta = t[token_of(text, t, holes, a)];
        const Token& tb = t[token_of(text, t, holes, b)];
        // At the second of the two, or at the last for the closing edge (as for names).
        report_once(f, RuleId::RepeatedVertex, i + 1 == sizes[c] ? ta.range() : tb.range(),
                    "vertices {} and {} are at the same position: a zero-length edge",
                    mgf::quoted(word(f, ta)), mgf::quoted(word(f, tb)));
        return;
      }
    }
  // The true edge lengths (as written, times the scale), against the world magnitude: rounding
  // in world space is what destroys them. Edges within each contour only (seams are not edges).
  double shortest2 = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0, base = 0; c < sizes.size(); base += sizes[c++])
    for (std::size_t i = 0; i < sizes[c]; ++i) {
      const geometry::Vec3 e = local_[base + i] - local_[base + (i + 1) % sizes[c]];
      const double e2 = e.x * e.x + e.y * e.y + e.z * e.z;
      if (e2 < shortest2) shortest2 = e2;
    }
  // Squares can under- or overflow at extreme coordinates: then measure the edges exactly.
  double shortest = std::sqrt(shortest2);
  if (!(shortest2 > 0x1p-900 && shortest2 < 0x1p900)) {
    shortest = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0, base = 0; c < sizes.size(); base += sizes[c++])
      for (std::size_t i = 0; i < sizes[c]; ++i)
        shortest = std::fmin(
            shortest, geometry::length(local_[base + i] - local_[base + (i + 1) % sizes[c]]));
  }
  if (w) shortest = w->length(shortest);
  // Against the face's largest coordinate first (no edge is lost if the shortest survives
  // there: the common case, decided at once); when that trips, each edge against its own
  // endpoints, since positions are that finely spaced where it lies (a 1e-30 edge at the
  // origin of a face reaching 1e30 keeps its shape).
  const double at = magnitude_of(world_);
  sink_.note_world(at, shortest);
  if (shortest > 0 && geometry::collapses_at(shortest, at)) {
    sink_.note_sensitive();  // (whether or not an edge is reported: the verdict is the world's)
    for (std::size_t c = 0, base = 0; c < sizes.size(); base += sizes[c++])
      for (std::size_t i = 0; i < sizes[c]; ++i) {
        const std::size_t a = base + i, b = base + (i + 1) % sizes[c];
        double edge = geometry::length(local_[a] - local_[b]);
        if (w) edge = w->length(edge);
        const double here = std::fmax(geometry::max_abs(world_[a]), geometry::max_abs(world_[b]));
        if (!(edge > 0) || !geometry::collapses_at(edge, here)) continue;
        (void)collapses(
            f, t[0],
            fmt::format("edge from {} to {}", mgf::quoted(word(f, t[token_of(text, t, holes, a)])),
                        mgf::quoted(word(f, t[token_of(text, t, holes, b)]))),
            edge, here);
        return;
      }
  }
  if (!polygon_checks(f, t[0], std::span<const geometry::Vec3>(local_.data(), outline),
                      holes ? "the outline" : "face"))
    return;
  // (Radiance's translator smooths, and so may drop, only faces of at most 4 vertices that all
  // have normals: a triangle with three collinear vertices is MGF315's.)
  if (!holes && outline == 4 && has_normals && geometry::collinear(local_[0], local_[1], local_[2]))
    report_once(f, RuleId::CollinearFaceStart, {t[1].start(), t[3].end()},
                "the first three vertices lie on one line and the vertices have normals: "
                "Radiance's translator drops this face (start the list at a corner)");
  if (holes && sizes.size() > 1) check_holes(f, t, sizes);
}

// Degenerate (MGF315) and non-planar (MGF316) on the positions as written: a similarity cannot
// change either, while rounding in world space adds noise in proportion to the world
// coordinates (what MGF317 is about), which would make the verdicts depend on where an
// include is placed. Non-planarity must also exceed what rounding the coordinates to the 6
// significant digits converters write (%g) explains (written_tolerance()).
bool FaceChecker::polygon_checks(FileId f, const Token& keyword,
                                 std::span<const geometry::Vec3> points, std::string_view what) {
  non_planar_ = false;
  if (!eager_ && clearly_fine(points)) {
    ++numerics::work_counters().faces_cleared;
    return true;
  }
  geometry::FaceAnalysis a = geometry::analyze_face(points);
  if (a.issues & geometry::kFaceNonFinite) {
    // Finite positions whose differences overflow (a face wider than the double range): both
    // verdicts are about the shape, not the units, so it is measured divided by a power of two.
    points = geometry::rescaled(points, rescaled_);
    a = geometry::analyze_face(points);
  }
  if (a.issues & geometry::kFaceDegenerate) {
    report_once(f, RuleId::DegenerateFace, keyword.range(),
                "{} has no area at double precision: its vertices lie on one line, or its parts "
                "cancel out",
                what);
    return false;
  }
  non_planar_ =
      points.size() > 3 && (a.issues & geometry::kFaceNonPlanar) &&
      a.max_plane_distance > plane_tolerance(points, a.area, a.diameter, magnitude_of(points));
  if (non_planar_)
    report_once(f, RuleId::NonPlanarFace, keyword.range(),
                "{} is not planar: a vertex is {:.2g} of its size away from its plane (tolerance "
                "1e-6, and more than 6-digit coordinates can explain)",
                what, a.max_plane_distance / a.diameter);
  return true;
}

void FaceChecker::check_holes(FileId f, std::span<const Token> t,
                              std::span<const std::uint32_t> sizes) {
  // Far from 1 (beyond 2^±500) the seam and crossing tests below overflow or underflow; every
  // verdict here is about the shape, so the face is brought near 1 by a power of two first.
  const std::span<const geometry::Vec3> points = geometry::near_unit_scale(local_, rescaled_);
  // The holes are spliced in the outline's plane: one far off it warps the face as a vertex of
  // the outline would (the reference's conversion to one polygon through seams has it as one).
  // Measured as the outline's planarity is (not at extreme magnitudes, where that plane's
  // distances lose their meaning before the face does); not again for an outline found not
  // planar itself (MGF316 once per face).
  if (points.data() == local_.data() && !non_planar_) {
    const std::span<const geometry::Vec3> outline = points.first(sizes[0]);
    const geometry::FaceAnalysis plane = geometry::analyze_face(outline);
    if (plane.area > 0) {
      const geometry::Vec3 unit = plane.normal;
      geometry::Vec3 centre, lo = points[0], hi = points[0];
      for (const geometry::Vec3& p : outline) centre = centre + p;
      const double inv = 1.0 / static_cast<double>(outline.size());
      centre = {centre.x * inv, centre.y * inv, centre.z * inv};
      double far = 0;
      for (std::size_t i = 0; i < points.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
          lo[k] = std::min(lo[k], points[i][k]);
          hi[k] = std::max(hi[k], points[i][k]);
        }
        if (i >= sizes[0]) far = std::max(far, std::abs(geometry::dot(points[i] - centre, unit)));
      }
      const double diameter = geometry::length(hi - lo);
      if (far > 1e-6 * diameter &&
          far > plane_tolerance(outline, plane.area, diameter, magnitude_of(points))) {
        report_once(f, RuleId::NonPlanarFace, t[0].range(),
                    "face is not planar: a hole vertex is {:.2g} of its size away from the "
                    "outline's plane (tolerance 1e-6, and more than 6-digit coordinates can "
                    "explain)",
                    far / diameter);
        return;
      }
    }
  }
  const geometry::SplicedFace spliced = geometry::splice_holes(points, sizes);
  if (spliced.issues & geometry::kHoleDegenerate) {
    report_once(f, RuleId::DegenerateFace, t[0].range(),
                "a hole has no area: its vertices lie on one line");
    return;
  }
  if (spliced.issues &
      (geometry::kHoleOutside | geometry::kHoleContoursCross | geometry::kHoleBridgeFailed)) {
    report_once(f, RuleId::InvalidHole, t[0].range(), "{}",
                spliced.issues & geometry::kHoleOutside
                    ? "a hole is not inside the outline (or lies inside another hole)"
                    : "two contours of this face cross or touch");
    return;
  }
  if (spliced.issues & geometry::kHoleErrors) return;
  // With two or more holes the reference's seams run from the outline's last vertex to the last
  // vertex of each hole in turn and back, never retracing one (REFERENCE.md §7.3): the polygon
  // through those vertices is covered twice, unless it has no area (then only crossings count).
  if (sizes.size() >= 3) {
    std::vector<geometry::Vec3> seams;
    std::vector<std::string_view> names;
    const std::string_view file_text = sink_.file_text(f);
    std::uint32_t first = 0;  // index in local_ of the contour's first vertex
    for (const std::uint32_t n : sizes) {
      seams.push_back(points[first + n - 1]);
      // (Empty holes, `- -` or a trailing `-`, have no size: count vertices, not words.)
      names.push_back(word(f, t[token_of(file_text, t, true, first + n - 1)]));
      first += n;
    }
    if (!(geometry::analyze_face(seams).issues &
          (geometry::kFaceDegenerate | geometry::kFaceNonFinite))) {
      // (A face of hundreds of holes names the first few: a message, not a vertex list.)
      constexpr std::size_t kNamed = 8;
      std::string listed;
      const std::size_t named = names.size() > kNamed ? kNamed - 2 : names.size();
      for (std::size_t i = 0; i < named; ++i)
        listed += fmt::format("{}{}", i == 0 ? "" : ", ", mgf::quoted(names[i]));
      if (named < names.size()) listed += fmt::format(" and {} more", names.size() - named);
      report_once(
          f, RuleId::HoleSpliceCrosses, t[0].range(),
          "Radiance's parser converts a face with {} holes wrongly: its seams run from the "
          "outline's last vertex to the last vertex of each hole in turn and back without "
          "retracing, so the polygon between {} is covered twice; only a face with one hole "
          "converts correctly (split the face)",
          sizes.size() - 1, listed);
      return;
    }
  }
  if (geometry::has_proper_crossing(points, geometry::reference_hole_splice(sizes), sizes))
    report_once(f, RuleId::HoleSpliceCrosses, t[0].range(),
                "Radiance's parser joins the holes at their last vertices in file order, and here "
                "its seams cross the face's edges or run through a hole's corner: the converted "
                "polygon crosses or touches itself");
}

}  // namespace mgf::model
