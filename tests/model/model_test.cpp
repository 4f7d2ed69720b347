// The context model, rule by rule: each case is a small scene with the exact expected findings
// (CODE@LINE:COLUMN). Semantics follow REFERENCE.md §3–9; deliberate differences from Radiance's
// parser say why.
#include "grammar/model/model.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "tests/support/scene.hpp"

namespace mgf::model {
namespace {

using test::Findings;
using test::Scene;

Findings findings(const std::string& text) {
  return Scene(text).findings();
}
std::string message(const std::string& text, const std::string& code) {
  return Scene(text).message(code);
}

// A few vertices most cases need: a b c form a triangle, n0 has a normal.
const std::string kVertices =
    "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\nv n0 =\n\tp 0 0 1\n\tn 0 0 1\n";
// kVertices has 9 lines; scene lines start at 10.

// ---- named contexts -----------------------------------------------------------------------------

TEST(Names, DefinitionBeforeUseIsClean) {
  EXPECT_EQ(findings(kVertices + "f a b c\nring n0 0 1\n"), Findings{});
}

TEST(Names, UndefinedNamesAreReportedAtEveryUse) {
  Scene s("f a b c\nf a b c\nv a =\n\tp 0 0 0\n");
  const Model m = s.analyze();
  // Each use is an error of its own, so that hiding one (a suppression, a rule turned off in the
  // file it is in) hides no other. `a` is defined later, which each of its uses says (and that
  // later definition is itself never used).
  EXPECT_EQ(test::findings_of(m), (Findings{"MGF201@1:3", "MGF201@1:5", "MGF201@1:7", "MGF201@2:3",
                                            "MGF201@2:5", "MGF201@2:7", "MGF205@3:3"}));
  for (const std::size_t i : {0, 3}) {
    const Diagnostic& a = m.diagnostics[m.main_file][i];
    EXPECT_EQ(a.message,
              "vertex `a` is not defined; it is defined only later, and names must be defined "
              "before they are used");
    ASSERT_EQ(a.related.size(), 1u);
    EXPECT_EQ(a.related[0].message, "defined here, later");
    EXPECT_EQ(a.related[0].range.start.line, 2u);
  }
  EXPECT_EQ(m.diagnostics[m.main_file][4].message, "vertex `b` is not defined");
  EXPECT_TRUE(m.diagnostics[m.main_file][4].related.empty());
}

TEST(Names, NameSpacesAreSeparate) {
  // caustic.mgf's bug: a colour `gold`, then `m gold`.
  EXPECT_EQ(findings("c gold =\n\tcxy .45 .4\nm gold\n"), (Findings{"MGF203@3:3"}));
  EXPECT_NE(
      message("c gold =\n\tcxy .45 .4\nm gold\n", "MGF203").find("a colour of that name exists"),
      std::string::npos);
  // A vertex and a material may share a name.
  EXPECT_EQ(
      findings("m a =\n\trd .5\nv a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\nf a b c\n"),
      Findings{});
}

TEST(Names, SelectingAnUndefinedNameMakesItUnknownWithoutCascades) {
  // The reference stops; here each `m blue` is an error, and the fields and surfaces after it
  // are silent.
  EXPECT_EQ(findings(kVertices + "m blue\n\trd .5\nf a b c\nm blue\nring n0 0 1\n"),
            (Findings{"MGF203@10:3", "MGF203@13:3"}));
}

TEST(Names, BlankBeforeEqualsHint) {
  EXPECT_NE(message("c red=\n", "MGF202").find("blank before `=`"), std::string::npos);
}

TEST(Names, CaseSuggestion) {
  EXPECT_NE(message("c Red =\n\tcxy .6 .3\nm x =\n\tc red\n\trd .5\n", "MGF202")
                .find("did you mean `Red`"),
            std::string::npos);
}

TEST(Names, TemplateCopiesValuesByValue) {
  Scene s("m paint =\n\trd .35\nm paint2 = paint\n\trs .02 .1\nm paint\n\trd .5\n");
  const Model m = s.analyze();
  const auto p2 = m.versions[m.symbols[m.find_symbol(NameKind::Material, "paint2")].latest];
  EXPECT_EQ(m.materials[p2.value].rd, .35)
      << "later changes to the template do not affect the copy";
  EXPECT_EQ(m.materials[p2.value].rs, .02);
  const auto p = m.versions[m.symbols[m.find_symbol(NameKind::Material, "paint")].latest];
  EXPECT_EQ(m.materials[p.value].rd, .5);
}

TEST(Names, UndefinedTemplateFailsTheDefinitionQuietly) {
  // `m x = nosuch`: one error; x is unknown, so using it is silent.
  EXPECT_EQ(findings(kVertices + "m x = nosuch\nf a b c\nm x\nring n0 0 1\n"),
            (Findings{"MGF203@10:7"}));
}

TEST(Names, SelfTemplate) {
  EXPECT_EQ(findings("m steel = steel\n"), (Findings{"MGF204@1:11"}));
  // Copying an existing name into a new version of itself is harmless.
  EXPECT_EQ(
      findings(kVertices + "m steel =\n\trd .2\nf a b c\nm steel = steel\nf a b c\nring n0 0 1\n"),
      Findings{});
}

TEST(Names, UnusedDefinitions) {
  EXPECT_EQ(findings(kVertices + "v spare =\n\tp 1 1 1\nf a b c\nring n0 0 1\n"),
            (Findings{"MGF205@10:3"}));
  // Only in files with geometry: a library of materials, colours or vertices is not flagged.
  EXPECT_EQ(findings("c red =\n\tcxy .6 .3\nm paint =\n\tc red\n\trd .5\n"), Findings{});
  EXPECT_EQ(findings(kVertices + "v spare =\n\tp 1 1 1\n"), Findings{});
  // A surface anywhere in the file counts, before the definitions too; so does a malformed
  // one (though the names it refers to are not reported: see the next test), and a misspelt
  // surface keyword (the vertex's only use is on that line).
  EXPECT_EQ(findings("sph spare 1\nv spare =\n\tp 1 1 1\n"),
            (Findings{"MGF201@1:5", "MGF205@2:3"}));
  EXPECT_EQ(findings("v spare =\n\tp 1 1 1\nsph other\n"), (Findings{"MGF205@1:3", "MGF102@3:1"}));
  EXPECT_EQ(findings("v spare =\n\tp 1 1 1\nSph spare 1\n"),
            (Findings{"MGF205@1:3", "MGF101@3:1"}));
  // ... but not an unknown keyword that suggests no surface, nor a comment missing its blank.
  EXPECT_EQ(findings("v spare =\n\tp 1 1 1\nvv spare\n"), (Findings{"MGF101@3:1"}));
  EXPECT_EQ(findings("v spare =\n\tp 1 1 1\n#f spare\n"), (Findings{"MGF114@3:1"}));
  EXPECT_EQ(findings(kVertices + "m unused =\n\trd .5\nm\nf a b c\nring n0 0 1\n"),
            (Findings{"MGF205@10:3"}));
}

TEST(Names, NamesOnARejectedLineAreNotReportedUnused) {
  // The line's own error says what is wrong; its names are not also unused, or redefined before
  // use, because of it: a face one vertex short, a face of more words than the reference reads,
  // a malformed sphere, mixture and material selection.
  EXPECT_EQ(findings("v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nf a b\n"), (Findings{"MGF102@5:1"}));
  std::string wide = "v a =\n\tp 0 0 0\nf";
  for (int i = 0; i < 1100; ++i) wide += " a";
  EXPECT_EQ(findings(wide + "\n"), (Findings{"MGF108@3:2047"}));
  EXPECT_EQ(findings("v a =\n\tp 0 0 0\nsph a 1 2\nv a =\n\tp 1 0 0\nsph a 1\n"),
            (Findings{"MGF102@3:9"}));
  EXPECT_EQ(
      findings(kVertices + "c red =\n\tcxy .6 .3\nc mix =\n\tcmix 1 red 2\nm wood =\n\trd .5\n"
                           "m wood x\nf a b c\nring n0 0 1\n"),
      (Findings{"MGF102@13:2", "MGF103@16:8"}));
  // Only names that exist: an undefined one on a rejected line is not reported either (the
  // line is not read), and a misspelt keyword's words are not names of anything.
  EXPECT_EQ(findings("f x y\n"), (Findings{"MGF102@1:1"}));
}

// Contexts left open at the end of a file are closed innermost first, but reported in the
// order of the text: the cap lists the first ones, and its summary follows them (found by stress
// test: the last ones were listed, under a summary at a line above them).
TEST(Contexts, UnclosedOnesPastTheCapAreTheLastOnes) {
  std::string text;
  for (int i = 0; i < 3; ++i) text += "o part\nxf -t 1 0 0\n";
  Options o;
  o.max_findings_per_rule = 4;
  const Model m = Scene(text).analyze(o);
  EXPECT_EQ(test::findings_of(m),
            (Findings{"MGF303@1:3", "MGF303@2:1", "MGF303@3:3", "MGF303@4:1", "MGF303@5:3"}));
  EXPECT_EQ(m.diagnostics[m.main_file][4].message,
            "2 more MGF303 findings in this file are not listed, from here on (the first 4 are)");
}

TEST(Names, UnusedDefinitionsPastTheCapAreSummedUp) {
  // Per file, the first in reading order (of every kind together), then one summary finding at
  // the first left out.
  std::string text = kVertices + "i part.mgf\nring n0 0 1\n";  // 11 lines
  for (int i = 0; i < 4; ++i) text += "v spare" + std::to_string(i) + " =\n\tp 1 1 1\n";
  text += "m dull =\n\trd .5\nm\nf a b c\n";  // the material: line 20
  Scene scene(text);
  scene.add("part.mgf", "v p1 =\n\tp 0 0 0\nv p2 =\n\tp 1 0 0\nv p3 =\n\tp 0 1 0\nsph a 1\n");
  Options o;
  o.max_findings_per_rule = 2;
  const Model m = scene.analyze(o);
  EXPECT_EQ(test::findings_of(m),
            (Findings{"MGF205@12:3", "MGF205@14:3", "MGF205@16:3", "part.mgf|MGF205@1:3",
                      "part.mgf|MGF205@3:3", "part.mgf|MGF205@5:3"}));
  EXPECT_EQ(m.diagnostics[m.main_file][2].message,
            "3 more MGF205 findings in this file are not listed, from here on (the first 2 are)");
  EXPECT_EQ(m.diagnostics[m.main_file][2].unlisted, 2u) << "the summary stands for three";
  EXPECT_EQ(m.diagnostics[m.main_file][1].unlisted, 0u);
  EXPECT_EQ(m.diagnostics[1][2].message,
            "1 more MGF205 finding in this file is not listed, from here on (the first 2 are)");
  // At the cap nothing is summed up; 0 keeps all.
  o.max_findings_per_rule = 3;
  const Model at_cap = scene.analyze(o);
  EXPECT_EQ(test::findings_of(at_cap).size(), 7u);
  EXPECT_EQ(at_cap.diagnostics[1].back().message, "vertex `p3` is defined but never used");
  o.max_findings_per_rule = 0;
  EXPECT_EQ(scene.findings(o).size(), 8u);
  EXPECT_EQ(scene.findings().size(), 8u) << "the default lists a thousand";
}

TEST(Names, UndefinedNamesPastTheCapAreSummedUp) {
  // A face file read without its vertex library: per file and rule, the first uses of undefined
  // names are listed, the rest counted in one summary at the first left out,
  // which says what such files usually lack. What an include's errors add up to is unchanged.
  const std::string text = "i part.mgf\nxf -t 1 0 0\ni part.mgf\nxf\nsph q 1\nf a b c\nf c b a\n";
  Scene scene(text);
  scene.add("part.mgf", "f x y z\nf z y x\nm m1\nm m2\n");
  Options o;
  o.max_findings_per_rule = 1;
  const Model m = scene.analyze(o);
  EXPECT_EQ(test::findings_of(m),
            (Findings{"MGF308@1:3", "MGF308@3:3", "MGF201@5:5", "MGF201@6:3", "part.mgf|MGF201@1:3",
                      "part.mgf|MGF201@1:5", "part.mgf|MGF203@3:3", "part.mgf|MGF203@4:3"}));
  const std::vector<Diagnostic>& main = m.diagnostics[m.main_file];
  EXPECT_EQ(main[3].message,
            "6 more MGF201 findings in this file are not listed, from here on (the first 1 is); a "
            "file that uses this many names it does not define is usually meant to be read after "
            "a library that defines them (mgflint --preload LIBRARY, or \"preload\" in "
            ".mgflint.json)");
  EXPECT_EQ(main[2].message, "vertex `q` is not defined");
  EXPECT_EQ(main[1].message,
            "1 more MGF308 finding in this file is not listed, from here on (the first 1 is)")
      << "every rule has the cap";
  EXPECT_TRUE(main[3].related.empty()) << "the uses of names only counted are not listed";
  EXPECT_TRUE(m.diagnostics[1][1].message.starts_with("5 more MGF201 findings"))
      << "each use once, however often the include is read";
  EXPECT_EQ(main[3].unlisted, 5u);
  EXPECT_EQ(m.diagnostics[1][1].unlisted, 4u);
  ASSERT_EQ(m.diagnostics[1][0].related.size(), 1u);
  EXPECT_EQ(m.diagnostics[1][0].related[0].message, model::kIncludedFromHere);
  EXPECT_TRUE(m.diagnostics[1][3].message.starts_with("1 more MGF203 finding in this file is"));
  // Without the cap: every use listed, and the same include errors.
  o.max_findings_per_rule = 0;
  const Model all = scene.analyze(o);
  EXPECT_EQ(test::findings_of(all).size(), 2u + 7 + 8);
  EXPECT_EQ(all.diagnostics[0][0].message, main[0].message);
  EXPECT_EQ(all.diagnostics[0][1].message, "included file `part.mgf` has 8 errors");
}

TEST(Caps, EveryRuleListsItsFirstFindingsPerFileAndCountsTheRest) {
  // A misspelt keyword on every line (MGF101), a syntax error per line (MGF102, in an include
  // read twice) and model warnings per definition (MGF207, MGF205): per file and rule, the first
  // two are listed and one finding at the first left out counts the rest. An include's summary
  // carries the include chain, its errors are counted once however often it is read, and the
  // include lines count what the summary stands for.
  Scene scene("vv a\nvv b\nvv c\nvv d\ni part.mgf\nm _a =\nm _b =\nm _c =\ni part.mgf\n");
  scene.add("part.mgf", "sph\nsph\nsph\nsph\nsph\nm _p =\nm _q =\nm _r =\n");
  Options o;
  o.max_findings_per_rule = 2;
  const Model m = scene.analyze(o);
  EXPECT_EQ(test::findings_of(m),
            (Findings{"MGF101@1:1", "MGF101@2:1", "MGF101@3:1", "MGF308@5:3", "MGF207@6:3",
                      "MGF207@7:3", "MGF207@8:3", "MGF308@9:3", "part.mgf|MGF102@1:1",
                      "part.mgf|MGF102@2:1", "part.mgf|MGF102@3:1", "part.mgf|MGF207@6:3",
                      "part.mgf|MGF205@6:3", "part.mgf|MGF207@7:3", "part.mgf|MGF205@7:3",
                      "part.mgf|MGF207@8:3", "part.mgf|MGF205@8:3"}));
  const std::vector<Diagnostic>& main = m.diagnostics[m.main_file];
  EXPECT_EQ(main[2].message,
            "2 more MGF101 findings in this file are not listed, from here on (the first 2 are)");
  EXPECT_EQ(main[2].unlisted, 1u);
  EXPECT_EQ(main[1].message, "unknown entity `vv`; did you mean `v`?");
  EXPECT_EQ(main[6].message,
            "1 more MGF207 finding in this file is not listed, from here on (the first 2 are)");
  EXPECT_EQ(main[6].unlisted, 0u);
  const std::vector<Diagnostic>& part = m.diagnostics[1];
  EXPECT_EQ(part[2].message,
            "3 more MGF102 findings in this file are not listed, from here on (the first 2 are)");
  EXPECT_EQ(part[2].unlisted, 2u) << "counted on the first read only";
  ASSERT_EQ(part[2].related.size(), 1u);
  EXPECT_EQ(part[2].related[0].message, "included from here");
  EXPECT_EQ(part[7].message,
            "1 more MGF207 finding in this file is not listed, from here on (the first 2 are)");
  EXPECT_EQ(m.error_count(1), 5u);
  EXPECT_EQ(main[3].message, "included file `part.mgf` has 5 errors");
  EXPECT_EQ(main[7].message, "included file `part.mgf` has 5 errors");
  // Reading the include again (instead of replaying what its first read found) counts the same.
  Options again = o;
  again.memoize_includes = false;
  const Model m2 = scene.analyze(again);
  EXPECT_EQ(test::findings_of(m2), test::findings_of(m));
  for (std::size_t i = 0; i < part.size(); ++i)
    EXPECT_EQ(m2.diagnostics[1][i].message, part[i].message);
  // Without the cap, every finding; the default lists a thousand.
  o.max_findings_per_rule = 0;
  EXPECT_EQ(scene.findings(o).size(), 4u + 2 + 3 + 5 + 3 + 3);
  EXPECT_EQ(scene.findings().size(), 4u + 2 + 3 + 5 + 3 + 3);
}

TEST(Caps, AFindingOnlyALaterReadOfAnIncludeMakesIsCounted) {
  // part.mgf's ring and torus use `a`, which has a normal on the first read and none on the
  // second: both findings come from the second read only. Under a cap of one, one is listed and
  // the summary counts the other; the second include line counts both errors.
  Scene scene("v a =\n\tp 0 0 0\n\tn 0 0 1\ni part.mgf\nv a =\n\tp 0 0 0\ni part.mgf\nsph a 1\n");
  scene.add("part.mgf", "ring a .1 .2\ntorus a .1 .2\n");
  for (const bool memoize : {true, false}) {
    SCOPED_TRACE(memoize);
    Options o;
    o.memoize_includes = memoize;
    o.max_findings_per_rule = 1;
    const Model m = scene.analyze(o);
    EXPECT_EQ(test::findings_of(m),
              (Findings{"MGF308@7:3", "part.mgf|MGF301@1:6", "part.mgf|MGF301@2:7"}));
    EXPECT_EQ(m.diagnostics[1][1].message,
              "1 more MGF301 finding in this file is not listed, from here on (the first 1 is)");
    EXPECT_EQ(m.diagnostics[0][0].message, "included file `part.mgf` has 2 errors");
  }
}

TEST(Names, RedefinedBeforeUse) {
  const std::string text =
      "v a =\n\tp 0 0 0\nv a =\n\tp 1 0 0\nv b =\n\tp 1 1 0\nv c =\n\tp 0 1 0\nf a b c\n";
  EXPECT_EQ(findings(text), (Findings{"MGF206@3:3"}));
  // rad2mgf-style recycled names, each version used before the next: clean.
  EXPECT_EQ(findings("v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\nf a b c\nv a =\n\tp 0 "
                     "0 1\nf a b c\n"),
            Findings{});
  // A new version made as a copy of the previous one uses it (REFERENCE.md §3.1).
  EXPECT_EQ(
      findings("c y =\n\tcxy .3 .3\nc y = y\nm p =\n\tc y\n\trd .5\nv a =\n\tp 0 0 0\nsph a 1\n"),
      Findings{});
}

TEST(Names, ReservedAndTemporaryNames) {
  EXPECT_EQ(findings("v _corner =\n\tp 0 0 0\nsph a 1\n"),
            (Findings{"MGF207@1:3", "MGF205@1:3", "MGF201@3:5"}));
  EXPECT_EQ(findings("m _x =\n"), (Findings{"MGF207@1:3"}));
  EXPECT_EQ(findings(kVertices + "v _sv2 =\n\tp 0 0 0\nsph _sv2 1\nf a b c\nring n0 0 1\n"),
            (Findings{"MGF510@10:3"}));
  EXPECT_EQ(findings(kVertices + "v _pv12 =\n\tp 0 0 0\nsph _pv12 1\nf a b c\nring n0 0 1\n"),
            (Findings{"MGF510@10:3"}));
  EXPECT_EQ(findings(kVertices + "v _pv0 =\n\tp 0 0 0\nsph _pv0 1\nf a b c\nring n0 0 1\n"),
            (Findings{"MGF207@10:3"}));  // _pv0 is not one of them
}

// ---- current contexts and values ----------------------------------------------------------------

TEST(Values, LaterChangesDoNotAffectEarlierUses) {
  // EXAMPLES.md §3: red re-selected and changed does not change paint's stored colour.
  Scene s("c red =\n\tcxy 0.64 0.33\nm paint =\n\tc red\n\trd 0.35\nc red\n\tcxy 0.3 0.6\n");
  const Model m = s.analyze();
  const auto paint = m.versions[m.symbols[m.find_symbol(NameKind::Material, "paint")].latest];
  EXPECT_EQ(m.materials[paint.value].rd_color->x, 0.64);
  const auto red = m.versions[m.symbols[m.find_symbol(NameKind::Color, "red")].latest];
  EXPECT_EQ(m.colors[red.value]->x, 0.3);
}

TEST(Values, UnnamedContextsResetToDefaults) {
  Scene s("m\n\trd 0.2\nm\nm x =\n");
  const Model m = s.analyze();
  EXPECT_EQ(m.materials[0].rd, 0) << "bare `m` resets the unnamed material";
}

TEST(Values, VertexValuesAreReadOnDemand) {
  Scene s("v a =\n\tp 1.5 \\\n\t  -2 \\\n\t  +.25e1\n\tn 0 0 2\n");
  const Model m = s.analyze();
  EXPECT_EQ(m.stats.numbers_parsed, 0u) << "no check needed the coordinates";
  const auto a = m.versions[m.symbols[m.find_symbol(NameKind::Vertex, "a")].latest];
  EXPECT_EQ(m.vertex_point(m.vertices[a.value]), (std::array<double, 3>{1.5, -2, 2.5}));
  EXPECT_EQ(m.vertex_normal(m.vertices[a.value]), (std::array<double, 3>{0, 0, 2}));
}

TEST(Values, PointAfterGeometry) {
  // EXAMPLES.md §13: `p` after `sph` without `v` edits whatever vertex is current.
  EXPECT_EQ(findings(kVertices + "sph n0 0.5\np 0 0 9\nf a b c\nv a\np 0 0 1\n"),
            (Findings{"MGF312@11:1"}));
}

// ---- colour -------------------------------------------------------------------------------------

TEST(Color, ChromaticityRange) {
  EXPECT_EQ(findings("c\ncxy 0.7 0.5\n"), (Findings{"MGF301@2:5"}));
  EXPECT_EQ(findings("c\ncxy -0.1 0.5\n"), (Findings{"MGF301@2:5"}));
  EXPECT_EQ(findings("c\ncxy 0 0\n"), (Findings{"MGF404@2:5"}));  // accepted by the reference
  EXPECT_EQ(findings("c\ncxy 0.4 0\n"), (Findings{"MGF404@2:5"}));
  EXPECT_EQ(findings("c\ncxy 0.6 0.4\n"), (Findings{"MGF404@2:5"}));
  EXPECT_EQ(findings("c\ncxy 0.3 0.3\n"), Findings{});
  // Each boundary says what it does to the colour.
  EXPECT_EQ(message("c\ncxy 0 0.38\n", "MGF404"),
            "chromaticity (0, 0.38) lies on the degenerate boundary x = 0: its X is zero; the "
            "specification requires x > 0, y > 0 and x + y < 1");
  EXPECT_NE(message("c\ncxy 0.4 0\n", "MGF404").find("y = 0: the colour has no luminance"),
            std::string::npos);
  EXPECT_NE(message("c\ncxy 0.6 0.4\n", "MGF404").find("x + y = 1: its Z is zero"),
            std::string::npos);
  // A subnormal y with which x / y overflows is the boundary y = 0 for every conversion; a tiny
  // y with which it does not is a colour (below the purple line, so outside the locus).
  EXPECT_EQ(findings("c\ncxy 0.5 1e-310\n"), (Findings{"MGF404@2:5", "MGF112@2:9"}));
  EXPECT_NE(message("c\ncxy 0.5 1e-310\n", "MGF404").find("y is subnormal"), std::string::npos);
  EXPECT_EQ(findings("c\ncxy 0.3 6e-309\n"), (Findings{"MGF404@2:5", "MGF112@2:9"}));
  // Just above the subnormals, X and Z per unit luminance are near 1e307: a mixture of such
  // colours must not overflow into a false "cancelled" error.
  EXPECT_EQ(findings("c a =\n\tcxy 0.3 3e-308\nc b =\n\tcmix 1 a 1 a 1 a 1 a 1 a 1 a 1 a\n"
                     "m x =\n\tc b\n\trd .5\nv o =\n\tp 0 0 0\nsph o 1\n"),
            (Findings{"MGF409@2:6", "MGF409@4:7"}));
  EXPECT_EQ(findings("c\ncxy 0.5 1e-300\n"), (Findings{"MGF409@2:5"}));
}

TEST(Color, Spectra) {
  EXPECT_EQ(findings("c\ncspec 780 380 1 1\n"), (Findings{"MGF301@2:7"}));
  EXPECT_EQ(findings("c\ncspec 800 900 1 1\n"), (Findings{"MGF301@2:7"}));
  EXPECT_EQ(findings("c\ncspec 380 780 0 0 0\n"), (Findings{"MGF301@2:15"}));
  EXPECT_EQ(findings("c\ncspec 300 900 1 1 1 1 1 1 1\n"), (Findings{"MGF405@2:7"}));
  EXPECT_EQ(findings("c\ncspec 400 700 1 -0.5 1 1\n"), (Findings{"MGF406@2:17"}));
  EXPECT_EQ(findings("c\ncspec 400 700 1 2 3 4\n"), Findings{});
  // Light only where the observer is zero (below 360 nm): no luminance, an error; a sample above
  // zero next to an interval that reaches 360 nm is light, however little.
  EXPECT_EQ(findings("c\ncspec 200 800 1 0 0 0 0 0 0\n"), (Findings{"MGF301@2:15"}));
  EXPECT_EQ(findings("c\ncspec 260 780 1 0 0 0 0 0 0\n"), (Findings{"MGF301@2:15"}));  // to 347
  EXPECT_EQ(findings("c\ncspec 290 780 1 0 0 0 0 0 0\n"), (Findings{"MGF511@2:1", "MGF405@2:7"}));
  EXPECT_EQ(findings("c\ncspec 200 800 0 1e-300 0 0 0 0 0\n"),
            (Findings{"MGF511@2:1", "MGF405@2:7"}));
  // Samples too small beside the peak to survive its scaling are zero.
  EXPECT_EQ(findings("c\ncspec 200 800 1e300 0 0 0 0 4e-320 0\n").front(), "MGF301@2:15");
}

TEST(Color, SpectraTheReferenceRejects) {
  // EXAMPLES.md §5: accepted here, but the reference's quirks reject or distort them.
  EXPECT_EQ(findings("c\ncspec 380 780 0.1 0.1\n"), (Findings{"MGF511@2:1"}));
  EXPECT_EQ(findings("c\ncspec 380 780 0.2 0.2\n"), Findings{});
  EXPECT_EQ(findings("c\ncspec 500 540 1 2 3 4 5 6 7 8 9\n"), (Findings{"MGF511@2:1"}));
  // Its four bins, counted from 380 nm, end at 420 nm: no sample falls into them, so the
  // reference rejects it (REFERENCE.md §5.4 step 3). Starting one bin past 380 nm, the samples
  // land in bins and are shifted instead.
  EXPECT_EQ(message("c\ncspec 500 540 1 2 3 4 5 6 7 8 9\n", "MGF511"),
            "Radiance's parser rejects this spectrum: it puts samples finer than 10 nm into 4 "
            "10-nm bins counted from 380 nm instead of from 500 nm, and no sample falls into any "
            "of them, so the spectrum is all zero to it");
  EXPECT_EQ(message("c\ncspec 390 430 1 2 3 4 5 6 7 8 9\n", "MGF511"),
            "samples finer than 10 nm that do not start at 380 nm: Radiance's parser bins them "
            "from 380 nm and so shifts or loses them");
  // Shifted into the bins from 380 nm, the samples still meet the luminance test: at 400 nm,
  // nine values of .001 land in the bins of 400 and 410 nm, where y-bar is tiny (found by review).
  EXPECT_NE(message("c\ncspec 400 440 .001 .001 .001 .001 .001 .001 .001 .001 .001\n", "MGF511")
                .find("its luminance test"),
            std::string::npos);
  // The first sample at bin 3.5, the last bin's limit (415 nm against 4 bins): rejected; just
  // below it, kept in the last bin.
  EXPECT_NE(message("c\ncspec 415 455 1 2 3 4 5 6 7 8 9\n", "MGF511").find("rejects"),
            std::string::npos);
  EXPECT_EQ(message("c\ncspec 414 454 1 2 3 4 5 6 7 8 9\n", "MGF511").find("rejects"),
            std::string::npos);
  // A range whose step overflows (the reference's too): said so, not "whole inf-nm steps".
  EXPECT_EQ(message("c\ncspec -1e308 1e308 1 1\n", "MGF511"),
            "Radiance's parser rejects this spectrum: its sample step, (1e308 - -1e308) / 1, "
            "overflows the double range, so clipping to 380..780 nm leaves no sample");
  EXPECT_EQ(findings("c\ncspec 500 540 1 3 5 7 9\n"), Findings{});
  // From 380 nm in 5-nm steps: four bins, and the sample at 420 nm read from a fifth, never set
  // (REFERENCE.md §5.4 step 3); under 10 nm of such data fills no bin, one bin has no luminance.
  EXPECT_EQ(findings("c\ncspec 380 420 1 2 3 4 5 6 7 8 9\n"), (Findings{"MGF511@2:1"}));
  EXPECT_EQ(findings("c\ncspec 380 420 1 3 5 7 9\n"), Findings{});
  EXPECT_EQ(findings("c\ncspec 380 385 1 1\n"), (Findings{"MGF511@2:1"}));
  EXPECT_EQ(findings("c\ncspec 380 395 1 1 1 1\n"), (Findings{"MGF511@2:1"}));
  EXPECT_EQ(findings("c\ncspec 380 399 0 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1\n"),
            (Findings{"MGF511@2:1"}));  // 1-nm steps: one bin, ȳ(380) = 0
  EXPECT_EQ(findings("c\ncspec 380 390 1 0\n"), (Findings{"MGF511@2:1"}));  // y-bar(380) = 0
  EXPECT_EQ(findings("c\ncspec 380 390 0 1\n"), Findings{});
}

TEST(Color, Temperature) {
  EXPECT_EQ(findings("c\ncct 800\n"), (Findings{"MGF301@2:5"}));
  EXPECT_EQ(findings("c\ncct 0\n"), (Findings{"MGF301@2:5"}));
  EXPECT_EQ(findings("c\ncct -3000\n"), (Findings{"MGF301@2:5"}));
  EXPECT_EQ(findings("c\ncct 2856\n"), Findings{});
}

TEST(Color, Mixtures) {
  const std::string defs = "c r =\n\tcxy .64 .33\nc g =\n\tcxy .29 .6\n";
  EXPECT_EQ(findings(defs + "c w =\n\tcmix 1 r 1 g\n"), Findings{});
  EXPECT_EQ(findings(defs + "c w =\n\tcmix 1 r 1 nosuch\n"), (Findings{"MGF202@6:13"}));
  EXPECT_EQ(findings(defs + "c w =\n\tcmix 1 r -1 g\n"), (Findings{"MGF301@6:7", "MGF403@6:11"}));
  EXPECT_EQ(findings(defs + "c w =\n\tcmix 1 r 0 g\n"), (Findings{"MGF403@6:11"}));
  // Every weight that is not positive is reported, not only the first.
  EXPECT_EQ(findings(defs + "c w =\n\tcmix 0 r -1 g 3 r\n"),
            (Findings{"MGF403@6:7", "MGF403@6:11"}));
  // EXAMPLES.md §14: the current colour as a later operand of its own mixture.
  EXPECT_EQ(findings(defs + "c g\n\tcmix 1 r 1 g\n"), (Findings{"MGF512@6:13"}));
  EXPECT_EQ(findings(defs + "c r\n\tcmix 1 r 1 g\n"),
            Findings{});  // as the first operand: harmless
  // Weights that nearly cancel: the colour mixed exactly, and a warning that Radiance's plain
  // doubles may lose it; where its sum in order is 0, Radiance rejects the mixture, and the
  // message says the weights do add up (found by review).
  const std::string near = defs + "c w =\n\tcmix 1e15 r 1 g -1e15 r\n";
  EXPECT_EQ(findings(near), (Findings{"MGF403@6:7", "MGF403@6:18"}));
  bool said = false;
  for (const auto& list : Scene(near).analyze().diagnostics)
    for (const Diagnostic& d : list)
      said |= d.message.find("nearly cancel") != std::string::npos &&
              d.message.find("(0.2900, 0.6000) when mixed exactly") != std::string::npos;
  EXPECT_TRUE(said);
  const std::string zero = defs + "c w =\n\tcmix 1e16 r 1 g -1e16 r\n";
  EXPECT_EQ(findings(zero), (Findings{"MGF301@6:7", "MGF403@6:18"}));
  EXPECT_NE(Scene(zero).message("MGF301").find("add up to 1, but Radiance's parser adds them"),
            std::string::npos);
  // Otherwise the message gives what the weights add up to, not what doubles made of it.
  EXPECT_NE(Scene(defs + "c w =\n\tcmix 1e16 r 1 g -1e16 r -1 g\n")
                .message("MGF301")
                .find("add up to 0;"),
            std::string::npos);
  // A spectrum whose negative samples leave no chromaticity says so, not "mixture".
  EXPECT_NE(Scene("c s =\n\tcspec 380 780 1 -1 1 -1 1 -1\n").message("MGF301").find("spectrum's"),
            std::string::npos);
}

TEST(Color, MixtureRecordsOperandsAsTheyWere) {
  Scene s("c r =\n\tcxy .64 .33\nc g =\n\tcxy .29 .6\nc w =\n\tcmix 2 r 1 g\nc r\n\tcxy .1 .1\n");
  const Model m = s.analyze();
  const auto w = m.versions[m.symbols[m.find_symbol(NameKind::Color, "w")].latest];
  const Color& mix = m.colors[w.value];
  ASSERT_EQ(mix->form, ColorDef::Form::Mixture);
  ASSERT_EQ(mix->parts.size(), 2u);
  EXPECT_EQ(mix->parts[0].weight, 2);
  EXPECT_EQ(mix->parts[0].color->x, .64);
}

// ---- material -----------------------------------------------------------------------------------

TEST(Material, Ranges) {
  EXPECT_EQ(findings("m x =\nrd 1.2\n"), (Findings{"MGF301@2:4"}));
  EXPECT_EQ(findings("m x =\ntd -0.1\n"), (Findings{"MGF301@2:4"}));
  EXPECT_EQ(findings("m x =\ned -1\n"), (Findings{"MGF301@2:4"}));
  EXPECT_EQ(findings("m x =\nrs .5 -1\n"), (Findings{"MGF301@2:7"}));
  EXPECT_EQ(findings("m x =\nts 1.5 0\n"), (Findings{"MGF301@2:4"}));
  EXPECT_EQ(findings("m x =\nsides 3\n"), (Findings{"MGF301@2:7"}));
  EXPECT_EQ(findings("m x =\nir 0 0\n"), (Findings{"MGF301@2:4"}));
  EXPECT_EQ(findings("m x =\nrs .04 .3\n"), (Findings{"MGF407@2:8"}));
  EXPECT_EQ(findings("m x =\nsides 1\nrd .9\ned 5000\nir 1.5 0\n"), Findings{});
}

TEST(Material, EnergySumReportedWhereItCrossesOne) {
  // EXAMPLES.md §6: rd .6 + rs .5 = 1.1, reported at the rs line (mgf2rad: at the face).
  EXPECT_EQ(findings("m x =\n\trd .6\n\trs .5 0\n"), (Findings{"MGF401@3:5"}));
  EXPECT_EQ(findings("m x =\n\trd .5\n\trs .5 0\n"), (Findings{"MGF402@3:5"}));
  EXPECT_EQ(findings("m x =\n\trd .5\n\trs .45 0\n"), Findings{});
  // Once over, further changes that stay over are not reported again.
  EXPECT_EQ(findings("m x =\n\trd .6\n\trs .5 0\n\ttd .1\n"), (Findings{"MGF401@3:5"}));
  // mgf2rad exempts emitters, which it takes to be materials with ed above 0.1.
  EXPECT_NE(message("m x =\n\ted 100\n\trd .6\n\trs .5 0\n", "MGF401").find("emitters"),
            std::string::npos);
  EXPECT_NE(message("m x =\n\ted .11\n\trd .6\n\trs .5 0\n", "MGF401").find("emitters"),
            std::string::npos);
  for (const char* ed : {".1", ".05"})
    EXPECT_EQ(message(std::string("m x =\n\ted ") + ed + "\n\trd .6\n\trs .5 0\n", "MGF401")
                  .find("emitters"),
              std::string::npos)
        << ed;
}

// A field that reads the current colour and is rejected mentions it: one typo, one finding (not
// also "colour never used").
TEST(Material, ARejectedFieldMentionsTheCurrentColour) {
  // (Also fields the syntax layer rejects: found by review.)
  for (const char* field :
       {"rd 1.5", "td -1", "ed -1", "rs 1.5 0", "ts .5 -1", "rd x", "rd 0.5 1", "rs 0.5", "ed"}) {
    const std::string text = std::string("c red =\n\tcxy .6 .3\nm paint =\n\t") + field +
                             "\nv a =\n\tp 0 0 0\nsph a 1\n";
    const Findings got = findings(text);
    ASSERT_EQ(got.size(), 1u) << field;
    // The field's own error: its value (MGF301), or its words (MGF102, MGF103).
    EXPECT_TRUE(got[0].starts_with("MGF301") || got[0].starts_with("MGF102") ||
                got[0].starts_with("MGF103"))
        << field << ": " << got[0];
  }
  // A colour that nothing reads is still unused.
  EXPECT_EQ(findings("c red =\n\tcxy .6 .3\nm paint =\n\tsides 3\nv a =\n\tp 0 0 0\nsph a 1\n"),
            (Findings{"MGF205@1:3", "MGF301@4:8"}));
}

TEST(Material, FieldsCopyTheCurrentColourAtThatMoment) {
  Scene s("c blue =\n\tcxy .15 .06\nm x =\n\tc blue\n\trd .2\n\tc\n\trs .04 0\n");
  const Model m = s.analyze();
  const auto x = m.versions[m.symbols[m.find_symbol(NameKind::Material, "x")].latest];
  EXPECT_EQ(m.materials[x.value].rd_color->x, .15);
  EXPECT_EQ(m.materials[x.value].rs_color->form, ColorDef::Form::Default);
}

// ---- geometry -----------------------------------------------------------------------------------

TEST(Geometry, RadiiAndAxes) {
  EXPECT_EQ(findings(kVertices + "sph a 0\nf a b c\nring n0 0 1\n"), (Findings{"MGF301@10:7"}));
  EXPECT_EQ(findings(kVertices + "sph a 5e-7\nf a b c\nring n0 0 1\n"), (Findings{"MGF509@10:7"}));
  EXPECT_EQ(findings(kVertices + "cyl a 0 b\nf a b c\nring n0 0 1\n"), (Findings{"MGF301@10:7"}));
  EXPECT_EQ(findings(kVertices + "cyl a 1 a\nf a b c\nring n0 0 1\n"), (Findings{"MGF301@10:5"}));
  EXPECT_EQ(findings(kVertices + "cone a 0.5 b -0.5\nf a b c\nring n0 0 1\n"),
            (Findings{"MGF301@10:8"}));
  EXPECT_EQ(findings(kVertices + "cone a 0 b 0\nf a b c\nring n0 0 1\n"),
            (Findings{"MGF301@10:8"}));
  EXPECT_EQ(findings(kVertices + "cone a 0 b 0.5\nf a b c\nring n0 0 1\n"), Findings{});
  // Radii that Radiance rounds to 0 (at most 1e-6): a tiny cone radius is a warning; when no
  // radius is left, the warning says the surface is rejected (valid MGF: portability).
  EXPECT_EQ(findings(kVertices + "cone a 1 b 1e-7\nf a b c\nring n0 0 1\n"),
            (Findings{"MGF509@10:12"}));
  for (const char* radii : {"1e-7 b 1e-7", "0 b 1e-7"}) {
    const std::string text = kVertices + "cone a " + radii + "\nf a b c\nring n0 0 1\n";
    EXPECT_EQ(findings(text), (Findings{"MGF509@10:8"})) << radii;
    EXPECT_NE(Scene(text).message("MGF509").find("rejects the cone"), std::string::npos);
  }
  EXPECT_NE(Scene(kVertices + "cyl a 1e-7 b\nf a b c\nring n0 0 1\n")
                .message("MGF509")
                .find("rejects the cylinder"),
            std::string::npos);
}

// Radiance's parser rounds radii of at most 1e-6 to 0 before it tests them (REFERENCE.md §2.3,
// §7.7, §7.8): pairs that pass only so are MGF509 warnings, not MGF301 errors (found by review).
TEST(Geometry, RadiiAreTestedAsRadianceRoundsThem) {
  const std::string v = "v c =\n\tp 0 0 0\n\tn 0 0 1\n";
  for (const char* e :
       {"ring c -1e-7 1", "ring c 5e-7 4e-7", "torus c -1e-7 2", "torus c 1e-7 -2"}) {
    const std::string text = v + e + "\n";
    EXPECT_EQ(findings(text), (Findings{"MGF509@4:" + std::to_string(e[0] == 'r' ? 8 : 9)})) << e;
    EXPECT_NE(Scene(text).message("MGF509").find("accepts them only because"), std::string::npos);
  }
  // Still impossible after the rounding.
  for (const char* e : {"ring c -2e-6 1", "torus c -2e-6 2", "torus c 1e-7 0"})
    EXPECT_EQ(findings(v + e + "\n")[0].substr(0, 6), "MGF301") << e;
  // A cone whose tiny radius has the other's opposite sign is an apex cone there.
  const std::string w = v + "v t =\n\tp 0 0 1\n";
  EXPECT_EQ(findings(w + "cone c 1e-7 t -1\n"), (Findings{"MGF509@6:8"}));
  EXPECT_NE(Scene(w + "cone c 1e-7 t -1\n").message("MGF509").find("one sign"), std::string::npos);
  EXPECT_EQ(findings(w + "cone c 2e-6 t -1\n"), (Findings{"MGF301@6:8"}));
  // Both tiny and of opposite signs: illegal in MGF, and both are 0 there (found by review).
  for (const char* radii : {"1e-7 t -1e-7", "-1e-6 t 1e-6"})
    EXPECT_EQ(findings(w + "cone c " + radii + "\n"), (Findings{"MGF301@6:8"})) << radii;
  EXPECT_EQ(findings(w + "cone c 1e-7 t 1\n"), (Findings{"MGF509@6:8"}));
  EXPECT_EQ(Scene(w + "cone c 1e-7 t 1\n").message("MGF509").find("one sign"), std::string::npos);
}

// Radiance's torus converter makes cones whose radii it rounds like any cone's: one with both
// at 0 rejects the torus (REFERENCE.md §8.4; found by review).
TEST(Geometry, ToriTheConverterRejects) {
  const std::string v = "v c =\n\tp 0 0 0\n\tn 0 0 1\n";
  for (const char* radii :
       {"0 5e-7", "-1e-7 5e-7", "1e-7 1e-7", "5e-7 4e-7", "0 4e-5", "0 -4e-5"}) {
    const std::string text = v + "torus c " + radii + "\n";
    EXPECT_EQ(findings(text), (Findings{"MGF509@4:9"})) << radii;
    EXPECT_NE(Scene(text).message("MGF509").find("rejects the torus"), std::string::npos) << radii;
  }
  // A horn torus a little larger, and ordinary ones, keep their radii.
  for (const char* radii : {"0 4.2e-5", "1e-3 2e-3", "1 2", "-1 -2"})
    EXPECT_EQ(findings(v + "torus c " + radii + "\n"), Findings{}) << radii;
}

TEST(Geometry, ConeEndsWhoseSquaredDistanceUnderflowsAreOnePoint) {
  // REFERENCE.md §2.3 and §11: EILL when the squared distance underflows to 0 (found by review).
  const std::string v = "v a =\n\tp 0 0 0\nv b =\n\tp 1e-163 0 0\n";
  EXPECT_EQ(findings(v + "cyl a 1 b\n"), (Findings{"MGF301@5:5"}));
  EXPECT_EQ(findings(v + "cone a 1 b 2\n"), (Findings{"MGF301@5:6"}));
  EXPECT_NE(Scene(v + "cyl a 1 b\n").message("MGF301").find("underflows"), std::string::npos);
  // 1e-161 squared is subnormal, not 0: accepted there (what is left of it for the geometry
  // checks is theirs to say).
  for (const std::string& f : findings("v a =\n\tp 0 0 0\nv b =\n\tp 1e-161 0 0\ncyl a 1 b\n"))
    EXPECT_FALSE(f.starts_with("MGF301")) << f;
}

TEST(Geometry, SpheresTheConverterRejects) {
  // EXAMPLES.md §11: `sph c 3e-6` is MG_EILL via the converter; its polar cones' radii
  // r·sin 18° round to 0 up to about 3.24e-6 (REFERENCE.md §11).
  const std::string v = "v c =\n\tp 0 0 0\n";
  for (const char* r : {"3e-6", "1.1e-6", "-3.2e-6", "5e-7"}) {
    EXPECT_EQ(findings(v + "sph c " + r + "\n"), (Findings{"MGF509@3:7"})) << r;
    EXPECT_NE(Scene(v + "sph c " + r + "\n").message("MGF509").find("rejects the sphere"),
              std::string::npos);
  }
  for (const char* r : {"3.3e-6", "1e-5", "1"})
    EXPECT_EQ(findings(v + "sph c " + r + "\n"), Findings{}) << r;
}

TEST(Geometry, ANormalRadianceCannotUseIsNoNormal) {
  // REFERENCE.md §11: the squared length underflows (1e-200) or overflows (1e200) there.
  for (const char* n : {"1e-200 0 0", "1e200 0 0", "0 1e160 1e160"}) {
    const std::string text = std::string("v c =\n\tp 0 0 0\n\tn ") + n + "\nring c 0 1\n";
    EXPECT_EQ(findings(text), (Findings{"MGF301@4:6"})) << n;
    EXPECT_NE(Scene(text).message("MGF301").find("that Radiance's parser can use"),
              std::string::npos);
  }
  EXPECT_EQ(findings("v c =\n\tp 0 0 0\n\tn 1e100 0 0\nring c 0 1\n"), Findings{});
  // Short, but its square does not underflow: normalised to a unit vector (found by review).
  for (const char* n : {"0 0 1e-7", "1e-100 0 0", "1e-160 0 0"})
    for (const char* e : {"ring c 0 1", "torus c 1 2"})
      EXPECT_EQ(findings(std::string("v c =\n\tp 0 0 0\n\tn ") + n + "\n" + e + "\n"), Findings{})
          << n << " " << e;
}

TEST(Geometry, RingsAndToriNeedANormal) {
  EXPECT_EQ(findings(kVertices + "ring a 0 1\nf a b c\nring n0 0 1\n"), (Findings{"MGF301@10:6"}));
  EXPECT_EQ(findings(kVertices + "ring n0 0.5 0.2\nf a b c\n"), (Findings{"MGF301@10:9"}));
  EXPECT_EQ(findings(kVertices + "ring n0 -1 1\nf a b c\n"), (Findings{"MGF301@10:9"}));
  // REFERENCE.md §7.8: torus sign rules.
  for (const char* ok : {"1 2", "-1 -2", "0 2", "0 -2"})
    EXPECT_EQ(findings(kVertices + "torus n0 " + ok + "\nf a b c\n"), Findings{}) << ok;
  for (const char* bad : {"0 0", "2 1", "1 -2", "-1 2"})
    EXPECT_EQ(findings(kVertices + "torus n0 " + bad + "\nf a b c\n"), (Findings{"MGF301@10:10"}))
        << bad;
}

TEST(Geometry, Prisms) {
  EXPECT_EQ(findings(kVertices + "prism a b c 0\nring n0 0 1\n"), (Findings{"MGF301@10:13"}));
  EXPECT_EQ(findings(kVertices + "prism a b c 1e-7\nring n0 0 1\n"), (Findings{"MGF509@10:13"}));
  EXPECT_EQ(findings(kVertices + "prism a b c 1\nring n0 0 1\n"), Findings{});
}

TEST(Geometry, RepeatedVertices) {
  EXPECT_EQ(findings(kVertices + "f a b b c\nring n0 0 1\n"), (Findings{"MGF313@10:7"}));
  EXPECT_EQ(findings(kVertices + "f a b c a\nring n0 0 1\n"), (Findings{"MGF313@10:9"}));
  // Seams for holes repeat vertices, but never consecutively: fine for MGF313 (n0 is off the
  // plane of a, b, c, which MGF316 reports).
  EXPECT_EQ(findings(kVertices + "f a b c n0 a c\nring n0 0 1\n"), (Findings{"MGF316@10:1"}));
  EXPECT_EQ(findings(kVertices + "fh a b c - n0 a a\nring n0 0 1\n"), (Findings{"MGF313@10:17"}));
}

TEST(Geometry, GeometryUsesTheCurrentMaterial) {
  EXPECT_EQ(findings(kVertices + "m paint =\n\trd .5\nf a b c\nring n0 0 1\n"), Findings{});
}

// ---- objects and transforms ---------------------------------------------------------------------

TEST(Scopes, UnmatchedAndUnclosed) {
  EXPECT_EQ(findings("xf -t 1 0 0\nxf\nxf\n"), (Findings{"MGF302@3:1"}));  // EXAMPLES.md §7
  EXPECT_EQ(findings("o\n"), (Findings{"MGF302@1:1"}));
  EXPECT_EQ(findings("o table\nxf -t 1 0 0\n"), (Findings{"MGF303@1:3", "MGF303@2:1"}));
}

TEST(Scopes, Overlap) {
  // EXAMPLES.md §15's object/array overlap.
  EXPECT_EQ(findings(kVertices + "xf -a 2 -t 0 0 1\no panel\n\tf a b c\nxf\no\nring n0 0 1\n"),
            (Findings{"MGF304@13:1"}));
  EXPECT_EQ(findings(kVertices + "o p\nxf -t 1 0 0\no\nxf\nf a b c\nring n0 0 1\n"),
            (Findings{"MGF304@12:1"}));
}

TEST(Scopes, OverlapLeavesTheRightTransformsInForce) {
  // A transform closed under an object that it encloses no longer counts for what follows in
  // that object; one that an object closed under it still does. The spheres are made 2 + 1 + 1
  // and 6 + 2 + 1 times.
  Scene closed_under(kVertices + "xf -a 2\no p\nsph a 1\nxf\nsph a 1\no\nsph a 1\n");
  const Model a = closed_under.analyze();
  EXPECT_EQ(test::findings_of(a),
            (Findings{"MGF205@3:3", "MGF205@5:3", "MGF205@7:3", "MGF304@13:1"}));
  EXPECT_EQ(a.stats.surface_instances, 4u);
  Scene object_under(kVertices + "xf -a 2\no p\nxf -a 3\no\nsph a 1\nxf\nsph a 1\nxf\nsph a 1\n");
  const Model b = object_under.analyze();
  EXPECT_EQ(b.stats.surface_instances, 9u);
  // ... and the sphere after the overlap is checked in the world of the transform still open.
  EXPECT_EQ(findings("v a =\n\tp 1e300 0 0\nxf -s 1e10\no p\nxf -t 0 0 0\no\nsph a 1\nxf\nxf\n"),
            (Findings{"MGF304@6:1", "MGF314@7:1"}));
}

TEST(Scopes, MalformedOpenersStillOpen) {
  // One bad word in `xf` or `o` does not make the matching close unmatched.
  EXPECT_EQ(findings("xf -t 1 0\nxf\no 1x\no\n"), (Findings{"MGF105@1:4", "MGF104@3:3"}));
}

TEST(Scopes, ObjectTree) {
  Scene s("o room\n\to table\n\t\to leg\n\t\to\n\to\n\to chair\n\to\no\n");
  const Model m = s.analyze();
  ASSERT_EQ(m.objects.size(), 4u);
  EXPECT_EQ(m.objects[0].name, "room");
  EXPECT_EQ(m.objects[0].children, (std::vector<std::uint32_t>{1, 3}));
  EXPECT_EQ(m.objects[2].parent, 1u);
  EXPECT_EQ(m.objects[2].closed.line, 3u);
}

TEST(Transforms, TheSurfaceInstanceCountStopsAtItsMaximum) {
  // 2^64 instances of each sphere: the sum stays at the maximum (a lower bound), and neither
  // wraps past it nor comes back down with what follows, whether an include is read again or
  // its summary replayed.
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
  const std::string arrays = "xf -a 65536 -a 65536 -a 65536 -a 65536\n";
  Scene two(kVertices + arrays + "sph a 1\nsph a 1\nxf\nsph a 1\n");
  EXPECT_EQ(two.analyze().stats.surface_instances, kMax);
  Scene under(kVertices + "xf -a 2147483647 -a 2147483647 -a 4\nsph a 1\nsph a 1\nsph a 1\nxf\n");
  EXPECT_EQ(under.analyze().stats.surface_instances, kMax);
  Scene included(kVertices + "i big.mgf\ni big.mgf\nsph a 1\n");
  included.add("big.mgf", "v a =\n\tp 0 0 0\n" + arrays + "sph a 1\nsph a 1\nxf\n");
  Options no_replay;
  no_replay.memoize_includes = false;
  EXPECT_EQ(included.analyze().stats.surface_instances, kMax);
  EXPECT_EQ(included.analyze(no_replay).stats.surface_instances, kMax);
}

TEST(Transforms, InstanceCountsInClosedForm) {
  // `-i 2000000000` and nested 30000 x 30000 arrays cost nothing here but get a warning.
  Scene big(kVertices +
            "xf -i 2000000000 -rz 1\nxf\nxf -a 30000 -t 1 0 0 -a 30000 -t 0 1 0\n\tf a b "
            "c\nxf\nring n0 0 1\n");
  const Model m = big.analyze();
  EXPECT_EQ(test::findings_of(m), (Findings{"MGF310@10:4", "MGF310@12:1"}));
  EXPECT_NE(m.diagnostics[m.main_file][1].message.find("900,000,000 instances (30,000 x 30,000)"),
            std::string::npos)
      << m.diagnostics[m.main_file][1].message;
  EXPECT_EQ(m.stats.surface_instances, 900'000'001u);  // the face inside, plus the ring
  ASSERT_EQ(m.transforms.size(), 2u);
  EXPECT_EQ(m.transforms[1].instances, 900'000'000u);
  EXPECT_EQ(m.transforms[1].array_dims, 2u);
}

TEST(Transforms, NestedArraysMultiply) {
  Scene s(kVertices +
          "xf -a 1000 -t 1 0 0\n\txf -a 2000 -t 0 1 0\n\t\tf a b c\n\txf\nxf\nring n0 0 1\n");
  const Model m = s.analyze();
  EXPECT_EQ(test::findings_of(m), (Findings{"MGF310@11:2"}));
  EXPECT_NE(m.diagnostics[m.main_file][0].message.find("inside 1,000 enclosing instances"),
            std::string::npos);
}

TEST(Transforms, LaterInstancesUseWhatTheBodyRedefines) {
  // Radiance's parser reads an array's body once per instance, each starting with the names as
  // the last left them: a body that uses `d` and then redefines it uses its own `d` from the
  // second instance on, so that `d` is used, and redefining it after the array discards nothing
  // unused (REFERENCE.md §4.6).
  const std::string d = kVertices + "v d =\n\tp 1 1 0\n";  // d on line 10
  const std::string body = "f a b d c\nv d =\n\tp 2 2 0\n";
  EXPECT_EQ(findings(d + "xf -a 3 -t 1 0 0\n" + body + "xf\nring n0 0 1\n"), Findings{});
  EXPECT_EQ(findings(d + "xf -a 3 -t 1 0 0\n" + body +
                     "xf\nv d =\n\tp 3 3 0\nf a b d c\n"
                     "ring n0 0 1\n"),
            Findings{});
  // The same body read once (no array, one instance, or an array never closed, whose next
  // instance Radiance's parser never reads) leaves its `d` unused.
  for (const std::string open : {"xf -t 1 0 0\n", "xf -a 1 -t 1 0 0\n", "xf -i 3 -t 1 0 0\n"})
    EXPECT_EQ(findings(d + open + body + "xf\nring n0 0 1\n"), (Findings{"MGF205@14:3"})) << open;
  EXPECT_EQ(findings(d + "xf -a 3 -t 1 0 0\n" + body + "ring n0 0 1\n"),
            (Findings{"MGF303@12:1", "MGF205@14:3"}));
  // Used only before the array, or only after the body redefined it: the body's `d` of one
  // instance is not what the next one uses.
  EXPECT_EQ(findings(d + "f a b d c\nxf -a 3 -t 1 0 0\nv d =\n\tp 2 2 0\nxf\nring n0 0 1\n"),
            (Findings{"MGF205@14:3"}));
  EXPECT_EQ(findings(d + "xf -a 2\nv d =\n\tp 2 2 0\nf a b d c\nv d =\n\tp 3 3 0\nxf\n"
                         "ring n0 0 1\n"),
            (Findings{"MGF206@13:3", "MGF205@16:3"}));
  // Nested: the outer array's next instance reads the inner body again after the outer body's
  // `d`; the inner array's own next instance reads it before (so the inner body's `d` is used,
  // and the outer's, defined after the inner array, is used by the inner body of the next one).
  EXPECT_EQ(findings(d + "xf -a 2\n\txf -a 2\n\t\tf a b d c\n\t\tv d =\n\t\t\tp 2 2 0\n\txf\n"
                         "\tv d =\n\t\tp 3 3 0\nxf\nring n0 0 1\n"),
            Findings{});
  // ... while a `d` the inner body uses only after defining it is not the outer's.
  EXPECT_EQ(findings(d + "xf -a 2\n\txf -a 2\n\t\tv d =\n\t\t\tp 2 2 0\n\t\tf a b d c\n\txf\n"
                         "\tv d =\n\t\tp 3 3 0\nxf\nring n0 0 1\n"),
            (Findings{"MGF206@14:5", "MGF205@18:4"}));
  // A name undefined in the first instance is what the body defines in the next: one error,
  // no cascade.
  EXPECT_EQ(findings(kVertices + "xf -a 2\nf a b e c\nv e =\n\tp 2 2 0\nxf\nring n0 0 1\n"),
            (Findings{"MGF201@11:7"}));
  // An include read as an array is read again for every instance too.
  Scene included(d + "i body.mgf -a 2 -t 1 0 0\nring n0 0 1\n");
  included.add("body.mgf", body);
  EXPECT_EQ(included.findings(), Findings{});
  Scene once(d + "i body.mgf -t 1 0 0\nring n0 0 1\n");
  once.add("body.mgf", body);
  EXPECT_EQ(once.findings(), (Findings{"body.mgf|MGF205@2:3"}));
}

TEST(Transforms, LaterInstancesThroughIncludesCurrentContextsAndRadiancesCounts) {
  const std::string abc = "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\n";  // 1-6
  // An include replayed from its summary in a body: the names it read count as used (a summary
  // keeps which were read, not which were used): the second array's `a` is used. (Replayed, not
  // read again: a diamond of includes in a body would be read 2^depth times.)
  Scene replayed(abc +
                 "sph b .1\nxf -a 2 -t 0 0 1\ni use.mgf\nxf\nxf -a 2 -t 0 0 1\ni use.mgf\n"
                 "v a =\n\tp 0 0 2\nxf\n");
  replayed.add("use.mgf", "f a b c\n");
  EXPECT_EQ(replayed.findings(), Findings{});
  EXPECT_EQ(replayed.analyze().stats.includes_replayed, 1u);
  // A version an include makes is carried for the reading in the body, not for a later one.
  Scene again(abc +
              "xf -a 2 -t 0 0 1\nf a b c\ni def.mgf\nxf\ni def.mgf\nv a =\n\tp 0 0 3\n"
              "f a b c\n");
  again.add("def.mgf", "v a =\n\tp 0 0 9\n");
  EXPECT_EQ(again.findings(), (Findings{"MGF206@12:3"}));
  // A replayed include leaves its versions carried as reading it would: here not (its `a` of
  // the second reading is never used, whatever the array before made of the first).
  Scene stale(
      "v v =\np 0 0 0\nm z =\nrd .1\nsph v 1\ni inc.mgf\nm z\nxf -a 2 -t 1 0 0\nsph v 1\n"
      "m a\nxf\ni inc.mgf\nm a =\nrd .2\nsph v 1\n");
  stale.add("inc.mgf", "m a =\nrd .3\n");
  const Model stale_model = stale.analyze();
  EXPECT_EQ(test::findings_of(stale_model), (Findings{"MGF206@13:3"}));
  EXPECT_EQ(stale_model.stats.includes_replayed, 1u);
  // A select no surface uses while it is current is not a use, in any instance.
  EXPECT_EQ(findings("v v =\np 0 0 0\nm x =\nrd .5\nm a =\nrd .5\nsph v 1\nxf -a 2 -t 1 0 0\n"
                     "m a\nm x\nsph v 1\nm a =\nrd .3\nxf\nm a =\nrd .2\nsph v 1\n"),
            (Findings{"MGF206@15:3"}));
  // What is current: the next instance's first sphere has the material the body ended with,
  // not the one its name meant at the start.
  const std::string materials = "m blue =\n\trd .2\nm red =\n\trd .5\nv a =\n\tp 0 0 0\n";
  EXPECT_EQ(findings(materials + "xf -a 2 -t 1 0 0\nsph a .1\nm red =\n\trd .3\nm blue\nsph a .2\n"
                                 "xf\nm red =\n\trd .4\nsph a .3\n"),
            (Findings{"MGF206@14:3"}));
  EXPECT_EQ(findings("m blue =\n\trd .2\nv a =\n\tp 0 0 0\nxf -a 2 -t 1 0 0\nsph a .1\nm red =\n"
                     "\trd .3\nxf\nm red =\n\trd .4\nsph a .3\n"),
            Findings{});
  // A select reads the name: the next instance's `m red` is the body's own `red`, which its
  // sphere then uses.
  EXPECT_EQ(findings(materials + "xf -a 2\nm red\nsph a .1\nm red =\n\trd .3\nm blue\nsph a .2\n"
                                 "xf\nm red =\n\trd .4\nsph a .3\n"),
            Findings{});
  // ... and read once, the same body's `red` is unused.
  EXPECT_EQ(findings("m blue =\n\trd .2\nv a =\n\tp 0 0 0\nxf -a 1 -t 1 0 0\nsph a .1\nm red =\n"
                     "\trd .3\nxf\nm red =\n\trd .4\nsph a .3\n"),
            (Findings{"MGF206@10:3"}));
  // Counts Radiance's parser makes one instance of (16 bits: 65537 is 1, 40000 is negative),
  // and arrays read from standard input (it fails after the first): read once.
  const std::string body = "f a b c\nv a =\n\tp 0 0 2\nxf\n";
  EXPECT_EQ(findings(abc + "xf -a 65537 -t 0 0 1\n" + body),
            (Findings{"MGF508@7:7", "MGF205@9:3"}));
  EXPECT_EQ(findings(abc + "xf -a 40000 -t 0 0 1\n" + body),
            (Findings{"MGF508@7:7", "MGF205@9:3"}));
  EXPECT_EQ(findings(abc + "xf -a 65538 -t 0 0 1\n" + body), (Findings{"MGF508@7:7"}));
  // Below -32768 too: -32769 is 32767 instances, -65534 two.
  EXPECT_EQ(findings(abc + "xf -a -32769 -t 0 0 1\n" + body),
            (Findings{"MGF311@7:4", "MGF508@7:7"}));
  EXPECT_EQ(findings(abc + "xf -a -65534 -t 0 0 1\n" + body),
            (Findings{"MGF311@7:4", "MGF508@7:7"}));
  EXPECT_NE(message(abc + "xf -a -32769 -t 0 0 1\n" + body, "MGF508")
                .find("outside -32768..32767: Radiance's parser stores it in 16 bits and gets "
                      "32767 (32767 instances)"),
            std::string::npos);
  EXPECT_EQ(findings(abc + "xf -a -32768 -t 0 0 1\n" + body),
            (Findings{"MGF311@7:4", "MGF205@9:3"}));
  // A count that is no integer (an error) makes what Radiance's atoi reads of it: `2.5` two
  // instances, so the body's `a` is used; `1.5` one. A count beyond 32 bits likewise.
  EXPECT_EQ(findings(abc + "xf -a 2.5 -t 0 0 1\n" + body), (Findings{"MGF105@7:7"}));
  EXPECT_EQ(findings(abc + "xf -a 1.5 -t 0 0 1\n" + body), (Findings{"MGF105@7:7", "MGF205@9:3"}));
  EXPECT_EQ(findings(abc + "xf -a 3000000000 -t 0 0 1\n" + body), (Findings{"MGF113@7:7"}));
  EXPECT_EQ(findings(abc + "xf -a 9223372036854775807 -t 0 0 1\n" + body),
            (Findings{"MGF113@7:7", "MGF205@9:3"}));
  {
    const Model m = Scene(abc + "xf -a 2.5 -a x -a 3000000000 -t 0 0 1\n" + body).analyze();
    ASSERT_EQ(m.transforms.size(), 1u);
    EXPECT_EQ(m.transforms[0].instances, 2u * 1u * 24064u);
    EXPECT_EQ(m.transforms[0].array_dims, 3u);
  }
  Options stdin_options;
  stdin_options.from_stdin = true;
  EXPECT_EQ(Scene(abc + "xf -a 2 -t 0 0 1\n" + body).findings(stdin_options),
            (Findings{"MGF513@7:1", "MGF205@9:3"}));
}

TEST(Transforms, SaturatingCounts) {
  Scene s(kVertices +
          "xf -a 30000 -a 30000 -a 30000 -a 30000 -a 30000\n\tf a b c\nxf\nring n0 0 1\n");
  const Model m = s.analyze();
  ASSERT_EQ(m.transforms.size(), 1u);
  EXPECT_TRUE(m.transforms[0].saturated);  // 30000^5 = 2.43e22 does not fit in 64 bits
  EXPECT_EQ(m.transforms[0].instances, UINT64_MAX);
  EXPECT_NE(m.diagnostics[m.main_file][0].message.find("more than"), std::string::npos);
}

TEST(Transforms, CountsThatAreNotPositive) {
  EXPECT_EQ(findings("xf -i -1 -t 1 0 0\nxf\n"), (Findings{"MGF311@1:4"}));  // EXAMPLES.md §7
  EXPECT_EQ(findings("xf -a 0 -t 1 0 0\nxf\nxf -a -3 -t 1 0 0\nxf\n"),
            (Findings{"MGF311@1:4", "MGF311@3:4"}));
  EXPECT_EQ(message("xf -i -1 -t 1 0 0\nxf\n", "MGF311"),
            "`-i -1` applies the following options zero times (a negative count does not invert "
            "them)");
  EXPECT_EQ(message("xf -i 0 -t 1 0 0\nxf\n", "MGF311"),
            "`-i 0` applies the following options zero times");
  // `-a 0` gets the one instance Radiance makes, instance 0, and what is inside is checked in
  // it (here a face that repeats a position).
  EXPECT_EQ(message("xf -a 0 -t 1 0 0\nxf\n", "MGF311"),
            "`-a 0` asks for no instances; Radiance's parser makes one (instance 0), which is what "
            "is checked here");
  Scene inside(kVertices + "v a2 =\n\tp 0 0 0\nxf -a 0 -t 1 0 0\nf a a2 b c\nxf\n");
  const Model m = inside.analyze();
  EXPECT_EQ(test::findings_of(m), (Findings{"MGF205@7:3", "MGF311@12:4", "MGF313@13:5"}));
  ASSERT_EQ(m.transforms.size(), 1u);
  EXPECT_EQ(m.transforms[0].instances, 1u);
  ASSERT_TRUE(m.transforms[0].context);
  EXPECT_TRUE(m.transforms[0].context->world().valid());
}

TEST(Transforms, ReferenceArrayLimits) {
  EXPECT_EQ(findings("xf -a 40000 -t 1 0 0\nxf\n"), (Findings{"MGF508@1:7"}));
  EXPECT_NE(message("xf -a 65538 -t 1 0 0\nxf\n", "MGF508").find("gets 2"), std::string::npos);
  EXPECT_EQ(findings("xf -a 2 -a 2 -a 2 -a 2 -a 2 -a 2 -a 2 -a 2 -a 2\nxf\n"),
            (Findings{"MGF507@1:4"}));
  EXPECT_EQ(findings("xf -a 2 -a 2 -a 2 -a 2 -a 2 -a 2 -a 2 -a 2\nxf\n"), Findings{});
  // Many instances by wrapped counts: Radiance's parser does not make that many.
  const std::string wrapped = message("xf -a 100000 -a 100000\nxf\n", "MGF310");
  EXPECT_NE(wrapped.find("wraps a count above 32767"), std::string::npos) << wrapped;
  EXPECT_EQ(wrapped.find("re-reads"), std::string::npos) << wrapped;
  EXPECT_NE(message("xf -a 20000 -a 20000\nxf\n", "MGF310").find("re-reads"), std::string::npos);
}

TEST(Transforms, ArraysFromStandardInput) {
  Options o;
  o.from_stdin = true;
  EXPECT_EQ(Scene("xf -a 2 -t 1 0 0\nxf\nxf -a 3 -t 1 0 0\nxf\n").findings(o),
            (Findings{"MGF513@1:1"}));
  // An include's array re-reads the included file, which can be rewound (REFERENCE.md §4.6).
  Scene inc("i two.mgf -a 2\n");
  inc.add("two.mgf", "# two\n");
  EXPECT_EQ(inc.findings(o), Findings{});
}

// ---- robustness ---------------------------------------------------------------------------------

TEST(Robustness, LinesWithSyntaxErrorsAreNotInterpreted) {
  // `p 0 0` is wrong; the fold goes on, and the vertex keeps its previous value.
  Scene s("v a =\n\tp 1 2 3\n\tp 0 0\n");
  const Model m = s.analyze();
  const auto a = m.versions[m.symbols[m.find_symbol(NameKind::Vertex, "a")].latest];
  EXPECT_EQ(m.vertex_point(m.vertices[a.value]), (std::array<double, 3>{1, 2, 3}));
}

TEST(Robustness, EveryEntityAcrossOneFile) {
  // All 29 entities in one scene, clean.
  const std::string scene =
      "# every entity\nc red =\n\tcxy .64 .33\nc hot =\n\tcct 3000\nc sp =\n\tcspec 400 700 1 2 3 "
      "4\n"
      "c mix =\n\tcmix 1 red 1 hot 1 sp\nm m1 =\n\tc mix\n\tsides 1\n\trd .3\n\ttd .1\n\ted "
      "10\n\trs .1 .05\n"
      "\tts .1 .05\n\tir 1.5 0\n" +
      kVertices +
      "v d =\n\tp 1 1 0\nv h1 =\n\tp .2 .2 0\nv h2 =\n\tp .4 .2 0\nv h3 =\n\tp .2 .4 0\n"
      "o all\nxf -t 0 0 1\nf a b c\nfh a b d c - h1 h3 h2\nsph a 1\ncyl a 1 "
      "b\ncone a 1 b 0\n"
      "prism a b c 1\nring n0 0 1\ntorus n0 1 2\nxf\no\n";
  EXPECT_EQ(findings(scene), Findings{});
}

}  // namespace
}  // namespace mgf::model
