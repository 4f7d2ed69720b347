// Includes (REFERENCE.md §4.7, EXAMPLES.md §9), preloads and `ies`, through an in-memory
// FileSource.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "grammar/model/model.hpp"
#include "tests/support/scene.hpp"

namespace mgf::model {
namespace {

using test::Findings;
using test::Scene;

const std::string kTile =
    "v t0 =\n\tp 0 0 0\nv t1 =\n\tp 1 0 0\nv t2 =\n\tp 1 1 0\nv t3 =\n\tp 0 1 0\nf t0 t1 t2 t3\n";

TEST(Include, PathsAreRelativeToTheIncludingFile) {
  Scene s("i lib/tile.mgf -t 5 0 0\ni lib/tile.mgf -a 4 -t 1 0 0\nf t0 t1 t2\n",
          "scenes/scene.mgf");
  s.add("scenes/lib/tile.mgf", kTile);
  const Model m = s.analyze();
  EXPECT_EQ(test::findings_of(m), Findings{});  // EXAMPLES.md §9: OK, and t0..t3 stay defined
  ASSERT_EQ(m.files.size(), 2u);
  EXPECT_EQ(m.files[1].path, "scenes/lib/tile.mgf");
  ASSERT_EQ(m.includes.size(), 2u);
  EXPECT_EQ(m.includes[0].to, 1u);
  EXPECT_TRUE(m.includes[1].has_transform);
  EXPECT_EQ(m.stats.surface_instances, 1u + 4u + 1u);  // one tile, four in the array, the face
}

TEST(Include, NestedIncludesResolveFromEachFile) {
  Scene s("i a/one.mgf\nf x y z\n");
  s.add("a/one.mgf", "i ../b/two.mgf\n");
  s.add("a/../b/two.mgf", "v x =\n\tp 0 0 0\nv y =\n\tp 1 0 0\nv z =\n\tp 0 1 0\n");
  const Model m = s.analyze();
  EXPECT_EQ(test::findings_of(m), Findings{});
  EXPECT_EQ(m.files[2].path, "b/two.mgf") << "shown normalised";
  EXPECT_EQ(m.includes[1].resolved, "a/../b/two.mgf")
      << "resolved textually, as the reference does";
}

TEST(Include, MissingFileSuppressesTheUndefinedNamesItWouldDefine) {
  Scene s("i lib/missing.mgf\nf t0 t1 t2\nm wood\n");
  const Model m = s.analyze();
  EXPECT_EQ(test::findings_of(m), (Findings{"MGF305@1:3"}));
  const std::string& msg = m.diagnostics[m.main_file][0].message;
  EXPECT_NE(msg.find("No such file or directory"), std::string::npos) << msg;
  EXPECT_NE(msg.find("4 names used afterwards are undefined"), std::string::npos) << msg;
  EXPECT_NE(msg.find("`t0`, `t1`, `t2`, `wood`"), std::string::npos) << msg;
}

TEST(Include, PathPortability) {
  Scene abs("i /abs/path/tile.mgf\n");
  abs.add("/abs/path/tile.mgf", "# nothing\n");
  EXPECT_EQ(abs.findings(), (Findings{"MGF505@1:3"}));  // works, but the spec forbids it
  Scene back("i lib\\\\tile.mgf\n");
  back.add("lib\\\\tile.mgf", "# nothing\n");
  EXPECT_EQ(back.findings(), (Findings{"MGF514@1:3"}));
  const std::string deep = std::string(90, 'd') + "/t.mgf";
  Scene long_path("i " + deep + "\n");
  long_path.add(deep, "# nothing\n");
  EXPECT_EQ(long_path.findings(), (Findings{"MGF506@1:3"}));
  // An include in an included file is named from the name Radiance's parser gave that file, as
  // written: `dd/../dd/` makes the nested name 101 bytes (95 from the tidied `dd/`). (The
  // in-memory files are found by the names as given, as a disk finds them through a link.)
  const std::string name = std::string(88, 'n') + ".mgf";  // 92 bytes
  Scene nested("i dd/../dd/inc.mgf\n");
  nested.add("dd/../dd/inc.mgf", "i " + name + "\n").add("dd/../dd/" + name, "# nothing\n");
  EXPECT_EQ(nested.findings(), (Findings{"dd/inc.mgf|MGF506@1:3"}));
  Scene tidy("i dd/inc.mgf\n");
  tidy.add("dd/inc.mgf", "i " + name + "\n").add("dd/" + name, "# nothing\n");
  EXPECT_EQ(tidy.findings(), Findings{});
}

TEST(Include, Cycles) {
  Scene self("i main.mgf\n");
  EXPECT_EQ(self.findings(), (Findings{"MGF306@1:3"}));
  Scene mutual("i a.mgf\n");
  mutual.add("a.mgf", "i b.mgf\n").add("b.mgf", "i a.mgf\n");
  const Model m = mutual.analyze();
  EXPECT_EQ(test::findings_of(m), (Findings{"MGF308@1:3", "a.mgf|MGF308@1:3", "b.mgf|MGF306@1:3"}));
  const Diagnostic& cycle = m.diagnostics[2][0];
  ASSERT_EQ(cycle.related.size(), 2u);  // the chain: b.mgf included from a.mgf, from main.mgf
  EXPECT_EQ(cycle.related[0].file, "a.mgf");
  EXPECT_EQ(cycle.related[1].file, "main.mgf");
}

TEST(Include, DepthIsBounded) {
  Scene s("i f1.mgf\n");
  for (int i = 1; i <= 80; ++i) s.add(fmt::format("f{}.mgf", i), fmt::format("i f{}.mgf\n", i + 1));
  const Model m = s.analyze();
  bool too_deep = false;
  for (const auto& list : m.diagnostics)
    for (const Diagnostic& d : list) too_deep |= d.rule == RuleId::IncludeTooDeep;
  EXPECT_TRUE(too_deep);
  EXPECT_LE(m.files.size(), 66u);
}

TEST(Include, ErrorsInsideAreReportedThereWithTheChainAndSummarisedAtTheIncludeLine) {
  // EXAMPLES.md §9: `p 1 2` on line 1 of the included file.
  Scene s("i lib/x.mgf\n");
  s.add("lib/x.mgf", "p 1 2\n");
  const Model m = s.analyze();
  EXPECT_EQ(test::findings_of(m), (Findings{"MGF308@1:3", "lib/x.mgf|MGF102@1:1"}));
  const Diagnostic& inner = m.diagnostics[1][0];
  ASSERT_EQ(inner.related.size(), 1u);
  EXPECT_EQ(inner.related[0].file, "main.mgf");
  EXPECT_EQ(inner.related[0].message, "included from here");
  const Diagnostic& summary = m.diagnostics[0][0];
  EXPECT_EQ(summary.message, "included file `lib/x.mgf` has 1 error");
  ASSERT_EQ(summary.related.size(), 1u);
  EXPECT_EQ(summary.related[0].file, "lib/x.mgf");
}

TEST(Include, AFileReadTwiceReportsItsFindingsOnce) {
  Scene s("i x.mgf\ni x.mgf -t 1 0 0\n");
  s.add("x.mgf", "p 1 2\nF a b c\n");
  EXPECT_EQ(s.findings(),
            (Findings{"MGF308@1:3", "MGF308@2:3", "x.mgf|MGF102@1:1", "x.mgf|MGF101@2:1"}));
}

TEST(Include, UnbalancedTransformsInIncludes) {
  // EXAMPLES.md §9: the reference never terminates here (without transform) or pops silently.
  Scene open("i lib/unbalanced.mgf\n");
  open.add("lib/unbalanced.mgf", "xf -t 0 0 1\n");
  EXPECT_EQ(open.findings(), (Findings{"MGF308@1:3", "lib/unbalanced.mgf|MGF303@1:1"}));
  EXPECT_NE(open.message("MGF303").find("loops forever, or closes it silently if the include has a "
                                        "transform"),
            std::string::npos);
  Scene with_xf("i lib/unbalanced.mgf -t 1 0 0\n");
  with_xf.add("lib/unbalanced.mgf", "xf -t 0 0 1\n");
  EXPECT_EQ(with_xf.findings(), (Findings{"MGF308@1:3", "lib/unbalanced.mgf|MGF303@1:1"}));
  // Closing the includer's transform from inside is unmatched there.
  Scene over("xf -t 1 0 0\ni lib/close.mgf\nxf\n");
  over.add("lib/close.mgf", "xf\n");
  EXPECT_EQ(over.findings(), (Findings{"MGF308@2:3", "lib/close.mgf|MGF302@1:1"}));
  EXPECT_NE(over.message("MGF302").find("cannot close the including file's transform"),
            std::string::npos);
  // What Radiance's parser does depends on the `i` line (REFERENCE.md §3.2): the message names
  // both cases, as the finding is the same whichever include reads the file.
  const std::string says = over.message("MGF302");
  EXPECT_NE(says.find("loops forever if the `i` line has no transform"), std::string::npos) << says;
  EXPECT_NE(says.find("unmatched-close error at the `i` line if it has one"), std::string::npos);
}

TEST(Include, MalformedTransformStillReadsTheFile) {
  Scene s("i lib/tile.mgf -q\nf t0 t1 t2\n");
  s.add("lib/tile.mgf", kTile);
  EXPECT_EQ(s.findings(), (Findings{"MGF105@1:16"}));  // EXAMPLES.md §9; no undefined cascade
}

TEST(Preload, NamesFromPreloadedFilesCountAsDefined) {
  Scene s("m wood\nf t0 t1 t2\n");
  s.add("materials.mgf", "m wood =\n\trd .3\nm spare =\n\trd 2\n").add("verts.mgf", kTile);
  Options o;
  o.preload = {"materials.mgf", "verts.mgf"};
  const Model m = s.analyze(o);
  EXPECT_EQ(test::findings_of(m), Findings{}) << "the preloads' own findings are theirs";
  EXPECT_TRUE(m.files[0].preloaded);
  EXPECT_EQ(m.diagnostics[0].size(), 1u);  // rd 2 in materials.mgf
  Options missing;
  missing.preload = {"nope.mgf"};
  EXPECT_EQ(s.analyze(missing).problems.size(), 1u);
}

// A preload whose include cannot be read hides the undefined names that follow: not a finding
// of its own (the preload's are not reported) but a problem of the run (found by review).
TEST(Preload, AnIncludeAPreloadCannotReadIsAProblem) {
  Scene s("m paint\nm typo\nf a b c\n");
  s.add("lib/lib.mgf", "m paint =\n\trd .5\ni gone.mgf\n");
  Options o;
  o.preload = {"lib/lib.mgf"};
  const Model m = s.analyze(o);
  ASSERT_EQ(m.problems.size(), 1u);
  EXPECT_NE(m.problems[0].find("lib/lib.mgf:3: cannot read `gone.mgf`"), std::string::npos)
      << m.problems[0];
  EXPECT_NE(m.problems[0].find("undefined names are not reported"), std::string::npos);
  // The same include read by the scene itself is the scene's finding, not a problem.
  Scene direct("i lib/lib.mgf\nm typo\n");
  direct.add("lib/lib.mgf", "m paint =\n\trd .5\ni gone.mgf\n");
  EXPECT_TRUE(direct.analyze().problems.empty());
}

TEST(Ies, MissingOrMalformedPhotometry) {
  const std::string good =
      "IESNA:LM-63-1995\n[TEST] x\nTILT=NONE\n1 1000 1 3 1 1 2 .3 .3 0\n1 1 60\n0 45 90\n0\n100 50 "
      "0\n";
  Scene ok("ies lamp.ies -m 2 -rz 90\n");
  ok.add("lamp.ies", good);
  EXPECT_EQ(ok.findings(), Findings{});
  EXPECT_EQ(Scene("ies gone.ies\n").findings(), (Findings{"MGF309@1:5"}));
  struct Case {
    std::string text;
    std::string problem;
  };
  const Case cases[] = {
      {"no photometry here\n", "no TILT= line"},
      {"TILT=NONE\n1 1000 1 3 1 1 2 .3 .3 0\n1 1 60\n0 45 90\n0\n100 50\n",
       "expected 3 candela values"},
      {"TILT=NONE\n1 1000 1 3 1 7 2 .3 .3 0\n1 1 60\n0 45 90\n0\n100 50 0\n", "photometric type 7"},
      {"TILT=NONE\n1 1000 1 3 1 1 2 .3 .3 0\n1 1 60\n0 90 45\n0\n100 50 0\n",
       "not in increasing order"},
      {"TILT=NONE\n1 1000 1 x 1 1 2 .3 .3 0\n", "`x` where the number of vertical angles"},
      // One vertical angle too many: the last "vertical angle" is the first horizontal one.
      {"TILT=NONE\n1 1000 1 4 1 1 2 .3 .3 0\n1 1 60\n0 45 90\n0\n100 50 0\n",
       "number 4 of 4 is 0, after 90 (is the count of vertical angles right?)"},
      // One vertical angle too few: the last vertical angle is read as the first horizontal one
      // (found by review: the hint named the horizontal count).
      {"TILT=NONE\n1 1000 1 2 2 1 2 .3 .3 0\n1 1 60\n0 45 90\n0 90\n100 50 0 100 50 0\n",
       "number 2 of 2 is 0, after 90 (is the count of vertical angles right?)"},
      // A word from the file is quoted, control bytes escaped (found by review: raw escapes
      // reached the terminal).
      {"TILT=NONE\n1 1000 1 \x1b[2J 1 1 2 .3 .3 0\n", "`\\x1B[2J` where the number of vertical"},
      // A long word is shortened with a mark, not cut silently (found by review).
      {"TILT=NONE\n1 1000 1 " + std::string(60, 'x') + " 1 1 2 .3 .3 0\n",
       "`" + std::string(40, 'x') + "...` where the number of vertical"},
      // One horizontal angle too few: a whole column of values is left over.
      {"TILT=NONE\n1 1000 1 3 1 1 2 .3 .3 0\n1 1 60\n0 45 90\n0\n100 50 0\n90 40 0\n",
       "3 more numbers after the 3 candela values that 3 vertical by 1 horizontal angles call "
       "for"},
  };
  for (const Case& c : cases) {
    Scene s("ies bad.ies\n");
    s.add("bad.ies", c.text);
    EXPECT_NE(s.message("MGF309").find(c.problem), std::string::npos) << c.problem;
  }
  // LM-63-1986 files have no IESNA line (itl40752.pho style) and may use TILT=INCLUDE.
  Scene tilt("ies old.pho\n");
  tilt.add("old.pho",
           "REPORT\nTILT=INCLUDE\n1\n2\n0 90\n1 1\n1 1000 1 1 1 1 1 1 1 1\n1 1 10\n0\n0\n5\n");
  EXPECT_EQ(tilt.findings(), Findings{});
  // A few numbers after the data are notes (real files have "92.5 paint reflectance").
  Scene notes("ies lamp.ies\n");
  notes.add("lamp.ies", good + "92.5 paint reflectance\n");
  EXPECT_EQ(notes.findings(), Findings{});
  // TILT=<file>: the tilt file must exist beside the photometry.
  const std::string data = "1 1000 1 3 1 1 2 .3 .3 0\n1 1 60\n0 45 90\n0\n100 50 0\n";
  Scene no_tilt("ies lamps/lamp.ies\n");
  no_tilt.add("lamps/lamp.ies", "TILT=lamp.tlt\n" + data);
  EXPECT_NE(no_tilt.message("MGF309").find("names the tilt file `lamp.tlt`, which cannot be read"),
            std::string::npos);
  Scene with_tilt("ies lamps/lamp.ies\n");
  with_tilt.add("lamps/lamp.ies", "TILT=lamp.tlt\n" + data);
  with_tilt.add("lamps/lamp.tlt", "1\n2\n0 90\n1 1\n");
  EXPECT_EQ(with_tilt.findings(), Findings{});
}

// An `ies` line's own arrays count its instances, as if it were enclosed in `xf` (found by
// review: nrcoff/design6.mgf's 14 troffers counted 2).
TEST(Ies, ItsOwnArraysCountItsInstances) {
  const std::string lamp =
      "IESNA:LM-63-1995\nTILT=NONE\n1 1000 1 3 1 1 2 .3 .3 0\n1 1 60\n0 45 90\n0\n100 50 0\n";
  for (const char* text : {"ies lamp.ies -a 3 -t 1 0 0\n", "xf -a 3 -t 1 0 0\nies lamp.ies\nxf\n",
                           "xf -a 3 -t 1 0 0\nies lamp.ies -a 2 -t 0 1 0\nxf\n"}) {
    Scene s(text);
    s.add("lamp.ies", lamp);
    const Model m = s.analyze();
    EXPECT_EQ(test::findings_of(m), Findings{}) << text;
    EXPECT_EQ(m.stats.surface_instances,
              std::string_view(text).find("-a 2") == std::string::npos ? 3u : 6u)
        << text;
  }
  // A luminaire encloses no lines to re-read (found by review: MGF310 said it did).
  Scene many("ies lamp.ies -a 30000 -t 1 0 0 -a 30000 -t 0 1 0\n");
  many.add("lamp.ies", lamp);
  EXPECT_NE(many.message("MGF310").find("each instance is a copy of the luminaire"),
            std::string::npos);
}

TEST(Ies, AMultiplierOfZeroOrBelowIsReported) {
  const std::string good =
      "IESNA:LM-63-1995\nTILT=NONE\n1 1000 1 3 1 1 2 .3 .3 0\n1 1 60\n0 45 90\n0\n100 50 0\n";
  struct Case {
    const char* line;
    Findings findings;
    const char* message;  // of MGF410, if any
  };
  const Case cases[] = {
      {"ies lamp.ies -m 0 -rz 90\n", {"MGF410@1:14"}, "`-m 0` scales every candela value to zero"},
      {"ies lamp.ies -m 0e5\n", {"MGF410@1:14"}, "`-m 0e5` scales"},
      {"ies lamp.ies -m -0.5\n", {"MGF410@1:14"}, "`-m -0.5` makes every candela value negative"},
      {"ies lamp.ies -m 1e-300\n", {}, nullptr},  // dim, but on
      {"ies lamp.ies -m 2\n", {}, nullptr},
      {"ies lamp.ies -t 0 0 -1\n", {}, nullptr},
  };
  for (const Case& c : cases) {
    Scene s(c.line);
    s.add("lamp.ies", good);
    EXPECT_EQ(s.findings(), c.findings) << c.line;
    if (c.message) {
      EXPECT_NE(s.message("MGF410").find(c.message), std::string::npos) << c.line;
    }
  }
}

// ---- summary replay ---------------------------------------------------------------------------

// Replaying an include's summary must give exactly what reading it again gives.
void expect_same_with_and_without_replay(Scene& s) {
  Options memo, full;
  full.memoize_includes = false;
  const Model a = s.analyze(memo), b = s.analyze(full);
  EXPECT_EQ(test::findings_of(a), test::findings_of(b));
  EXPECT_EQ(a.stats.surface_instances, b.stats.surface_instances);
  EXPECT_EQ(a.stats.logical_lines, b.stats.logical_lines);
  ASSERT_EQ(a.symbols.size(), b.symbols.size());
  for (std::size_t i = 0; i < a.symbols.size(); ++i) {
    EXPECT_EQ(a.symbols[i].name, b.symbols[i].name);
    const Version& va = a.versions[a.symbols[i].latest];
    const Version& vb = b.versions[b.symbols[i].latest];
    EXPECT_EQ(va.defined.offset, vb.defined.offset) << a.symbols[i].name;
    EXPECT_EQ(va.uses > 0, vb.uses > 0) << a.symbols[i].name;
  }
  for (int k = 0; k < kNameKinds; ++k) EXPECT_EQ(a.current[k] == kNone, b.current[k] == kNone);
}

TEST(Replay, RepeatedIncludeIsReplayed) {
  Scene s("i leaf.mgf\ni leaf.mgf -t 1 0 0\ni leaf.mgf -t 2 0 0\n");
  s.add("leaf.mgf", "m leaf =\n\trd .2\n" + kTile);
  EXPECT_EQ(s.analyze().stats.includes_replayed, 2u);
  expect_same_with_and_without_replay(s);
}

// Each file includes the next twice (2^depth readings): every level after the first reading is
// replayed, whether the files define names or only include (a replayed level counted its depth
// twice, names found absent were kept once per replay, and files defining nothing but reading
// one that does were read again: 2^depth, exponential memory).
TEST(Replay, ADiamondOfIncludesIsReplayedAtEveryLevel) {
  for (const bool names : {false, true}) {
    SCOPED_TRACE(names);
    constexpr int kDepth = 60;
    Scene s("i f1.mgf\ni f1.mgf\n");
    for (int k = 1; k < kDepth; ++k)
      s.add(fmt::format("f{}.mgf", k),
            names
                ? fmt::format("v a{0} =\n\tp 0 0 0\ni f{1}.mgf\ni f{1}.mgf\nsph a{0} 1\n", k, k + 1)
                : fmt::format("i f{0}.mgf\ni f{0}.mgf\n", k + 1));
    s.add(fmt::format("f{}.mgf", kDepth), "v z =\n\tp 0 0 0\nsph z 1\n");
    const Model m = s.analyze();
    EXPECT_EQ(test::findings_of(m), Findings{});
    EXPECT_EQ(m.stats.includes_replayed, static_cast<std::uint64_t>(kDepth));
    // The lines as Radiance's parser would read them: 2^60 of them, counted, not read.
    EXPECT_GT(m.stats.logical_lines, std::uint64_t{1} << 60);
  }
}

// Where no summary can stand for a level (here every reading reaches the depth limit), the
// files read again are bounded: past Options::max_reread_lines no include is followed (MGF307).
TEST(Replay, IncludesReadAgainAreBounded) {
  constexpr int kDepth = 40;
  Scene s("i f1.mgf\ni f1.mgf\n");
  for (int k = 1; k < kDepth; ++k)
    s.add(fmt::format("f{}.mgf", k), fmt::format("i f{0}.mgf\ni f{0}.mgf\n", k + 1));
  s.add(fmt::format("f{}.mgf", kDepth), "# the end\n");
  Options o;
  o.max_include_depth = 30;
  o.max_reread_lines = 10'000;
  const Model m = s.analyze(o);
  EXPECT_LT(m.stats.logical_lines, 20'000u);
  std::size_t budget = 0;
  for (const std::vector<Diagnostic>& ds : m.diagnostics)
    for (const Diagnostic& d : ds)
      budget += d.rule == RuleId::IncludeTooDeep &&
                d.message.find("read files again for more than 10,000 lines") != std::string::npos;
  EXPECT_GT(budget, 0u);
}

TEST(Replay, ChangedInputsForceARead) {
  // The included file uses the includer's current material and its vertex `t0`: when either
  // changes between includes, the file is read again and binds to the new ones.
  Scene s(
      "m a =\n\trd .1\nm b =\n\trd .2\nv t0 =\n\tp 0 0 0\nm a\ni use.mgf\ni use.mgf\nm b\ni "
      "use.mgf\n"
      "v t0 =\n\tp 5 5 5\ni use.mgf\nm b\n\trd .3\ni use.mgf\nv t0\n\tp 1 0 0\ni use.mgf\n");
  s.add("use.mgf", "v u1 =\n\tp 1 0 0\nv u2 =\n\tp 0 1 0\nf t0 u1 u2\ncyl t0 1 u1\n");
  const Model m = s.analyze();
  // Replayed: the 2nd, and the 5th (only b's values changed, which the file does not read).
  // Read again: the 3rd (material b), the 4th (a new t0), the 6th (t0's position, which the
  // cylinder check reads, moved onto u1: an error that a replay would have hidden, and the face
  // then has two vertices at one position).
  EXPECT_EQ(m.stats.includes_replayed, 2u);
  EXPECT_EQ(test::findings_of(m),
            (Findings{"MGF308@20:3", "use.mgf|MGF313@5:6", "use.mgf|MGF301@6:5"}));
  expect_same_with_and_without_replay(s);
}

TEST(Replay, FilesThatChangeOutsideValuesAreNotReplayed) {
  // `ring` in the second file needs the normal that the first include sets on `c`.
  Scene s("v c =\n\tp 0 0 0\ni set.mgf\nring c 0 1\nv c\n\tn 0 0 0\ni set.mgf\nring c 0 1\n");
  s.add("set.mgf", "v c\n\tn 0 0 1\n");
  EXPECT_EQ(s.findings(), Findings{});
  EXPECT_EQ(s.analyze().stats.includes_replayed, 0u);
  expect_same_with_and_without_replay(s);
}

TEST(Replay, UndefinedNamesInIncludes) {
  Scene s("i u.mgf\ni u.mgf\nv q =\n\tp 0 0 0\ni u.mgf\n");
  s.add("u.mgf", "sph q 1\n");
  EXPECT_EQ(s.findings(), (Findings{"MGF308@1:3", "MGF308@2:3", "u.mgf|MGF201@1:5"}));
  expect_same_with_and_without_replay(s);
}

}  // namespace
}  // namespace mgf::model

namespace mgf::model {
namespace {

// Regressions found by the model fuzzer: findings inside an included file that depended on the
// include at hand, so a replay from another include would have differed.
TEST(Replay, FindingsInsideDoNotDependOnTheIncludeSite) {
  Scene unclosed("i u.mgf\ni u.mgf -t 1 0 0\n");
  unclosed.add("u.mgf", "xf -t 0 0 1\n");
  expect_same_with_and_without_replay(unclosed);
  Scene overpop("i o.mgf\nxf -t 1 0 0\ni o.mgf\nxf\n");
  overpop.add("o.mgf", "xf\n");
  expect_same_with_and_without_replay(overpop);
  EXPECT_EQ(overpop.findings(), (Findings{"MGF308@1:3", "MGF308@3:3", "o.mgf|MGF302@1:1"}));
}

TEST(Replay, ADefinitionAfterTheIncluderRedefinedTheName) {
  // The second read of d.mgf finds the includer's unused `c`, and says so.
  Scene s("v a =\n\tp 0 0 0\ni d.mgf\nv c =\n\tp 1 1 1\ni d.mgf\nf a c a\n");
  s.add("d.mgf", "v c =\n\tp 0 1 0\n");
  expect_same_with_and_without_replay(s);
  EXPECT_EQ(s.findings(), (Findings{"MGF206@4:3", "MGF313@7:7", "d.mgf|MGF206@1:3"}));
}

}  // namespace
}  // namespace mgf::model
