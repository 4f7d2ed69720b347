// The questions the language server asks of the model: definition, declaration, references,
// visible names and the values a use sees, including across includes.
#include "grammar/model/queries.hpp"

#include <gtest/gtest.h>

#include "tests/support/scene.hpp"

namespace mgf::model {
namespace {

using test::Scene;

// Offset of the `n`-th occurrence (0-based) of `needle` in `text`.
std::uint32_t offset_of(const std::string& text, const std::string& needle, int n = 0) {
  std::size_t at = text.find(needle);
  while (n-- > 0) at = text.find(needle, at + 1);
  EXPECT_NE(at, std::string::npos) << needle;
  return static_cast<std::uint32_t>(at);
}

const std::string kText =
    "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\n"  // lines 1-6
    "f a b c\n"                                               // 7
    "v a =\n\tp 0 0 5\n"                                      // 8-9: a second version of a
    "f a b c\n"                                               // 10
    "m paint =\n\trd .3\nm gloss = paint\n\trs .1 .02\nm gloss\n";

TEST(Queries, DefinitionIsTheVersionInEffectAtTheUse) {
  Scene s(kText);
  const Model m = s.analyze();
  const std::optional<Reference> first_use = reference_at(m, 0, offset_of(kText, "f a") + 2);
  ASSERT_TRUE(first_use);
  EXPECT_EQ(first_use->role, Role::Geometry);
  ASSERT_TRUE(definition_of(m, *first_use));
  EXPECT_EQ(definition_of(m, *first_use)->line, 0u);
  const std::optional<Reference> second_use = reference_at(m, 0, offset_of(kText, "f a", 1) + 2);
  ASSERT_TRUE(second_use);
  EXPECT_EQ(definition_of(m, *second_use)->line, 7u) << "the redefinition at line 8";
  EXPECT_EQ(declaration_of(m, *second_use)->line, 0u) << "declaration: the first definition";
}

TEST(Queries, CursorAtTheEndOfAWord) {
  Scene s(kText);
  const Model m = s.analyze();
  const std::optional<Reference> r =
      reference_at(m, 0, offset_of(kText, "f a b c") + 3);  // just after `a`
  ASSERT_TRUE(r);
  EXPECT_EQ(m.files[0].text.substr(r->offset, r->length), "a");
  EXPECT_FALSE(reference_at(m, 0, offset_of(kText, "\tp 0 0 0")));
}

// References are packed (the column and length in a few bits): the longest lines the model
// interprets keep their exact positions, and longer lines are errors it does not interpret.
TEST(Queries, ReferencesOnTheLongestInterpretedLinesKeepTheirPositions) {
  const std::string pad(4080, ' ');
  const std::string name(3, 'w');
  const std::string text = "v " + name + " =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\n" +
                           pad + "f " + name + " b c\n" + std::string(5000, ' ') + "f b " + name +
                           " c\n";
  Scene s(text);
  const Model m = s.analyze();
  const std::uint32_t at = offset_of(text, "f " + name) + 2;
  const std::optional<Reference> r = reference_at(m, 0, at);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->at().line, 6u);
  EXPECT_EQ(r->at().column, 4082u);
  EXPECT_EQ(r->at().offset, at);
  EXPECT_EQ(r->at().length, 3u);
  EXPECT_EQ(r->role, Role::Geometry);
  EXPECT_EQ(r->kind, NameKind::Vertex);
  EXPECT_EQ(definition_of(m, *r)->line, 0u);
  // The 5,000-byte line is MGF107 and not interpreted: no reference on it.
  EXPECT_FALSE(reference_at(m, 0, offset_of(text, "f b " + name) + 4));
}

TEST(Queries, TemplatesAndSelectsAreReferences) {
  Scene s(kText);
  const Model m = s.analyze();
  const std::optional<Reference> tmpl = reference_at(m, 0, offset_of(kText, "= paint") + 2);
  ASSERT_TRUE(tmpl);
  EXPECT_EQ(tmpl->role, Role::Template);
  EXPECT_EQ(tmpl->kind, NameKind::Material);
  EXPECT_EQ(definition_of(m, *tmpl)->line, 10u);
  const std::optional<Reference> select = reference_at(m, 0, offset_of(kText, "m gloss\n") + 2);
  ASSERT_TRUE(select);
  EXPECT_EQ(select->role, Role::Select);
  EXPECT_EQ(definition_of(m, *select)->line, 12u);
}

TEST(Queries, ReferencesWithAndWithoutDefinitions) {
  Scene s(kText);
  const Model m = s.analyze();
  const std::optional<Reference> r = reference_at(m, 0, offset_of(kText, "f a") + 2);
  ASSERT_TRUE(r);
  EXPECT_EQ(references_to(m, *r, false).size(), 2u);  // the two faces
  EXPECT_EQ(references_to(m, *r, true).size(), 4u);   // and the two definitions
}

TEST(Queries, AcrossIncludes) {
  Scene s("i lib/v.mgf\nf x y z\n");
  s.add("lib/v.mgf", "v x =\n\tp 0 0 0\nv y =\n\tp 1 0 0\nv z =\n\tp 0 1 0\n");
  const Model m = s.analyze();
  const std::optional<Reference> use = reference_at(m, m.main_file, 14);  // `x` in `f x y z`
  ASSERT_TRUE(use);
  const auto def = definition_of(m, *use);
  ASSERT_TRUE(def);
  EXPECT_EQ(m.files[def->file].path, "lib/v.mgf");
  EXPECT_EQ(def->line, 0u);
  EXPECT_EQ(def->column, 2u);
  const FileId lib = file_of(m, "lib/v.mgf");
  ASSERT_NE(lib, kNone);
  const std::optional<Reference> defn = reference_at(m, lib, 2);
  ASSERT_TRUE(defn);
  EXPECT_EQ(references_to(m, *defn, false).size(), 1u) << "the use in the including file";
}

TEST(Queries, UndefinedNamesHaveNoDefinition) {
  Scene s("f a b c\n");
  const Model m = s.analyze();
  const std::optional<Reference> r = reference_at(m, 0, 2);
  ASSERT_TRUE(r);
  EXPECT_FALSE(definition_of(m, *r));
}

TEST(Queries, VisibleNamesAreThoseDefinedBeforeTheLine) {
  Scene s(kText);
  const std::string path = s.main_path();
  const Model whole = s.analyze();
  MemoryFileSource files;
  const Model at_first_face = analyze_until(path, kText, files, {}, path, offset_of(kText, "f a"));
  EXPECT_TRUE(at_first_face.stopped);
  std::vector<std::string> names;
  for (const VisibleName& v : visible_names(at_first_face, NameKind::Vertex))
    names.emplace_back(v.name);
  EXPECT_EQ(names, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_TRUE(visible_names(at_first_face, NameKind::Material).empty()) << "paint comes later";
  const Model at_end = analyze_until(path, kText, files, {}, path, offset_of(kText, "m gloss\n"));
  EXPECT_EQ(visible_names(at_end, NameKind::Material).size(), 2u);
}

TEST(Queries, ValuesAUseSees) {
  // The same name, two uses, two positions: hover shows the values at each.
  MemoryFileSource files;
  const Model before =
      analyze_until("main.mgf", kText, files, {}, "main.mgf", offset_of(kText, "f a"));
  const std::uint32_t v1 = binding_of(before, NameKind::Vertex, "a");
  ASSERT_NE(v1, kNone);
  EXPECT_EQ(before.vertex_point(before.vertices[before.versions[v1].value]),
            (std::array<double, 3>{0, 0, 0}));
  const Model later =
      analyze_until("main.mgf", kText, files, {}, "main.mgf", offset_of(kText, "f a", 1));
  const std::uint32_t v2 = binding_of(later, NameKind::Vertex, "a");
  EXPECT_EQ(later.vertex_point(later.vertices[later.versions[v2].value]),
            (std::array<double, 3>{0, 0, 5}));
  // The material being defined, as it stands at `m gloss` (its rs is set already).
  const Model at_select =
      analyze_until("main.mgf", kText, files, {}, "main.mgf", offset_of(kText, "m gloss\n"));
  const std::uint32_t g = binding_of(at_select, NameKind::Material, "gloss");
  EXPECT_EQ(at_select.materials[at_select.versions[g].value].rs, .1);
  EXPECT_EQ(at_select.materials[at_select.versions[g].value].rd, .3) << "copied from paint";
}

TEST(Queries, StopInsideAnInclude) {
  Scene s("v p =\n\tp 9 9 9\ni lib/x.mgf\n");
  const std::string lib = "v q =\n\tp 1 1 1\nf p q p\n";
  s.add("lib/x.mgf", lib);
  MemoryFileSource files;
  files.add("lib/x.mgf", lib);
  const Model m = analyze_until("main.mgf", "v p =\n\tp 9 9 9\ni lib/x.mgf\n", files, {},
                                "lib/x.mgf", offset_of(lib, "f p"));
  EXPECT_TRUE(m.stopped);
  std::vector<std::string> names;
  for (const VisibleName& v : visible_names(m, NameKind::Vertex)) names.emplace_back(v.name);
  EXPECT_EQ(names, (std::vector<std::string>{"p", "q"}));
}

// A stop inside a file included with a transform has that transform in force (hover shows world
// positions by it), whether or not the file has an object open there (found by review: with an
// object open, the include's transform was popped).
TEST(Queries, StopInsideAnIncludeWithATransform) {
  for (const std::string lib :
       {"v a =\n\tp 1 2 3\nsph a 1\n", "o box\nv a =\n\tp 1 2 3\nsph a 1\no\n"}) {
    const std::string main = "i inc.mgf -t 10 0 0\n";
    MemoryFileSource files;
    files.add("inc.mgf", lib);
    const Model m = analyze_until("main.mgf", main, files, {}, "inc.mgf", offset_of(lib, "sph a"));
    ASSERT_TRUE(m.stopped) << lib;
    ASSERT_NE(m.current_transform, kNone) << lib;
    EXPECT_EQ(m.transforms[m.current_transform].words, "-t 10 0 0") << lib;
  }
}

}  // namespace
}  // namespace mgf::model
