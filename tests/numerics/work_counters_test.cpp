// Demand-driven work, proven by counters (numerics.md §3.6, T-lazy-1, T-lazy-2, T-lazy-4): making
// definitions computes nothing; asking twice computes once; geometry-only work does no colour,
// tessellation or matrix work; deferred and immediate evaluation give bit-identical results; the
// counters are per thread.
#include "grammar/numerics/work_counters.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <thread>
#include <vector>

#include "grammar/color/color.hpp"
#include "grammar/color/srgb.hpp"
#include "grammar/geometry/face.hpp"
#include "grammar/geometry/holes.hpp"
#include "grammar/geometry/predicates.hpp"
#include "grammar/geometry/primitives.hpp"
#include "grammar/geometry/transform.hpp"
#include "grammar/numerics/memo.hpp"

namespace mgf {
namespace {

using numerics::WorkScope;

TEST(Memo, ComputesOnceEvenUnderContention) {
  const numerics::Memo<int> memo;
  std::atomic<int> calls{0};
  EXPECT_FALSE(memo.ready());
  EXPECT_EQ(memo.peek(), nullptr);
  std::vector<std::thread> threads;
  for (int i = 0; i < 8; ++i)
    threads.emplace_back([&] { EXPECT_EQ(memo.get([&] { return ++calls * 0 + 42; }), 42); });
  for (auto& t : threads) t.join();
  EXPECT_EQ(calls.load(), 1);
  EXPECT_TRUE(memo.ready());
  EXPECT_EQ(*memo.peek(), 42);
}

TEST(Counters, PerThreadAndResettable) {
  numerics::reset_work_counters();
  EXPECT_EQ(numerics::work_counters(), numerics::WorkCounters{});
  std::thread([] { color::evaluate(color::BlackbodyDef{3000}); }).join();
  EXPECT_EQ(numerics::work_counters().color_evaluations, 0u);  // counted on the other thread
  color::evaluate(color::BlackbodyDef{3000});
  EXPECT_EQ(numerics::work_counters().color_evaluations, 1u);
  EXPECT_EQ(numerics::work_counters().spectral_samples, 95u);  // the observer grid
  numerics::reset_work_counters();
  EXPECT_EQ(numerics::work_counters().color_evaluations, 0u);
}

TEST(Lazy, DefinitionsComputeNothing) {
  WorkScope scope;
  const auto c = color::Color::make(color::BlackbodyDef{5000});
  const auto m = color::Color::make(
      color::MixDef{{{1, c}, {2, color::Color::make(color::ChromaticityDef{})}}});
  const geometry::XfProgram xf(
      std::vector<geometry::XfStep>{{syntax::TransformOption::Array, {0, 0, 0}, 1000},
                                    {syntax::TransformOption::RotateZ, {1, 0, 0}, 0}});
  const geometry::LazyTessellation sphere(geometry::Sphere{{0, 0, 0}, 1});
  EXPECT_EQ(xf.instance_count().value, 1000u);  // counting instances is not building them
  EXPECT_EQ(scope.delta(), numerics::WorkCounters{});
  EXPECT_FALSE(c->evaluated());
  EXPECT_FALSE(m->evaluated());
  EXPECT_FALSE(sphere.tessellated());
}

TEST(Lazy, AskingTwiceConvertsOnce) {
  const auto c = color::Color::make(color::BlackbodyDef{5000});
  WorkScope scope;
  const color::ColorResult& first = c->result();
  const color::ColorResult& second = c->result();
  EXPECT_EQ(&first, &second);
  EXPECT_EQ(scope.delta().color_evaluations, 1u);
  // A mix evaluates each operand once, however often it is used.
  const auto a = color::Color::make(color::ChromaticityDef{0.3, 0.4});
  const auto mix = color::Color::make(color::MixDef{{{1, a}, {2, a}, {3, c}}});
  WorkScope mix_scope;
  mix->result();
  mix->result();
  EXPECT_EQ(mix_scope.delta().color_evaluations, 2u);  // mix and a; c was done
}

TEST(Lazy, FacesOnlyWorkDoesNoOtherWork) {
  // The numerics a faces-only file needs: face checks and exact predicates.
  WorkScope scope;
  for (int i = 0; i < 1000; ++i) {
    const double z = i * 0.001;
    geometry::analyze_face(std::vector<geometry::Vec3>{{0, 0, z}, {1, 0, z}, {1, 1, z}, {0, 1, z}});
  }
  const numerics::WorkCounters d = scope.delta();
  EXPECT_EQ(d.face_analyses, 1000u);
  EXPECT_EQ(d.color_evaluations, 0u);
  EXPECT_EQ(d.spectral_samples, 0u);
  EXPECT_EQ(d.tessellations, 0u);
  EXPECT_EQ(d.faces_tessellated, 0u);
  EXPECT_EQ(d.transform_builds, 0u);
  EXPECT_EQ(d.matrix_products, 0u);
  EXPECT_EQ(d.hole_splices, 0u);
}

// A small "file" of colour versions: cct, cspec, cxy and mixes of earlier versions.
std::vector<std::shared_ptr<const color::Color>> colour_file() {
  using namespace color;
  std::vector<std::shared_ptr<const Color>> v;
  v.push_back(Color::make(BlackbodyDef{2700}));
  v.push_back(Color::make(ChromaticityDef{0.64, 0.33}));
  v.push_back(Color::make(SpectrumDef{400, 700, {0.1, 0.4, 0.9, 1, 0.7, 0.3, 0.2}}));
  v.push_back(Color::make(MixDef{{{1, v[0]}, {0.5, v[1]}}}));
  v.push_back(Color::make(MixDef{{{2, v[3]}, {1, v[2]}, {-0.1, v[1]}}}));
  v.push_back(Color::make(BlackbodyDef{1e25}));
  v.push_back(Color::make(MixDef{{{1, v[5]}, {1, v[4]}}}));
  return v;
}

TEST(Lazy, DeferredAndImmediateAreBitIdentical) {
  // Immediate: evaluate each version as it is made, in file order. Deferred: evaluate only at the
  // end, newest first (the order a hover on the last line would cause).
  const auto eager = colour_file();
  for (const auto& c : eager) c->result();
  const auto lazy = colour_file();
  for (auto it = lazy.rbegin(); it != lazy.rend(); ++it) (*it)->result();
  ASSERT_EQ(eager.size(), lazy.size());
  for (std::size_t i = 0; i < eager.size(); ++i) {
    const color::ColorResult &a = eager[i]->result(), &b = lazy[i]->result();
    EXPECT_EQ(std::memcmp(&a.xyz, &b.xyz, sizeof a.xyz), 0) << i;
    EXPECT_EQ(std::memcmp(&a.xy, &b.xy, sizeof a.xy), 0) << i;
    EXPECT_EQ(a.issues, b.issues) << i;
    const color::Srgb sa = color::to_srgb(a.xyz), sb = color::to_srgb(b.xyz);
    EXPECT_EQ(std::memcmp(sa.linear, sb.linear, sizeof sa.linear), 0) << i;
  }
  // Transforms: an instance built directly equals the same instance built after others.
  const geometry::XfProgram p(
      std::vector<geometry::XfStep>{{syntax::TransformOption::Array, {0, 0, 0}, 100},
                                    {syntax::TransformOption::RotateY, {3.7, 0, 0}, 0},
                                    {syntax::TransformOption::Translate, {1, 2, 3}, 0}});
  const geometry::Transform direct = p.instance({{77}});
  for (std::int64_t k = 0; k < 100; ++k) p.instance({{k}});
  EXPECT_EQ(p.instance({{77}}), direct);
}

TEST(Lazy, HoverOneColourCountsExactlyOne) {
  const auto file = colour_file();
  WorkScope scope;
  file[0]->result();  // hover the first cct
  EXPECT_EQ(scope.delta().color_evaluations, 1u);
  EXPECT_EQ(scope.delta().spectral_samples, 95u);
  file[0]->result();  // re-hover
  EXPECT_EQ(scope.delta().color_evaluations, 1u);
}

}  // namespace
}  // namespace mgf
