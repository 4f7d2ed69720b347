// No NaN (or infinity) ever leaves the numerics layer (numerics.md §3, "no NaN ever reaches a
// diagnostic or a dump"): every function is fed hostile values (±0, ±inf, NaN, subnormals, the
// double limits, random magnitudes) and every double it returns must be finite.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "grammar/color/color.hpp"
#include "grammar/color/srgb.hpp"
#include "grammar/geometry/face.hpp"
#include "grammar/geometry/holes.hpp"
#include "grammar/geometry/primitives.hpp"
#include "grammar/geometry/transform.hpp"

namespace mgf {
namespace {

class Hostile {
 public:
  explicit Hostile(unsigned seed) : rng_(seed) {}
  double value() {
    static const double special[] = {0.0,
                                     -0.0,
                                     1.0,
                                     -1.0,
                                     0.5,
                                     std::numeric_limits<double>::infinity(),
                                     -std::numeric_limits<double>::infinity(),
                                     std::numeric_limits<double>::quiet_NaN(),
                                     std::numeric_limits<double>::denorm_min(),
                                     std::numeric_limits<double>::min(),
                                     std::numeric_limits<double>::max(),
                                     -std::numeric_limits<double>::max(),
                                     1e-300,
                                     1e300,
                                     1e154,
                                     1e-154};
    std::uniform_int_distribution<int> pick(0, 31);
    const int k = pick(rng_);
    if (k < 16) return special[k];
    std::uniform_real_distribution<double> m(-1, 1);
    std::uniform_int_distribution<int> e(-330, 330);
    return m(rng_) * std::pow(10.0, e(rng_)) * (k % 2 ? 1 : 1e-3);
  }
  double mild() {  // mostly ordinary values, so that deeper code paths run too
    std::uniform_int_distribution<int> pick(0, 9);
    if (pick(rng_) == 0) return value();
    return std::uniform_real_distribution<double>(-3, 3)(rng_);
  }
  geometry::Vec3 vec(bool hostile) {
    return hostile ? geometry::Vec3{value(), value(), value()}
                   : geometry::Vec3{mild(), mild(), mild()};
  }
  std::mt19937_64& rng() { return rng_; }

