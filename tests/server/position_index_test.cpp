// The position index answers "what is under the cursor" for every offset exactly as a scan of
// all the model's records would, while keeping names as 4-byte indices into the references.
#include "server/analysis/position_index.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "tests/support/reference_oracle.hpp"
#include "tests/support/scene.hpp"

namespace mgf::lsp::analysis {
namespace {

struct Expected {
  model::FileId file;
  std::uint32_t offset, length;
  TargetKind kind;
};

// The oracle: every target the model has, first reading first; the one whose word contains
// `offset`, else one that ends exactly there.
std::optional<Expected> scan(const model::Model& m, model::FileId file, std::uint32_t offset) {
  std::vector<Expected> all;
  const auto add = [&](const model::Site& s, TargetKind k) {
    if (s.valid()) all.push_back({s.file, s.offset, s.length, k});
  };
  for (const model::Reference& r : m.references) add(r.at(), TargetKind::Name);
  for (const auto& inc : m.includes) add(inc.at, TargetKind::IncludePath);
  for (const auto& ies : m.ies_files) add(ies.at, TargetKind::IesPath);
  for (const auto& x : m.transforms) {
    if (x.at.valid() && m.files[x.at.file].text.substr(x.at.offset, x.at.length) == "xf")
      add(x.at, TargetKind::TransformOpen);
    add(x.closed, TargetKind::TransformClose);
  }
  for (const auto& o : m.objects) {
    add(o.closed, TargetKind::ObjectClose);
    add(o.opened, TargetKind::ObjectOpen);
    // The `o` keyword: the first word of the name's line.
    if (!o.opened.valid()) continue;
    const std::string_view text = m.files[o.opened.file].text;
    std::uint32_t k = o.opened.offset - o.opened.column;
    while (text[k] == ' ' || text[k] == '\t') ++k;
    if (text[k] == 'o' && k + 1 < o.opened.offset)
      all.push_back({o.opened.file, k, 1, TargetKind::ObjectOpen});
  }
  for (const Expected& e : all)
    if (e.file == file && e.offset <= offset && offset < e.offset + e.length) return e;
  for (const Expected& e : all)
    if (e.file == file && offset == e.offset + e.length) return e;
  return std::nullopt;
}

TEST(PositionIndex, EveryOffsetAnswersAsAScanOfAllRecords) {
  // An include read twice (its uses recorded on both readings), names in the main file before
  // and after it, transforms, objects and their closes, words that touch line ends.
  test::Scene s(
      "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\n"
      "o box\nxf -t 1 0 0\ni lib/part.mgf\nf a b c\nxf\ni lib/part.mgf -s 2\no\n"
      "m red =\n\tc\n\t\tcxy .6 .3\nm red\nc x =\n\tcxy .3 .3\nc y = x\ncmix 1 x 2 y\nf c b a\n");
  s.add("lib/part.mgf", "v d =\n\tp 0 0 1\nf a b d\nsph d .5\n");
  // The oracle reads a model that records every use; the index serves one that does not
  // record the main file's geometry uses (they are found from the text).
  model::Options all;
  all.record_main_geometry = true;
  const model::Model m = s.analyze(all), lazy = s.analyze();
  ASSERT_GT(m.references.size(), 20u);
  ASSERT_LT(lazy.references.size(), m.references.size());
  const PositionIndex index(lazy);
  for (model::FileId f = 0; f < m.files.size(); ++f)
    for (std::uint32_t o = 0; o <= m.files[f].text.size(); ++o) {
      const std::optional<Expected> want = scan(m, f, o);
      const std::optional<Target> got = index.at(f, o);
      ASSERT_EQ(got.has_value(), want.has_value()) << "file " << f << " offset " << o;
      if (!want) continue;
      EXPECT_EQ(got->offset, want->offset) << "file " << f << " offset " << o;
      EXPECT_EQ(got->length, want->length) << "file " << f << " offset " << o;
      EXPECT_EQ(got->kind, want->kind) << "file " << f << " offset " << o;
      if (got->kind == TargetKind::Name) {
        // The first reading's record of that position, with the version it bound to.
        const model::Reference* first = nullptr;
        for (const model::Reference& r : m.references)
          if (r.file == f && r.offset == got->offset) {
            first = &r;
            break;
          }
        ASSERT_NE(first, nullptr);
        EXPECT_TRUE(test::same_reference(got->name, *first)) << "file " << f << " offset " << o;
      }
    }
  EXPECT_EQ(index.at(static_cast<model::FileId>(m.files.size()), 0), std::nullopt);
}

TEST(PositionIndex, RecordedNamesCostFourBytesEach) {
  std::string text;
  for (int i = 0; i < 2000; ++i)
    text += "v v" + std::to_string(i) + " =\n\tp 0 0 " + std::to_string(i) + "\n";
  for (int i = 0; i + 2 < 2000; ++i)
    text += "f v" + std::to_string(i) + " v" + std::to_string(i + 1) + " v" +
            std::to_string(i + 2) + "\n";
  test::Scene s(text);
  model::Options all;
  all.record_main_geometry = true;
  const model::Model m = s.analyze(all), lazy = s.analyze();
  const PositionIndex index(m), lazy_index(lazy);
  EXPECT_LE(index.memory_bytes(), m.references.size() * sizeof(std::uint32_t) + 256);
  // Without the faces' uses: only the definitions are recorded and indexed.
  EXPECT_EQ(lazy.references.size(), 2000u);
  EXPECT_LE(lazy_index.memory_bytes(), 2000 * sizeof(std::uint32_t) + 256);
  const auto t = lazy_index.at(0, static_cast<std::uint32_t>(text.find("f v7 ") + 3));
  ASSERT_TRUE(t);
  EXPECT_EQ(t->kind, TargetKind::Name);
  EXPECT_EQ(t->name.role, model::Role::Geometry);
  EXPECT_EQ(t->name.version, 7u);  // the eighth definition: v7
}

}  // namespace
}  // namespace mgf::lsp::analysis
