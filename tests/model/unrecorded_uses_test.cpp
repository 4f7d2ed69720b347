// The main file's geometry vertex uses are not recorded in the model (they are most of a large
// file's references); queries find them from the text. These tests compare what they find with
// what the fold records when asked to, on scenes built to be awkward and on every example.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "grammar/model/queries.hpp"
#include "lint/disk_file_source.hpp"
#include "tests/support/reference_oracle.hpp"
#include "tests/support/scene.hpp"

namespace mgf::model {
namespace {

namespace fs = std::filesystem;

std::size_t compare(test::Scene& s, const std::string& label, Options o = {}) {
  Options recorded = o;
  recorded.record_main_geometry = true;
  const Model a = s.analyze(o), b = s.analyze(recorded);
  // The names visible at a line come from the same bindings (completion uses them).
  EXPECT_GT(test::expect_visible_names_as_stopped(
                a, [&](std::uint32_t at) { return s.analyze_until(at, o); }, label, 1000),
            0u);
  return test::expect_unrecorded_uses_found(a, b, label);
}

TEST(UnrecordedUses, AwkwardScenesResolveAsTheFoldDid) {
  // Redefinitions, an undefined first use, an include read twice (its own versions bound again
  // on the second reading), every geometry entity, holes, continuations, a line with a syntax
  // error (not interpreted, but their vertex words are uses to queries: 14 of them), a CR LF line
  // end, and a vertex named like a number.
  test::Scene s(
      "v a =\n\tp 0 0 0\n\tn 0 0 1\nv b =\n\tp 1 0 0\nv 7 =\n\tp 0 1 0\n"
      "f a b 7\nf a b q\nf q a b\n"
      "i lib/v.mgf\nf a b c\nv a =\n\tp 0 0 2\nf a b c\ni lib/v.mgf\nf a b c\n"
      "fh a b c - 7 q a\nprism a b c 2\nsph a 1\ncyl a 1 b\ncone a 1 b 2\nring a 0 1\n"
      "torus a .1 1\nf a \\\n  b \\\n  c\nf a b\nf a b c 1.5.5\r\nf b c 7\r\n"
      "xf -t 1 0 0\nf a b c\nxf\no box\nf c b a\no\n");
  s.add("lib/v.mgf", "v a =\n\tp 5 5 5\nv c =\n\tp 0 0 3\nf a c c\n");
  EXPECT_EQ(compare(s, "awkward"), 48u);
}

TEST(UnrecordedUses, PreloadsAndStoppedModels) {
  test::Scene s("f a b c\nv a =\n\tp 0 0 9\nf a b c\nf c b a\n");
  s.add("verts.mgf", "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\n");
  Options o;
  o.preload = {"verts.mgf"};
  EXPECT_EQ(compare(s, "preload", o), 9u);
  // The main file includes the preloaded file again after redefining `a`: its versions are bound
  // again from that line on, not before it.
  test::Scene again("f a b c\nv a =\n\tp 0 0 9\nf a b c\ni verts.mgf\nf a b c\n");
  again.add("verts.mgf", "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\n");
  EXPECT_EQ(compare(again, "preload included again", o), 9u);
  // A preload that binds its own version again after a redefinition (it reads its include
  // twice): the main file starts with the include's version, not the newest one.
  test::Scene twice("f a b c\n");
  twice.add("pre.mgf", "i v.mgf\nv a =\n\tp 0 0 7\ni v.mgf\n");
  twice.add("v.mgf", "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\n");
  Options p;
  p.preload = {"pre.mgf"};
  EXPECT_EQ(compare(twice, "preload read twice", p), 3u);
  // A model stopped before the third face: nothing after the stop is found.
  const std::string text = "f a b c\nv a =\n\tp 0 0 9\nf a b c\nf c b a\n";
  test::Scene t(text);
  t.add("verts.mgf", "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\n");
  MemoryFileSource files;
  files.add("main.mgf", text);
  files.add("verts.mgf", "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\n");
  const auto stop = static_cast<std::uint32_t>(text.find("f c b a"));
  const Model stopped = analyze_until("main.mgf", text, files, o, "main.mgf", stop);
  EXPECT_TRUE(
      main_vertex_use_at(stopped, static_cast<std::uint32_t>(text.find("f a b c\n", 8) + 2)));
  EXPECT_FALSE(main_vertex_use_at(stopped, stop + 2));
  EXPECT_EQ(main_vertex_uses(stopped, "c").size(), 2u);
}

TEST(UnrecordedUses, VisibleNamesAtALine) {
  // Colours, materials and vertices; a failed definition (unknown: not offered), a redefinition,
  // and names an include makes, visible only after its line.
  test::Scene s(
      "c red =\n\tcxy .6 .3\nm paint =\n\tc red\nv a =\n\tp 0 0 0\nv 1.5.5 =\nf a\n"
      "i lib/v.mgf\nv a =\n\tp 0 0 2\nf a b\n");
  s.add("lib/v.mgf", "v b =\n\tp 5 5 5\n");
  const Model m = s.analyze();
  const auto names = [&](NameKind k, std::string_view before) {
    std::string out;
    const std::string_view text = m.files[m.main_file].text;
    for (const VisibleName& n :
         visible_in_main(m, k, static_cast<std::uint32_t>(text.find(before))))
      out += std::string(n.name) + "@" + std::to_string(m.versions[n.version].defined.line) + " ";
    return out;
  };
  EXPECT_EQ(names(NameKind::Color, "c red ="), "");
  EXPECT_EQ(names(NameKind::Color, "m paint"), "red@0 ");
  EXPECT_EQ(names(NameKind::Material, "v a ="), "paint@2 ");
  EXPECT_EQ(names(NameKind::Vertex, "f a\n"), "a@4 ");
  EXPECT_EQ(names(NameKind::Vertex, "i lib"), "a@4 ");
  EXPECT_EQ(names(NameKind::Vertex, "v a =\n\tp 0 0 2"), "a@4 b@0 ");
  EXPECT_EQ(names(NameKind::Vertex, "f a b"), "a@9 b@0 ");
  compare(s, "visible");
}

TEST(UnrecordedUses, WordsThatAreNotVertexUsesFindNothing) {
  const std::string text =
      "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\n# f a b c\nf a b c\nsph a 1\n";
  test::Scene s(text);
  const Model m = s.analyze();
  for (std::uint32_t o = 0; o < text.find("f a b c\n", 30); ++o)
    EXPECT_FALSE(main_vertex_use_at(m, o)) << o;  // definitions, values, the comment
  EXPECT_FALSE(main_vertex_use_at(m, static_cast<std::uint32_t>(text.find("sph a 1") + 6)));
  EXPECT_EQ(main_vertex_uses(m, "a").size(), 2u);
  EXPECT_EQ(main_vertex_uses(m, "1").size(), 0u);
  EXPECT_EQ(main_vertex_uses(m, "nothing").size(), 0u);
}

TEST(UnrecordedUses, EveryExample) {
  std::size_t compared = 0;
  for (const auto& e : fs::directory_iterator(fs::path(MGF_SOURCE_DIR) / "tests/examples")) {
    if (e.path().extension() != ".mgf") continue;
    lint::DiskFileSource disk;
    std::string error;
    const LoadedFile* f = disk.load(e.path().string(), error);
    ASSERT_NE(f, nullptr) << error;
    Options o, recorded;
    o.main_key = recorded.main_key = f->key;
    recorded.record_main_geometry = true;
    const Model a = analyze(e.path().string(), f->text, disk, o);
    const Model b = analyze(e.path().string(), f->text, disk, recorded);
    compared += test::expect_unrecorded_uses_found(a, b, e.path().filename().string());
    test::expect_visible_names_as_stopped(
        a,
        [&](std::uint32_t at) {
          return analyze_until(e.path().string(), f->text, disk, o, e.path().string(), at);
        },
        e.path().filename().string());
  }
  EXPECT_GT(compared, 30u);
}

}  // namespace
}  // namespace mgf::model