 private:
  std::mt19937_64 rng_;
};

bool finite(geometry::Vec3 v) {
  return geometry::is_finite(v);
}

TEST(NoNaN, Colour) {
  Hostile h(1);
  std::vector<std::shared_ptr<const color::Color>> pool;
  for (int i = 0; i < 20000; ++i) {
    color::ColorDefinition d;
    switch (i % 4) {
      case 0:
        d = color::ChromaticityDef{h.value(), h.value()};
        break;
      case 1:
        d = color::BlackbodyDef{h.value()};
        break;
      case 2: {
        std::vector<double> s;
        for (int k = 0; k < 2 + i % 9; ++k) s.push_back(i % 8 < 4 ? h.value() : h.mild());
        d = color::SpectrumDef{i % 3 ? 380 : h.value(), i % 5 ? 780 : h.value(), s};
        break;
      }
      default: {
        color::MixDef m;
        for (int k = 0; k < 3 && !pool.empty(); ++k)
          m.terms.push_back({i % 6 ? h.mild() : h.value(), pool[(i * 7 + k) % pool.size()]});
        d = m;
      }
    }
    const auto c = color::Color::make(d);
    const color::ColorResult& r = c->result();
    ASSERT_TRUE(std::isfinite(r.xyz.x) && std::isfinite(r.xyz.y) && std::isfinite(r.xyz.z)) << i;
    ASSERT_TRUE(std::isfinite(r.xy.x) && std::isfinite(r.xy.y)) << i;
    ASSERT_TRUE(std::isfinite(r.relative_luminance)) << i;
    const color::Srgb s = color::to_srgb(r.xyz);
    for (int k = 0; k < 3; ++k)
      ASSERT_TRUE(std::isfinite(s.linear[k]) && std::isfinite(s.encoded[k]));
    if (pool.size() < 500) pool.push_back(c);
  }
}

TEST(NoNaN, Transforms) {
  Hostile h(2);
  using enum syntax::TransformOption;
  const syntax::TransformOption options[] = {Translate, RotateX, RotateY, RotateZ, Scale,
                                             MirrorX,   MirrorY, MirrorZ, Iterate, Array};
  for (int i = 0; i < 20000; ++i) {
    std::vector<geometry::XfStep> steps;
    for (int k = 0; k < 1 + i % 6; ++k) {
      geometry::XfStep s;
      s.option = options[(i * 3 + k * 5) % 10];
      const bool hostile = i % 4 == 0;
      s.operand[0] = hostile ? h.value() : h.mild();
      s.operand[1] = hostile ? h.value() : h.mild();
      s.operand[2] = hostile ? h.value() : h.mild();
      if (s.option == Scale && s.operand[0] == 0) s.operand[0] = 2;  // rejected by the syntax layer
      s.count = (i + k) % 7 - 1 + (i % 11 == 0 ? 1'000'000'000'000 : 0);
      steps.push_back(s);
    }
    const geometry::XfProgram p(steps);
    std::vector<std::int64_t> index;
    for (std::int64_t n : p.dimension_counts()) index.push_back(n - 1);
    const geometry::Transform t = geometry::compose(p.instance(index), p.instance());
    for (const auto& row : t.m)
      for (double v : row) ASSERT_TRUE(std::isfinite(v)) << i;
    ASSERT_TRUE(finite(t.t) && std::isfinite(t.scale) && t.scale > 0) << i;
  }
}

TEST(NoNaN, Geometry) {
  Hostile h(3);
  for (int i = 0; i < 20000; ++i) {
    const bool hostile = i % 3 == 0;
    std::vector<geometry::Vec3> poly;
    for (int k = 0; k < 3 + i % 5; ++k) poly.push_back(h.vec(hostile && k == i % 3));
    const geometry::FaceAnalysis f = geometry::analyze_face(poly);
    ASSERT_TRUE(finite(f.normal) && std::isfinite(f.area) && std::isfinite(f.diameter) &&
                std::isfinite(f.max_plane_distance))
        << i;
    const double r1 = hostile ? h.value() : h.mild(), r2 = hostile ? h.value() : h.mild();
    const std::vector<geometry::Primitive> prims = {
        geometry::Sphere{h.vec(hostile), r1},
        geometry::Cylinder{h.vec(hostile), r1, h.vec(false)},
        geometry::Cone{h.vec(false), r1, h.vec(hostile), r2},
        geometry::Ring{h.vec(hostile), h.vec(hostile), std::fabs(r1),
                       std::fabs(r1) + std::fabs(r2)},
        geometry::Torus{h.vec(false), h.vec(hostile), r1, r2},
        geometry::Prism{poly, r2}};
    for (const geometry::Primitive& p : prims) {
      geometry::check_primitive(p);
      // An area beyond the double range (sizes from about 1e154) is +inf, never NaN.
      const double area = geometry::surface_area(p);
      ASSERT_TRUE(area >= 0) << i;
      if (!std::isfinite(area)) {
        ASSERT_EQ(area, HUGE_VAL) << i;
      }
      const geometry::Box b = geometry::surface_extent(p);
      ASSERT_TRUE(finite(b.lo) && finite(b.hi)) << i << " " << p.index();
      const geometry::Mesh m = geometry::tessellate(p, 1 + i % 4);
      for (const geometry::Vec3& v : m.vertices) ASSERT_TRUE(finite(v)) << i << " " << p.index();
      ASSERT_TRUE(m.area() >= 0 && (std::isfinite(m.area()) || !std::isfinite(area)))
          << i << " " << p.index();
    }
    std::vector<geometry::Vec3> contours = poly;
    for (int k = 0; k < 3; ++k) contours.push_back(h.vec(hostile));
    const std::vector<std::uint32_t> sizes{static_cast<std::uint32_t>(poly.size()), 3};
    geometry::splice_holes(contours, sizes);  // must not crash; the result holds only indices
  }
}

}  // namespace
}  // namespace mgf
