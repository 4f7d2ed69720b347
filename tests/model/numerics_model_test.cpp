// The numerics as the model uses them: the colour, transform and geometry rules on small scenes,
// the work each kind of file causes (work counters), deferred against eager evaluation, scale
// invariance over 2^±300, and no NaN or infinity in any message or dump.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include "grammar/model/model.hpp"
#include "grammar/numerics/work_counters.hpp"
#include "grammar/rules.hpp"
#include "grammar/syntax/lexical.hpp"
#include "lint/disk_file_source.hpp"
#include "lint/model_dump.hpp"
#include "tests/support/diagnostics_matchers.hpp"
#include "tests/support/scene.hpp"

namespace mgf::model {
namespace {

namespace fs = std::filesystem;
using numerics::WorkCounters;
using numerics::WorkScope;
using test::Findings;
using test::Scene;

// Findings without MGF205: the small scenes here define vertices they do not all use.
Findings findings(const std::string& text, Options o = {}) {
  Findings out;
  for (std::string& f : Scene(text).findings(o))
    if (!f.starts_with("MGF205@")) out.push_back(std::move(f));
  return out;
}

// Whether `s` contains `nan` or `inf` as a word of its own (as printed for a non-finite double),
// not as part of a word such as "infinity".
bool has_non_finite_word(std::string_view s) {
  auto letter = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; };
  for (std::size_t i = 0; i + 3 <= s.size(); ++i) {
    std::string w(s.substr(i, 3));
    for (char& c : w) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if ((w == "nan" || w == "inf") && (i == 0 || !letter(s[i - 1])) &&
        (i + 3 == s.size() || !letter(s[i + 3])))
      return true;
  }
  return false;
}

// Every diagnostic with its message and related locations: what "bit-identical" compares.
std::vector<std::string> full(const Model& m) {
  std::vector<std::string> out;
  for (FileId f = 0; f < m.files.size(); ++f)
    for (const Diagnostic& d : m.diagnostics[f]) {
      std::string s =
          fmt::format("{}|{}:{}|{}:{}-{}:{}|{}|{}", m.files[f].path, d.range.start.offset,
                      d.range.end.offset, d.range.start.line, d.range.start.column,
                      d.range.end.line, d.range.end.column, rule_info(d.rule).code, d.message);
      for (const auto& r : d.related)
        s += fmt::format("|{}@{}:{}", r.file, r.range.start.offset, r.message);
      out.push_back(std::move(s));
    }
  return out;
}

// A square's corners (z = 0) and helpers; kSquare has 8 lines.
const std::string kSquare =
    "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 1 1 0\nv d =\n\tp 0 1 0\n";

// ---- colour -------------------------------------------------------------------------------------

TEST(ColorRules, ChromaticityOutsideTheLocusNeedsNoConversion) {
  WorkScope scope;
  EXPECT_EQ(findings("c g =\n\tcxy 0.08 0.9\nm x =\n\tc g\n\trd .5\n"), (Findings{"MGF409@2:6"}));
  EXPECT_EQ(findings("c g =\n\tcxy 0.30 0.60\nm x =\n\tc g\n\trd .5\n"), Findings{});
  // Below the purple line.
  EXPECT_EQ(findings("c p =\n\tcxy 0.7 0.2\nm x =\n\tc p\n\trd .5\n"), (Findings{"MGF409@2:6"}));
  // On the boundary x + y = 1 it is MGF404's, not also MGF409's.
  EXPECT_EQ(findings("c\ncxy 0.6 0.4\n"), (Findings{"MGF404@2:5"}));
  EXPECT_EQ(scope.delta().color_evaluations, 0u);
}

TEST(ColorRules, MixturesAndSpectraAreEvaluatedOnlyWithNegativeParts) {
  const std::string colours =
      "c red =\n\tcxy .64 .33\nc blue =\n\tcxy .15 .06\nc sp =\n\tcspec 400 700 1 2 3 4\n";
  {
    WorkScope scope;
    EXPECT_EQ(findings(colours + "c mix =\n\tcmix 1 red 2 blue 1 sp\nm x =\n\tc mix\n\trd .5\n"),
              Findings{});
    EXPECT_EQ(scope.delta().color_evaluations, 0u);
  }
  {
    // 2·red − blue: a valid weight sum, but X + Y + Z < 0 — no chromaticity (MGF301), and the
    // colour stays what it was. Evaluated: the mixture and its two operands.
    WorkScope scope;
    Scene scene(colours + "c mix =\n\tcmix 2 red -1 blue\nm x =\n\tc mix\n\trd .5\n");
    const Model m = scene.analyze();  // refers into the scene's text
    EXPECT_EQ(test::findings_of(m), (Findings{"MGF301@8:7", "MGF403@8:13"}));
    EXPECT_EQ(scope.delta().color_evaluations, 3u);
    EXPECT_NE(test::Scene(colours + "c mix =\n\tcmix 2 red -1 blue\n")
                  .message("MGF301")
                  .find("no chromaticity"),
              std::string::npos);
    const Symbol& mix = m.symbols[m.find_symbol(NameKind::Color, "mix")];
    EXPECT_EQ(m.colors[m.versions[mix.latest].value]->form, ColorDef::Form::Default);
  }
  {
    // A small negative weight that leaves the mixture outside the locus.
    const std::string text =
        colours + "c mix =\n\tcmix 1 red -0.01 blue\nm x =\n\tc mix\n\trd .5\n";
    EXPECT_EQ(findings(text), (Findings{"MGF409@8:7", "MGF403@8:13"}));
  }
  {
    // A spectrum with a negative lobe: a basis function, MGF406's (converted, to check that it
    // has a luminance); a positive one is never converted.
    WorkScope scope;
    EXPECT_EQ(findings("c s =\n\tcspec 400 700 0 -0.2 1 0 0\nm x =\n\tc s\n\trd .5\n"),
              (Findings{"MGF406@2:18"}));
    EXPECT_EQ(scope.delta().color_evaluations, 1u);
    // A mixture of it that ends outside the locus is MGF409's.
    EXPECT_EQ(findings("c s =\n\tcspec 400 700 0 -0.2 1 0 0\nc r =\n\tcxy .64 .33\nc x =\n"
                       "\tcmix 1 s 0.1 r\nm x =\n\tc x\n\trd .5\n"),
              (Findings{"MGF406@2:18", "MGF409@6:7"}));
    // Negative samples that outweigh the rest: no luminance, an error.
    EXPECT_EQ(findings("c s =\n\tcspec 400 700 1 -0.5 1\nm x =\n\tc s\n\trd .5\n"),
              (Findings{"MGF301@2:8", "MGF406@2:18"}));
  }
}

TEST(ColorRules, TemperatureAboveTheTypicalRange) {
  EXPECT_EQ(findings("c\ncct 3e7\n"), (Findings{"MGF408@2:5"}));
  EXPECT_NE(Scene("c\ncct 3e7\n").message("MGF408").find("above 1e6 K"), std::string::npos);
  EXPECT_EQ(findings("c\ncct 1e6\n"), Findings{});
  EXPECT_EQ(findings("c\ncct 800\n"), (Findings{"MGF301@2:5"}));
  // Where Radiance's Planck formula breaks down (notes/numerics.md §4), the message says so.
  EXPECT_EQ(Scene("c\ncct 1e17\n").message("MGF408").find("Radiance"), std::string::npos);
  EXPECT_NE(Scene("c\ncct 1e19\n").message("MGF408").find("Radiance's parser misses"),
            std::string::npos);
  EXPECT_NE(Scene("c\ncct 1e25\n")
                .message("MGF408")
                .find("equal-energy grey (1/3, 1/3) from "
                      "about 3.5e20 K"),
            std::string::npos);
}

TEST(ColorRules, ColourChecksOffMeansNoWork) {
  Options o;
  o.color_checks = false;
  WorkScope scope;
  EXPECT_EQ(findings("c g =\n\tcxy 0.08 0.9\nc s =\n\tcspec 400 700 0 -0.3 1\nm x =\n\tc g\n"
                     "\trd .2\n\tc s\n\trs .2 0\n",
                     o),
            (Findings{"MGF406@4:18"}));
  EXPECT_EQ(scope.delta().color_evaluations, 0u);
  EXPECT_EQ(scope.delta().predicate_calls, 0u);
}

// ---- transforms ---------------------------------------------------------------------------------

TEST(TransformRules, ComposedUnderflowIsReportedOnceAtTheInnerXf) {
  const std::string text =
      "v c =\n\tp 0 0 0\nxf -s 1e-200\nxf -s 1e-200\nsph c 1\nsph c 2\nxf\nxf\n";
  EXPECT_EQ(findings(text), (Findings{"MGF314@4:1"}));
  EXPECT_NE(Scene(text).message("MGF314").find("composed"), std::string::npos);
  // Each on its own is fine; so is a transform around nothing, which transforms nothing.
  EXPECT_EQ(findings("v c =\n\tp 0 0 0\nxf -s 1e-200\nsph c 1\nxf\n"), Findings{});
  EXPECT_EQ(findings("xf -s 1e-200\nxf -s 1e-200\nxf\nxf\n"), Findings{});
  // Its own scale, made of words that are each fine.
  EXPECT_EQ(findings("v c =\n\tp 0 0 0\nxf -s 1e200 -s 1e200\nsph c 1\nxf\n"),
            (Findings{"MGF314@3:1"}));
  // An array whose iterated scale overflows.
  EXPECT_EQ(findings("v c =\n\tp 0 0 0\nxf -i 400 -s 10\nsph c 1\nxf\n"), (Findings{"MGF314@3:1"}));
}

TEST(TransformRules, TheLastInstanceOfAnArrayIsCheckedToo) {
  // Instance 0 is fine; the last (each array at its last count) leaves the double range.
  const std::string o = "v o =\n\tp 0 0 0\n";
  for (const char* xf :
       {"xf -a 3 -s 1e200\n", "xf -a 3 -t 1e308 0 0\n", "xf -a 1100 -s 2\n", "xf -a 1100 -s 0.5\n"})
    EXPECT_EQ(findings(o + xf + "sph o 1\nxf\n"), (Findings{"MGF314@3:1"})) << xf;
  EXPECT_NE(
      Scene(o + "xf -a 3 -s 1e200\nsph o 1\nxf\n")
          .message("MGF314")
          .find("in the last instance of this transform's array (each array at its last count), "
                "the scale overflows the double range"),
      std::string::npos);
  EXPECT_NE(Scene(o + "xf -a 1100 -s 0.5\nsph o 1\nxf\n").message("MGF314").find("underflows"),
            std::string::npos);
  // Within range at the last instance; and a transform around no geometry is not checked.
  EXPECT_EQ(findings(o + "xf -a 2 -s 1e200\nsph o 1\nxf\n"), Findings{});
  EXPECT_EQ(findings(o + "xf -a 3 -s 1e200\nxf\n"), Findings{});
  // Composed: each array alone is fine, together their last instances are not (reported once,
  // at the inner one, with geometry inside both).
  const std::string nested = o + "xf -a 3 -s 1e100\nxf -a 3 -s 1e100\nsph o 1\nxf\nsph o 2\nxf\n";
  EXPECT_EQ(findings(nested), (Findings{"MGF314@4:1"}));
  EXPECT_NE(Scene(nested).message("MGF314").find("composed with the enclosing"), std::string::npos);
  // Through an include read twice (the second from its summary), the same.
  Scene inc(o + "xf -a 3 -s 1e100\ni part.mgf\ni part.mgf\nxf\n");
  inc.add("part.mgf", "v p =\n\tp 0 0 0\nxf -a 3 -s 1e100\nsph p 1\nxf\n");
  // An out-of-range last instance is reported once, not again at each transform inside.
  EXPECT_EQ(findings(o + "xf -a 3 -s 1e200\nsph o 1\nxf -t 1 0 0\nsph o 1\nxf -t 1 0 0\nsph o "
                         "1\nxf\nxf\nxf\n"),
            (Findings{"MGF314@3:1"}));
  // A summary is not replayed under a world that takes an include's last instance out of
  // range: the second read, under -s 1e150, is read again and reports it.
  Scene under(o + "i part.mgf\nxf -s 1e150\ni part.mgf\nxf\n");
  under.add("part.mgf", "v p =\n\tp 0 0 0\nxf -a 3 -s 1e100\nsph p 1\nxf\n");
  EXPECT_EQ(test::findings_of(under.analyze()), (Findings{"MGF308@5:3", "part.mgf|MGF314@3:1"}));
  // The same instance-0 world but other arrays around: not replayed either (their last
  // instances differ), in both directions.
  const auto same_as_a_copy = [](const std::string& top, const std::string& part) {
    Scene one(top), two(top);
    one.add("a.inc", part);
    two.add("a.inc", part);
    std::string copied = top;
    copied.replace(copied.rfind("a.inc"), 5, "b.inc");
    Scene copy(copied);
    copy.add("a.inc", part).add("b.inc", part);
    std::vector<std::string> a = test::findings_of(one.analyze()),
                             b = test::findings_of(copy.analyze());
    for (std::string& f : b)
      if (const auto at = f.find("b.inc|"); at != std::string::npos) f.replace(at, 5, "a.inc");
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    b.erase(std::unique(b.begin(), b.end()), b.end());  // (one file's finding is listed once)
    return std::make_pair(a, b);
  };
  {
    const auto [read, copy] =
        same_as_a_copy("xf -a 3\ni a.inc\nxf\nxf -a 3 -s 1e100\ni a.inc\nxf\n",
                       "v p0 =\n\tp 0 0 0\nxf -s 1e250\nsph p0 1\nxf\n");
    EXPECT_EQ(read, copy);
    EXPECT_EQ(read, (Findings{"MGF308@5:3", "a.inc|MGF314@3:1"}));
  }
  {
    const auto [read, copy] =
        same_as_a_copy("xf -a 3 -s 1e200\ni a.inc\nxf\nxf -a 3\ni a.inc\nxf\n",
                       "v q =\n\tp 0 0 0\nxf -a 3 -s 1e200\nsph q 1\nxf\n");
    EXPECT_EQ(read, copy);
    EXPECT_EQ(read, (Findings{"MGF308@2:3", "MGF308@5:3", "MGF314@1:1", "a.inc|MGF314@3:1"}));
  }
  {
    // Two different out-of-range arrays around an include: no transform to compare, refused,
    // so the second enclosing transform is checked and reported too.
    const auto [read, copy] = same_as_a_copy(
        "v o =\n\tp 0 0 0\nxf -a 3 -s 1e200\nsph o 1\ni a.inc\nxf\nxf -a 3 -s 1e250\ni "
        "a.inc\nxf\n",
        "v q =\n\tp 0 0 0\nsph q 1\n");
    EXPECT_EQ(read, copy);
    EXPECT_EQ(read, (Findings{"MGF314@3:1", "MGF314@7:1"}));
  }
  // Inside an enclosing out-of-range last instance, a transform whose own array leaves the
  // range at the enclosing instance 0 is reported, whether or not its scale alone does.
  EXPECT_EQ(findings(o + "xf -s 1e100 -a 3 -s 1e150\nxf -a 3 -s 1e150\nsph o 1\nxf\nxf\n"),
            (Findings{"MGF314@3:1", "MGF314@4:1"}));
  const Findings expected{"MGF308@4:3", "MGF308@5:3", "part.mgf|MGF314@3:1"};
  EXPECT_EQ(test::findings_of(inc.analyze()), expected);
  Options no_replay;
  no_replay.memoize_includes = false;
  EXPECT_EQ(test::findings_of(inc.analyze(no_replay)), expected);
}

TEST(TransformRules, InstancesBetweenTheFirstAndTheLastAreCheckedToo) {
  const std::string o = "v o =\n\tp 0 0 0\n";
  const auto one = [&](const std::string& xf) { return Scene(o + xf + "sph o 1\nxf\n"); };
  // A rotating step reaches its farthest offset between: instance 4 of 8 (its y is 2.4e308).
  EXPECT_EQ(findings(o + "xf -a 8 -rz 45 -t 1e308 0 0\nsph o 1\nxf\n"), (Findings{"MGF314@3:1"}));
  EXPECT_EQ(one("xf -a 8 -rz 45 -t 1e308 0 0\n").message("MGF314"),
            "in instance [4] of this transform's array, between the first and the last, the "
            "transform overflows the double range (the geometry inside is checked in instance 0 "
            "only)");
  // Two dimensions that scale (or translate) in opposite senses: [0, 1] is the extreme.
  EXPECT_NE(one("xf -s 1e200 -a 2 -s 1e-200 -a 2 -s 1e200\n")
                .message("MGF314")
                .find("in instance [0, 1] of this transform's array, between the first and the "
                      "last, the scale overflows"),
            std::string::npos);
  EXPECT_NE(one("xf -t 1.2e308 0 0 -a 2 -t -1e308 0 0 -a 2 -t 1e308 0 0\n")
                .message("MGF314")
                .find("in instance [0, 1] of this transform's array"),
            std::string::npos);
  // Composed with an enclosing array: the arrays in force, reported at the inner transform.
  const std::string nested = o + "xf -s 1e200 -a 2 -s 1e-200\nxf -a 2 -s 1e200\nsph o 1\nxf\nxf\n";
  EXPECT_EQ(findings(nested), (Findings{"MGF314@4:1"}));
  EXPECT_NE(Scene(nested).message("MGF314").find("in instance [0, 1] of the arrays in force here"),
            std::string::npos);
  // Fine: far from the range (nothing is built), near it but within (every instance built: a
  // rotating step's farthest offset is 2.6 times its step), and an array of 30000 such.
  for (const char* fine :
       {"xf -a 8 -rz 45 -t 1e300 0 0\n", "xf -a 8 -rz 45 -t 6e307 0 0\n",
        "xf -a 30000 -rz 45 -t 1e304 0 0\n", "xf -s 1e200 -a 2 -s 1e-200 -a 2 -s 1e100\n"})
    EXPECT_EQ(findings(o + fine + "sph o 1\nxf\n"), Findings{}) << fine;
  // Too many instances to build: the scale's bounds are exact and decide; the translation's are
  // not, and say nothing (this one stays within the range: no false error).
  EXPECT_NE(one("xf -s 1e200 -a 2 -s 1e-200 -a 2 -s 1e200 -a 300 -rz 1 -a 300 -rz 2\n")
                .message("MGF314")
                .find("in an instance of this transform's array between the first and the last, "
                      "the scale overflows"),
            std::string::npos);
  EXPECT_EQ(findings(o + "xf -a 300 -rz 45 -t 1e305 0 0 -a 300 -rz 1 -t 1e304 0 0\nsph o 1\nxf\n"),
            Findings{});
  {
    // A chain deeper than the budget under such an array: no false error either.
    std::string deep = o + "xf -a 8 -rz 45 -t 6e307 0 0\nsph o 1\n";
    for (int i = 0; i < 100; ++i) deep += "xf -t 1 0 0\nsph o 1\n";
    for (int i = 0; i < 101; ++i) deep += "xf\n";
    EXPECT_EQ(findings(deep), Findings{});
  }
  // Once per chain: not again at a transform inside.
  EXPECT_EQ(
      findings(o + "xf -a 8 -rz 45 -t 1e308 0 0\nsph o 1\nxf -a 2 -t 1 0 0\nsph o 1\nxf\nxf\n"),
      (Findings{"MGF314@3:1"}));
  // Budgets: other arrays checked before do not use up this one's, nor do plain transforms
  // around it count as arrays.
  {
    std::string heavy;
    for (int i = 0; i < 64; ++i)
      heavy += "xf -a 256 -rz 90 -t 1e307 0 0 -a 256 -rx 90\nsph o 1\nxf\n";
    EXPECT_EQ(findings(o + heavy + "xf -a 8 -rz 45 -t 1e308 0 0\nsph o 1\nxf\n"),
              (Findings{"MGF314@195:1"}));
    std::string wrapped = o;
    for (int i = 0; i < 64; ++i) wrapped += "xf -t 0 0 0\n";
    wrapped += "xf -a 8 -rz 45 -t 1e308 0 0\nsph o 1\nxf\n";
    for (int i = 0; i < 64; ++i) wrapped += "xf\n";
    EXPECT_EQ(findings(wrapped), (Findings{"MGF314@67:1"}));
  }
  // Past the budget, a running scale that overflows says so.
  EXPECT_NE(one("xf -s 1e180 -a 3 -a 151 -s 0.1 -a 151 -s 10 -i 1 -s 1e-100\n")
                .message("MGF314")
                .find("the scale overflows"),
            std::string::npos);
  // An include whose own array is far inside the range under one world and not under another
  // is read again there, not replayed (its instance [0, 1] is 1e410 under -s 1e10).
  for (const char* array : {"xf -s 1e100 -a 2 -s 1e-200 -a 2 -s 1e200\n",
                            "xf -a 2 -t 1e300 0 0 -a 2 -t -1e300 0 0\n"}) {
    Scene twice(o + "i inc.mgf\nxf -s 1e10\ni inc.mgf\nxf\n");
    twice.add("inc.mgf", std::string("v p =\n\tp 0 0 0\n") + array + "sph p 1\nxf\n");
    const Findings read_again{"MGF308@5:3", "inc.mgf|MGF314@3:1"};
    EXPECT_EQ(test::findings_of(twice.analyze()), read_again) << array;
    Options no_replay;
    no_replay.memoize_includes = false;
    EXPECT_EQ(test::findings_of(twice.analyze(no_replay)), read_again) << array;
  }
  // A replayed include has the arrays around it checked as its first geometry had them checked
  // when read (through `xf` and through the include's own transform), and spends their
  // budget again (or is read again when that has run out).
  {
    const auto both = [](const std::string& top, const std::string& part) {
      Scene single(top);
      single.add("a.inc", part);
      std::string copied = top;
      copied.replace(copied.rfind("a.inc"), 5, "b.inc");
      Scene copy(copied);
      copy.add("a.inc", part).add("b.inc", part);
      return std::make_pair(test::findings_of(single.analyze()), test::findings_of(copy.analyze()));
    };
    const std::string part = "v a =\n\tp 0 0 0\nsph a 1\n";
    const auto [replayed, copies] =
        both("xf -a 8 -rz 45 -t 1e308 0 0\ni a.inc\nxf\nxf -a 8 -rz 45 -t 1e308 0 0\ni a.inc\nxf\n",
             part);
    EXPECT_EQ(replayed, (Findings{"MGF314@1:1", "MGF314@4:1"}));
    EXPECT_EQ(replayed, copies);
    const auto [tail, tail_copies] =
        both("i a.inc -a 8 -rz 45 -t 1e308 0 0\ni a.inc -a 8 -rz 45 -t 1e308 0 0\n", part);
    EXPECT_EQ(tail, tail_copies);
    EXPECT_EQ(tail.size(), 2u);
    // Eight searches of 2^20 transforms each use up the budget of 2^23: the ninth array is not
    // searched, whether the eight are readings or replays.
    std::string heavy = "v a =\n\tp 0 0 0\n";
    for (int i = 0; i < 15; ++i) heavy += "xf -t 0 0 0\n";
    heavy += "xf -a 256 -t 1e304 0 0 -a 256 -t 0 1e304 0\nsph a 1\n";
    for (int i = 0; i < 16; ++i) heavy += "xf\n";
    std::string top = "v o =\n\tp 0 0 0\n";
    for (int i = 0; i < 8; ++i) top += "i h.inc\n";
    top += "xf -a 8 -rz 45 -t 1e308 0 0\nsph o 1\nxf\n";
    Scene once(top);
    once.add("h.inc", heavy);
    EXPECT_EQ(test::findings_of(once.analyze()), Findings{});
    Options no_replay;
    no_replay.memoize_includes = false;
    EXPECT_EQ(test::findings_of(once.analyze(no_replay)), Findings{});
  }
  // Around includes, read again or replayed, the same findings.
  Scene inc(o +
            "xf -a 8 -rz 45 -t 1e300 0 0\ni part.mgf\nxf\nxf -a 8 -rz 45 -t 1e308 0 0\ni "
            "part.mgf\nxf\n");
  inc.add("part.mgf", "v p =\n\tp 0 0 0\nsph p 1\n");
  const Findings expected{"MGF314@6:1"};
  EXPECT_EQ(test::findings_of(inc.analyze()), expected);
  Options no_replay;
  no_replay.memoize_includes = false;
  EXPECT_EQ(test::findings_of(inc.analyze(no_replay)), expected);
}

TEST(TransformRules, WorldSpaceOverflowOfGeometry) {
  EXPECT_EQ(findings("v c =\n\tp 1e300 0 0\nxf -s 1e10\nsph c 1\nxf\n"), (Findings{"MGF314@4:1"}));
  // The extent is what must fit: a radius whose square (or area) overflows is still a sphere
  // with a place, from 1e154 up to the double range itself.
  const std::string o = "v o =\n\tp 0 0 0\n\tn 0 0 1\nv z =\n\tp 0 0 1\n";
  for (const char* fine : {"sph o 1e154\n", "sph o 1e300\n", "ring o 0 1e200\n",
                           "cone o 1e200 z 0\n", "torus o 1 1e200\n", "cyl o 1e200 z\n",
                           "xf -s 1e200\nsph o 1\nxf\n", "xf -s 1e150\nsph o 1e150\nxf\n"})
    EXPECT_EQ(findings(o + fine), Findings{}) << fine;
  const std::string far = "v o =\n\tp 1.5e308 0 0\n\tn 0 0 1\n";
  for (const char* beyond : {"sph o 1e308\n", "ring o 0 1e308\n", "torus o 1 1e308\n"})
    EXPECT_EQ(findings(far + beyond), (Findings{"MGF314@4:1"})) << beyond;
  EXPECT_EQ(findings(o + "xf -s 1e200\nsph o 1e200\nxf\n"), (Findings{"MGF314@7:1"}));
}

TEST(TransformRules, MalformedWordsLeaveTheWorldUnknown) {
  // MGF105 for the words; nothing inside is checked numerically, and nothing cascades.
  EXPECT_EQ(findings("v c =\n\tp 1e15 0 0\nxf -t 1 0\nsph c 1e-3\nxf\n"), (Findings{"MGF105@3:4"}));
}

TEST(TransformRules, WorldIsBuiltOnlyForGeometryAndOnce) {
  {
    // Transforms around no geometry, geometry outside them: no matrix at all.
    WorkScope scope;
    EXPECT_EQ(findings(kSquare + "xf -rz 30\nxf -t 1 2 3\nxf\nxf\nf a b c d\n"), Findings{});
    EXPECT_EQ(scope.delta().transform_builds, 0u);
    EXPECT_EQ(scope.delta().matrix_products, 0u);
    // The square is plainly planar and far from degenerate: the filter clears it.
    EXPECT_EQ(scope.delta().face_analyses + scope.delta().faces_cleared, 1u);
  }
  {
    // Two levels, three faces inside: each context's own matrix once, one product, once.
    WorkScope scope;
    EXPECT_EQ(findings(kSquare + "xf -rz 30\nxf -t 1 2 3\nf a b c d\nf a b c\nf a c d\nxf\nxf\n"),
              Findings{});
    EXPECT_EQ(scope.delta().transform_builds, 2u);
    EXPECT_EQ(scope.delta().matrix_products, 1u);
  }
  {
    // Geometry checks off: no transform is even made.
    Options o;
    o.geometry_checks = false;
    WorkScope scope;
    EXPECT_EQ(findings(kSquare + "xf -rz 30\nf a b c d\nxf\n", o), Findings{});
    EXPECT_EQ(scope.delta().transform_builds, 0u);
    EXPECT_EQ(scope.delta().face_analyses, 0u);
  }
}

TEST(TransformRules, ContextsAndParityInTheModel) {
  Scene scene(kSquare + "xf -mx\nxf -s 2 -t 1 0 0\nf a b c d\nxf\nxf\n");
  const Model m = scene.analyze();
  ASSERT_EQ(m.transforms.size(), 2u);
  EXPECT_EQ(m.transforms[1].parent, 0u);
  ASSERT_TRUE(m.transforms[1].context);
  const geometry::Transform& w = m.transforms[1].context->world();
  EXPECT_TRUE(w.valid());
  EXPECT_TRUE(w.reversed);  // one mirror
  EXPECT_EQ(w.scale, 2);
  EXPECT_EQ(w.point({1, 0, 0}), (geometry::Vec3{-3, 0, 0}));  // (2·1 + 1), mirrored
}

// ---- geometry -----------------------------------------------------------------------------------

TEST(GeometryRules, DegenerateFaces) {
  const std::string line3 = "v e =\n\tp 2 0 0\n";  // a, b, e collinear
  EXPECT_EQ(findings(kSquare + line3 + "f a b e\n"), (Findings{"MGF315@11:1"}));
  // Relative to the face's size: a face 1e-9 across is fine, and so is a thin one.
  EXPECT_EQ(findings("v a =\n\tp 0 0 0\nv b =\n\tp 1e-9 0 0\nv c =\n\tp 0 1e-9 0\nf a b c\n"),
            Findings{});
  EXPECT_EQ(findings("v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0.5 1e-7 0\nf a b c\n"),
            Findings{});
  // A face whose name repeats is MGF313's only.
  EXPECT_EQ(findings(kSquare + "f a b b\n"), (Findings{"MGF313@9:7"}));
  // A prism base exactly on one line: Radiance's parser rejects it (MGF301, on the base); one
  // too thin to tell from a line at double precision is MGF315. Its length checks still run
  // first (MGF301 for 0).
  EXPECT_EQ(findings(kSquare + line3 + "prism a b e 1\n"), (Findings{"MGF301@11:7"}));
  // A bow tie: not on one line, but its two halves cancel, so its normal is zero too.
  const std::string bow_tie =
      "v a =\n\tp 0 0 0\nv b =\n\tp 1 1 0\nv c =\n\tp 1 0 0\nv d =\n\tp 0 1 0\n";
  EXPECT_EQ(findings(bow_tie + "prism a b c d 1\n"), (Findings{"MGF301@9:7"}));
  EXPECT_EQ(findings("v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0.5 1e-20 0\nprism a b c 1\n"),
            (Findings{"MGF315@7:1"}));
  EXPECT_EQ(findings(kSquare + line3 + "prism a b e 0\n"), (Findings{"MGF301@11:13"}));
  // Wider than the doubles (positions finite, their differences not): judged as at any scale.
  EXPECT_EQ(findings("v a =\n\tp 1.7976931348623157e308 0 0\nv b =\n\tp -1.7976931348623157e308 0 "
                     "0\nv c =\n\tp 0 0 0\nf a b c\n"),
            (Findings{"MGF315@7:1"}));
  EXPECT_EQ(findings("v a =\n\tp 1.5e308 0 0\nv b =\n\tp 0 1e308 0\nv c =\n\tp -1.5e308 0 0\n"
                     "v d =\n\tp 0 0 1e308\nf a b c d\n"),
            (Findings{"MGF316@9:1"}));
}

TEST(GeometryRules, SamePositionUnderTwoNames) {
  EXPECT_EQ(findings(kSquare + "v a2 =\n\tp 0 0 0\nf a b c a2\n"), (Findings{"MGF313@11:9"}));
  EXPECT_NE(
      Scene(kSquare + "v a2 =\n\tp 0 0 0\nf a b c a2\n").message("MGF313").find("same position"),
      std::string::npos);
}

TEST(GeometryRules, NonPlanarFacesWithARelativeTolerance) {
  const std::string lifted = "v c2 =\n\tp 1 1 0.01\n";
  EXPECT_EQ(findings(kSquare + lifted + "f a b c2 d\n"), (Findings{"MGF316@11:1"}));
  // 12-digit coordinates after a rotation are planar to ~1e-12: fine.
  EXPECT_EQ(findings("v a =\n\tp 0 0 0\nv b =\n\tp 0.866025403784 0.5 0\nv c =\n"
                     "\tp 0.366025403784 1.36602540378 0\nv d =\n\tp -0.5 0.866025403784 0\n"
                     "xf -rx 33.3 -ry 12\nf a b c d\nxf\n"),
            Findings{});
  // The same face rotated and moved far is still non-planar; the tolerance follows the face.
  EXPECT_EQ(findings(kSquare + lifted + "xf -rx 30 -t 1e6 0 0\nf a b c2 d\nxf\n"),
            (Findings{"MGF316@12:1"}));
  // Prism base.
  EXPECT_EQ(findings(kSquare + lifted + "prism a b c2 d 1\n"), (Findings{"MGF316@11:1"}));
  // A planar quad near 11.3 written with 6 significant digits (found by review): rounding moved
  // a vertex 4.5e-5 off the plane, which the half unit of 1e-4 in each coordinate explains (with
  // the tilt of the plane it moves, up to about 4e-4 for this 0.1-wide face). A vertex 6e-4 away
  // is not planar.
  const auto quad = [](const char* dz) {
    return std::string(
               "v a =\n\tp 11.3022 -0.0130398 -0.00480415\nv b =\n\tp 11.3024 0.0460088 "
               "-0.0288939\nv c =\n\tp 11.2986 0.0777652 -0.0218136\nv d =\n\tp 11.2975 "
               "0.0188312 ") +
           dz + "\nf a b c d\n";
  };
  EXPECT_EQ(findings(quad("0.00800469")), Findings{});
  EXPECT_EQ(findings(quad("0.05")), (Findings{"MGF316@9:1"}));
  // (Found by review.) A thin L tilted in space, written with 6 digits: rounding tilts its plane
  // far more than it moves a vertex. And a square out to just below 100 uses the allowance of
  // the tens, not of the hundreds.
  EXPECT_EQ(
      findings("v v0 =\n\tp 1.5 1.5 1.5\nv v1 =\n\tp 6.81442 3.61169 7.09443\nv v2 =\n\tp "
               "6.51544 3.70553 7.34303\nv v3 =\n\tp 1.46674 1.69942 2.02832\nv v4 =\n\tp "
               "-4.21399 3.48233 6.75173\nv v5 =\n\tp -4.47971 3.37675 6.47201\nf v0 v1 v2 v3 "
               "v4 v5\n"),
      Findings{});
  EXPECT_EQ(findings("v a =\n\tp 0 0 0\nv b =\n\tp 99.99999999999999 0 0\nv c =\n\tp "
                     "99.99999999999999 99.99999999999999 0.004\nv d =\n\tp 0 99.99999999999999 "
                     "0\nf a b c d\n"),
            (Findings{"MGF316@9:1"}));
}

TEST(GeometryRules, FeaturesThatCollapseAtTheirCoordinates) {
  const std::string far = "v f =\n\tp 1e15 0 0\nv g =\n\tp 1e15 0 1\n\tn 0 0 1\n";
  EXPECT_EQ(findings(far + "sph f 0.001\n"), (Findings{"MGF317@6:1"}));
  EXPECT_EQ(findings(far + "sph f 100\n"), Findings{});
  EXPECT_EQ(findings(far + "cyl f 0.001 g\n"), (Findings{"MGF317@6:1"}));
  EXPECT_EQ(findings(far + "ring g 0 0.001\n"), (Findings{"MGF317@6:1"}));
  EXPECT_EQ(findings(far + "torus g 1 1.001\n"), (Findings{"MGF317@6:1"}));
  // The same sphere placed there by a transform: world space decides.
  EXPECT_EQ(findings("v o =\n\tp 0 0 0\nsph o 0.001\nxf -t 1e15 0 0\nsph o 0.001\nxf\n"),
            (Findings{"MGF317@5:1"}));
  // And a small transform scale makes a large radius small.
  EXPECT_EQ(findings(far + "xf -s 1e-5\nsph f 10\nxf\n"), (Findings{"MGF317@7:1"}));
  // A face with a tiny edge far out.
  EXPECT_EQ(findings("v a =\n\tp 1e15 0 0\nv b =\n\tp 1e15 0.01 0\nv c =\n\tp 1e15 0 1000\n"
                     "f a b c\n"),
            (Findings{"MGF317@7:1"}));
  const std::string msg = Scene(far + "sph f 0.001\n").message("MGF317");
  EXPECT_NE(msg.find("spans fewer than 64 of the steps between doubles at its coordinates (about "
                     "1e+15, where positions are 0.125 apart)"),
            std::string::npos)
      << msg;
  // An edge is measured where it lies: 0.01 at the origin of a face reaching 1e15 keeps its
  // shape (found by review: it was measured at the face's largest coordinate), the same edge out
  // there does not, and the finding names it.
  const std::string reaching = "v a =\n\tp 0 0 0\nv b =\n\tp 0 0.01 0\nv c =\n\tp 1e15 1e15 0\n";
  EXPECT_EQ(findings(reaching + "v d =\n\tp 0 1e15 0\nf a c d b\n"), Findings{});
  const std::string out_there =
      "v a =\n\tp 0 0 0\nv b =\n\tp 1e15 0 0\nv c =\n\tp 1e15 0.01 0\nv d =\n\tp 0 1e15 0\n"
      "f a b c d\n";
  EXPECT_EQ(findings(out_there), (Findings{"MGF317@9:1"}));
  const std::string edge = Scene(out_there).message("MGF317");
  EXPECT_NE(edge.find("the edge from `b` to `c` (0.01 in world space)"), std::string::npos) << edge;
}

TEST(GeometryRules, FaceWithHoles) {
  // Outline 0..4 square; holes by corner lists.
  const std::string outline =
      "v a =\n\tp 0 0 0\nv b =\n\tp 4 0 0\nv c =\n\tp 4 4 0\nv d =\n\tp 0 4 0\n";
  const std::string hole = "v e =\n\tp 1 1 0\nv f =\n\tp 2 1 0\nv g =\n\tp 1 2 0\n";  // lines 9-14
  EXPECT_EQ(findings(outline + hole + "fh a b c d - e g f\n"), Findings{});
  // A hole outside the outline.
  const std::string outside = "v h =\n\tp 5 5 0\nv i =\n\tp 6 5 0\nv j =\n\tp 5 6 0\n";
  EXPECT_EQ(findings(outline + outside + "fh a b c d - h j i\n"), (Findings{"MGF318@15:1"}));
  // A hole crossing the outline.
  const std::string crossing = "v h =\n\tp 3 3 0\nv i =\n\tp 5 3 0\nv j =\n\tp 3 5 0\n";
  EXPECT_EQ(findings(outline + crossing + "fh a b c d - h j i\n"), (Findings{"MGF318@15:1"}));
  // A hole with no area.
  const std::string flat = "v h =\n\tp 1 1 0\nv i =\n\tp 2 1 0\nv j =\n\tp 3 1 0\n";
  EXPECT_EQ(findings(outline + flat + "fh a b c d - h j i\n"), (Findings{"MGF315@15:1"}));
  // A hole off the outline's plane makes the face non-planar, as it does written as one polygon
  // through a seam (found by review); within rounding of it, not.
  for (const char* z : {"1000", "0.01", "1e-9", "0"}) {
    const std::string lifted = fmt::format(
        "v e =\n\tp 2 2 {0}\nv f =\n\tp 2 1 {0}\nv g =\n\tp 1 1 {0}\nv h =\n\tp 1 2 {0}\n", z);
    const bool off = std::string(z) == "1000" || std::string(z) == "0.01";
    EXPECT_EQ(findings(outline + lifted + "fh a b c d - e f g h\n"),
              off ? Findings{"MGF316@17:1"} : Findings{})
        << z;
    EXPECT_EQ(findings(outline + lifted + "f a b c d h e f g h d\n"),
              off ? Findings{"MGF316@17:1"} : Findings{})
        << z << ", as one polygon";
  }
  // The same verdicts at 1e200 and 1e-200 (the hole's area overflowed, the outline's normal
  // underflowed: both read as "no area").
  for (const char* unit : {"e200", "e-200"}) {
    SCOPED_TRACE(unit);
    const auto at = [&](std::string s) {
      std::string out;
      for (std::size_t i = 0; i < s.size(); ++i) {
        out += s[i];
        if (std::isdigit(static_cast<unsigned char>(s[i])) &&
            (i + 1 == s.size() || !std::isdigit(static_cast<unsigned char>(s[i + 1]))) &&
            s[i] != '0')
          out += unit;
      }
      return out;
    };
    EXPECT_EQ(findings(at(outline + hole) + "fh a b c d - e g f\n"), Findings{});
    EXPECT_EQ(findings(at(outline + crossing) + "fh a b c d - h j i\n"), (Findings{"MGF318@15:1"}));
    EXPECT_EQ(findings(at(outline + flat) + "fh a b c d - h j i\n"), (Findings{"MGF315@15:1"}));
  }
  // The splice checks too, at every power-of-two scale of the doubles: one hole whose seam
  // (Radiance's, at the last vertices) crosses the outline, and two holes whose seam points lie
  // on one line (no area: nothing covered twice), and two whose seam polygon has area. At 2^1020
  // the first was lost and the second reported (MGF515).
  const auto scene = [](const std::vector<std::pair<double, double>>& pts, int k,
                        const std::string& fh) {
    std::string out;
    for (std::size_t i = 0; i < pts.size(); ++i)
      out += fmt::format("v {} =\n\tp {:.17g} {:.17g} 0\n", static_cast<char>('a' + i),
                         std::ldexp(pts[i].first, k), std::ldexp(pts[i].second, k));
    return out + fh;
  };
  for (int k : {-1020, -600, 0, 600, 1020}) {
    SCOPED_TRACE(k);
    EXPECT_EQ(findings(scene({{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {1, 2}, {2, 2}, {2, 1}}, k,
                             "fh a b c d - e f g h\n")),
              (Findings{"MGF515@17:1"}));
    // (Each hole beside the line, touching it at its last vertex: the seams run through no
    // corner of a hole, which would take them inside it.)
    EXPECT_EQ(findings(scene({{-8, -8},
                              {8, -8},
                              {8, 8},
                              {-8, 8},
                              {-1, 2},
                              {0, 2},
                              {0, 1},
                              {-1, 1},
                              {6, -5},
                              {7, -5},
                              {7, -6},
                              {6, -6}},
                             k, "fh a b c d - e f g h - i j k l\n")),
              Findings{});
    // With the holes' diagonals on the line, the seams run through their corners and across
    // them (found by review).
    EXPECT_EQ(findings(scene({{-8, -8},
                              {8, -8},
                              {8, 8},
                              {-8, 8},
                              {-2, 1},
                              {-2, 2},
                              {-1, 2},
                              {-1, 1},
                              {5, -6},
                              {5, -5},
                              {6, -5},
                              {6, -6}},
                             k, "fh a b c d - e f g h - i j k l\n")),
              (Findings{"MGF515@25:1"}));
    // (At 2^1020 its corners, ±15, are 1.7e308: the seams span more than the doubles.)
    EXPECT_EQ(findings(scene({{-15, -15},
                              {15, -15},
                              {15, 15},
                              {-15, 15},
                              {-2, 1},
                              {-2, 2},
                              {-1, 2},
                              {10, -11},
                              {10, -10},
                              {11, -10}},
                             k, "fh a b c d - e f g - h i j\n")),
              (Findings{"MGF515@21:1"}));
  }
  // Two holes, no seam crossing an edge: Radiance's conversion still covers the triangle of the
  // outline's and the holes' last vertices twice (REFERENCE.md §7.3); one hole converts right.
  const std::string big =
      "v a =\n\tp 0 0 0\nv b =\n\tp 10 0 0\nv c =\n\tp 10 10 0\nv d =\n\tp 0 10 0\n"
      "v e =\n\tp 1 1 0\nv f =\n\tp 1 2 0\nv g =\n\tp 2 2 0\n"
      "v h =\n\tp 8 2 0\nv i =\n\tp 7 2 0\nv j =\n\tp 7 3 0\n";  // lines 1-20
  EXPECT_EQ(findings(big + "fh a b c d - e f g - h i j\n"), (Findings{"MGF515@21:1"}));
  EXPECT_NE(Scene(big + "fh a b c d - e f g - h i j\n")
                .message("MGF515")
                .find("a face with 2 holes wrongly: its seams run from the outline's last vertex "
                      "to the last vertex of each hole in turn and back without retracing, so "
                      "the polygon between `d`, `g`, `j` is covered twice"),
            std::string::npos);
  // Empty holes (`- -`, a trailing `-`) hold no vertex: the seam's vertices are still these.
  EXPECT_NE(Scene(big + "fh a b c d - - e f g - h i j -\n")
                .message("MGF515")
                .find("the polygon between `d`, `g`, `j` is covered twice"),
            std::string::npos);
  EXPECT_EQ(findings(big + "fh a b c d - e f g\nfh a b c d - h i j\n"), (Findings{}));
  // Of hundreds of holes, the message names the first few.
  std::string row = "v a =\n\tp 0 0 0\nv b =\n\tp 301 0 0\nv c =\n\tp 301 4 0\nv d =\n\tp 0 4 0\n";
  std::string face = "fh a b c d";
  for (int i = 0; i < 100; ++i) {
    for (const auto& [k, x, y] : {std::tuple{0, 0, 1}, {1, 0, 2}, {2, 1, 2}, {3, 1, 1}})
      row += fmt::format("v h{}_{} =\n\tp {} {} 0\n", i, k, 3 * i + 1 + x, y);
    face += fmt::format(" - h{0}_0 h{0}_1 h{0}_2 h{0}_3", i);
  }
  const std::string many = Scene(row + face + "\n").message("MGF515");
  EXPECT_NE(many.find("a face with 100 holes wrongly"), std::string::npos) << many;
  EXPECT_NE(many.find("the polygon between `d`, `h0_3`, `h1_3`, `h2_3`, `h3_3`, `h4_3` and 95 more "
                      "is covered twice"),
            std::string::npos)
      << many;
}

// Finds the catalog's own examples triggering their rule, and the corrected text not.
TEST(GeometryRules, CatalogExamplesOfTheNewRules) {
  for (RuleId id :
       {RuleId::TransformOutOfRange, RuleId::DegenerateFace, RuleId::NonPlanarFace,
        RuleId::FeatureCollapses, RuleId::InvalidHole, RuleId::OutsideSpectralLocus,
        RuleId::TemperatureRange, RuleId::CollinearFaceStart, RuleId::HoleSpliceCrosses}) {
    const RuleInfo& r = rule_info(id);
    auto has = [&](std::string_view text) {
      for (const std::string& f : findings(std::string(text) + "\n"))
        if (f.starts_with(std::string(r.code) + "@")) return true;
      return false;
    };
    EXPECT_TRUE(has(r.bad)) << r.code << " not found in its example";
    EXPECT_FALSE(has(r.good)) << r.code << " found in its corrected text";
    // The corrected text is clean of every rule, not just this one (found by review: MGF318's
    // corrected face was one that Radiance's hole splicing gets wrong, MGF515).
    EXPECT_EQ(findings(std::string(r.good) + "\n"), Findings{}) << r.code;
  }
}

TEST(GeometryRules, CollinearStartWithNormals) {
  const std::string v = "v a =\n\tp 0 0 0\nv m =\n\tp 1 0 0\nv b =\n\tp 2 0 0\nv c =\n\tp 2 2 0\n";
  // Without normals the reference keeps the face: nothing to say.
  EXPECT_EQ(findings(v + "f a m b c\n"), Findings{});
  // Radiance's translator smooths only faces of at most 4 vertices that all have normals (found
  // by review: one normal, or a fifth vertex, keeps the face).
  std::string normals;
  for (const char* name : {"a", "m", "b", "c"})
    normals += std::string("v ") + name + "\n\tn 0 0 1\n";
  EXPECT_EQ(findings(v + normals + "f a m b c\n"), (Findings{"MGF516@17:3"}));
  EXPECT_EQ(findings(v + "v m\n\tn 0 0 1\nf a m b c\n"), Findings{});
  EXPECT_EQ(findings(v + "v d =\n\tp 0 2 0\n\tn 0 0 1\n" + normals + "f a m b c d\n"), Findings{});
}

TEST(GeometryRules, AMeshOfWarpedFacesIsSummedUp) {
  std::string text = kSquare + "v c2 =\n\tp 1 1 0.01\n";  // 10 lines
  for (int i = 0; i < 5; ++i) text += "f a b c2 d\nf a b c d\n";
  Options o;
  o.max_findings_per_rule = 2;
  Scene scene(text);
  const Model m = scene.analyze(o);
  EXPECT_EQ(test::findings_of(m), (Findings{"MGF316@11:1", "MGF316@13:1", "MGF316@15:1"}));
  EXPECT_EQ(m.diagnostics[m.main_file].back().message,
            "3 more MGF316 findings in this file are not listed, from here on (the first 2 are)");
  EXPECT_EQ(m.diagnostics[m.main_file].back().unlisted, 2u);
  o.max_findings_per_rule = 0;
  EXPECT_EQ(scene.findings(o).size(), 5u);
}

TEST(GeometryRules, GeometryChecksOffMeansNoWork) {
  Options o;
  o.geometry_checks = false;
  WorkScope scope;
  const std::string lifted = "v c2 =\n\tp 1 1 0.01\n";
  EXPECT_EQ(findings(kSquare + lifted + "f a b c2 d\nsph a 1e-3\n", o), Findings{});
  EXPECT_EQ(scope.delta().face_analyses, 0u);
  EXPECT_EQ(scope.delta().predicate_calls, 0u);
}

TEST(Options, ChecksFollowTheEnabledRules) {
  Options o;
  set_checks_for_rules(o, [](RuleId) { return false; });
  EXPECT_FALSE(o.color_checks);
  EXPECT_FALSE(o.geometry_checks);
  set_checks_for_rules(o, [](RuleId r) { return r == RuleId::NonPlanarFace; });
  EXPECT_FALSE(o.color_checks);
  EXPECT_TRUE(o.geometry_checks);
  set_checks_for_rules(o, [](RuleId r) { return r == RuleId::OutsideSpectralLocus; });
  EXPECT_TRUE(o.color_checks);
  EXPECT_FALSE(o.geometry_checks);
}

// ---- work counters of whole files ---------------------------------------------------------------

TEST(WorkCounters, FacesOnlyFile) {
  std::string text = kSquare;
  for (int i = 0; i < 50; ++i) text += "f a b c d\nf a b c\n";
  WorkScope scope;
  EXPECT_EQ(findings(text), Findings{});
  const WorkCounters w = scope.delta();
  EXPECT_EQ(w.color_evaluations, 0u);
  EXPECT_EQ(w.srgb_conversions, 0u);
  EXPECT_EQ(w.tessellations, 0u);
  EXPECT_EQ(w.matrix_products, 0u);
  EXPECT_EQ(w.transform_builds, 0u);
  // Every face is looked at once; these are all plainly fine, so the filter clears each one and
  // the full analysis never runs.
  EXPECT_EQ(w.faces_cleared, 100u);
  EXPECT_EQ(w.face_analyses, 0u);
}

// A prism's base takes the faces' path: the filter clears a plainly planar one, and the base is
// not analysed once more for whether the prism has a place at all (found by review: every prism
// ran the full face analysis, twice with eager evaluation).
TEST(WorkCounters, APrismsBaseIsClearedLikeAFace) {
  WorkScope scope;
  EXPECT_EQ(findings(kSquare + "prism a b c d 1\nprism a b c d -2\n"), Findings{});
  const WorkCounters w = scope.delta();
  EXPECT_EQ(w.faces_cleared, 2u);
  EXPECT_EQ(w.face_analyses, 0u);
}

TEST(WorkCounters, ColoursWithoutDumpOrQuery) {
  // Every kind of colour, used by materials: no evaluation unless a check needs one.
  const std::string text =
      "c r =\n\tcxy .64 .33\nc t =\n\tcct 3000\nc s =\n\tcspec 400 700 1 2 3 4\n"
      "c mix =\n\tcmix 1 r 1 t 1 s\nm x =\n\tc mix\n\trd .3\n\tc t\n\ted 5\n" +
      kSquare + "f a b c d\n";
  {
    WorkScope scope;
    EXPECT_EQ(findings(text), Findings{});
    EXPECT_EQ(scope.delta().color_evaluations, 0u);
    EXPECT_EQ(scope.delta().spectral_samples, 0u);
    EXPECT_EQ(scope.delta().tessellations, 0u);
  }
  {
    // The dump asks for every version's xy and sRGB: each colour is evaluated once, however
    // often it is shown (the mixture's operands are shown inside it too).
    Scene scene(text);
    const Model m = scene.analyze();
    (void)default_color()->numeric->result();  // shared by every model: maybe evaluated already
    WorkScope scope;
    const std::string dump = lint::dump_model(m);
    EXPECT_EQ(scope.delta().color_evaluations, 4u);  // r, t, s and mix
    (void)lint::dump_model(m);
    EXPECT_EQ(scope.delta().color_evaluations, 4u);
    EXPECT_NE(dump.find("\"cie_xy\""), std::string::npos);
  }
  {
    // Eager: everything evaluated while reading, the same findings.
    Options o;
    o.eager_numerics = true;
    WorkScope scope;
    EXPECT_EQ(findings(text, o), Findings{});
    EXPECT_EQ(scope.delta().color_evaluations, 4u);
  }
}

TEST(WorkCounters, CurvedPrimitivesAreNeverTessellated) {
  WorkScope scope;
  EXPECT_EQ(findings("v c =\n\tp 0 0 0\n\tn 0 0 1\nv d =\n\tp 0 0 1\nsph c 1\ncyl c 1 d\n"
                     "cone c 1 d 0.5\nring c 0.5 1\ntorus c 1 2\nxf -rz 10\nsph c 1\nxf\n"),
            Findings{});
  EXPECT_EQ(scope.delta().tessellations, 0u);
  EXPECT_EQ(scope.delta().faces_tessellated, 0u);
}

// ---- deferred and eager evaluation --------------------------------------------------------------

std::vector<fs::path> example_scenes() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(MGF_SOURCE_DIR) / "tests/examples"))
    if (e.path().extension() == ".mgf") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

Model analyze_disk(const fs::path& p, lint::DiskFileSource& disk, Options o) {
  std::string error;
  const LoadedFile* f = disk.load(p.string(), error);
  EXPECT_NE(f, nullptr) << error;
  o.main_key = f->key;
  return analyze(p.string(), f->text, disk, o);
}

// A scene with something for every numeric rule, for the comparisons below.
const std::string kHard =
    "c g =\n\tcxy 0.08 0.9\nc r =\n\tcxy .64 .33\nc b =\n\tcxy .15 .06\n"
    "c m =\n\tcmix 1 r -0.01 b\nc s =\n\tcspec 400 700 0 -0.2 1 0 0\nc t =\n\tcct 3e7\n"
    "m x =\n\tc g\n\trd .2\n\tc m\n\trs .1 0\n\tc s\n\ttd .1\n\tc t\n\ted 1\n"
    "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 1 1 0\nv d =\n\tp 0 1 0\n"
    "v c2 =\n\tp 1 1 0.01\nv e =\n\tp 2 0 0\nv a2 =\n\tp 0 0 0\nv n =\n\tp 0 0 1\n\tn 0 0 1\n"
    "v h1 =\n\tp .2 .2 0\nv h2 =\n\tp .4 .2 0\nv h3 =\n\tp .2 .4 0\nv h4 =\n\tp 3 3 0\n"
    "f a b c d\nf a b e\nf a b c2 d\nf a a2 b c\nfh a b c d - h1 h3 h2\nfh a b c d - h4 h1 h2\n"
    "prism a b c2 d 0.5\nsph n 0.25\ncyl a 0.1 n\ncone a 0.1 n 0.05\nring n 0.1 0.2\n"
    "torus n 0.1 0.2\n"
    "xf -rz 30 -t 1e15 0 0\nsph n 0.001\nf a b c d\nf a b c2 d\nxf\n"
    "xf -s 1e-200\nxf -rx 45 -s 1e-200\nsph n 1\nxf\nxf\n"
    "xf -mx -s 3 -t 1 2 3\nf a b c2 d\nring n 0.1 0.2\nprism a b e 1\nxf\n";

// Quadrilaterals around every threshold of MGF315 and MGF316 (off-plane distances and areas
// from far below to far above them, at several magnitudes and orientations): the cheap filter
// must never clear a face the full analysis would report.
std::string near_threshold_faces() {
  std::string text;
  int n = 0;
  for (double offset : {0.0, 1.0, 1e3, 1e6})
    for (double size : {1e-3, 1.0, 1e4})
      for (double lift : {0.0, 1e-7, 5e-7, 1e-6, 2e-6, 4e-6, 8e-6, 1e-4, 1e-2})
        for (double flat : {1.0, 1e-6, 1e-12, 1e-15}) {
          const double c = 0.6, s = 0.8;  // a rotation about z by ~53°
          auto p = [&](double x, double y, double z) {
            return fmt::format("\tp {:.17g} {:.17g} {:.17g}\n", offset + size * (c * x - s * y),
                               offset + size * (s * x + c * y), offset + size * z);
          };
          const std::string k = std::to_string(n++);
          text += "v a" + k + " =\n" + p(0, 0, 0) + "v b" + k + " =\n" + p(1, 0, 0) + "v c" + k +
                  " =\n" + p(1, flat, lift) + "v d" + k + " =\n" + p(0, flat, 0);
          text +=
              "f a" + k + " b" + k + " c" + k + " d" + k + "\nf a" + k + " b" + k + " c" + k + "\n";
        }
  return text;
}

TEST(Evaluation, DeferredAndEagerGiveIdenticalDiagnostics) {
  {
    Options eager;
    eager.eager_numerics = true;
    eager.max_findings_per_rule = 0;
    Options deferred;
    deferred.max_findings_per_rule = 0;
    const std::string faces = near_threshold_faces();
    numerics::WorkScope scope;
    const auto d = full(Scene(faces).analyze(deferred));
    const std::uint64_t filtered = scope.delta().face_analyses;
    const auto e = full(Scene(faces).analyze(eager));
    EXPECT_EQ(d, e);
    EXPECT_GT(d.size(), 100u);                                    // the set reaches the thresholds
    EXPECT_LT(filtered, scope.delta().face_analyses - filtered);  // and the filter clears some
  }
  Options eager;
  eager.eager_numerics = true;
  EXPECT_EQ(full(Scene(kHard).analyze()), full(Scene(kHard).analyze(eager)));
  EXPECT_GE(Scene(kHard).findings().size(), 12u);
  lint::DiskFileSource disk;
  for (const fs::path& p : example_scenes())
    EXPECT_EQ(full(analyze_disk(p, disk, {})), full(analyze_disk(p, disk, eager))) << p;
}

// ---- the face thread ----------------------------------------------------------------------------

// The counters of the checks themselves (what either thread does for the same faces).
std::vector<std::uint64_t> check_work(const WorkCounters& w) {
  return {w.face_analyses, w.faces_cleared, w.predicate_calls, w.exact_fallbacks, w.hole_splices};
}

// A large file's faces are checked on a second thread (Options::face_thread_bytes); the fold's
// own geometry findings in that file wait to be merged with the thread's. Every finding, message,
// cap, summary and the order of the diagnostics must be those of an inline run, and the checks'
// work is counted on the caller's thread either way.
TEST(FaceThread, FindsExactlyWhatAnInlineRunFinds) {
  // Faces that use vertices of an include read after the thread started (checked inline), of
  // a preload (known to the thread), faces inside the include (inline), transforms that close
  // while their faces are still queued, and enough of everything for the caps.
  const std::string part =
      "v q1 =\n\tp 0 0 0\nv q2 =\n\tp 1 0 0\nv q3 =\n\tp 1 1 0.2\nv q4 =\n\tp 0 1 0\n"
      "f q1 q2 q3 q4\nf q1 q2 q2 q3\n";
  // Enough faces for several of the thread's batches, so that it runs alongside the fold; faces
  // continued over two physical lines, with findings on each.
  std::string block;
  for (int i = 0; i < 600; ++i)
    block +=
        "f a b c2 d\nprism a b c2 d 0.5\nf lib1 lib2 lib3 lib4\nf q1 q2 q3 q4\n"
        "xf -t 1e15 0 0\nf a b c d\nsph n 0.001\nxf\nf a b e\nfh a b c d - h4 h1 h2\n"
        "f a b \\\n  c2 d\nf a b c \\\n\ta2\n";
  const std::string main_text = kHard + "i part.mgf\n" + block + "f a a2 b c\n" + kHard;
  const std::string lib =
      "v lib1 =\n\tp 0 0 0\nv lib2 =\n\tp 2 0 0\nv lib3 =\n\tp 2 2 0.5\nv lib4 =\n\tp 0 2 0\n";
  // Findings of the same rules before the first face (so the fold has stored some, or reached
  // the cap, before the thread starts).
  std::string before = "v n =\n\tp 0 0 0\n\tn 0 0 1\nxf -t 1e15 0 0\n";
  for (int i = 0; i < 5; ++i) before += "sph n 0.001\n";
  before += "xf\n";
  // Both halves of MGF313 in turn: the fold finds a name twice in a row, the checks two names
  // at one position; under a cap, which are listed depends on their order.
  std::string halves = "v a =\n\tp 0 0 0\nv a2 =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\n";
  for (int i = 0; i < 3; ++i) halves += "f a a2 b c\nf a a b c\n";
  // A transform whose scale underflows, left open: the fold's finding about the scale and the
  // one at the end of the file stand at the same place, in the order the fold made them.
  const std::string open_end = halves + "xf -s 1e-200\nxf -s 1e-200\nf a b c\n";
  const std::vector<std::string> scenes = {
      kHard, near_threshold_faces(), main_text, before + main_text, halves, open_end};
  // Findings past a cap that a filter hides (as the linter's suppressions do) are left out of
  // the count, and the summary moves past them: the thread keeps those it counts for the merge.
  struct EvenLines final : FindingFilter {
    bool may_hide(std::string_view, std::string_view) override { return true; }
    bool hides(std::string_view, std::string_view, RuleId, Range r) override {
      return r.start.line % 2 == 0;
    }
  } filter;
  for (const std::string& text : scenes)
    for (std::uint32_t cap : {0u, 1u, 3u, 1000u})
      for (int mode = 0; mode < 3; ++mode) {
        const bool eager = mode == 1;
        Scene scene(text);
        scene.add("part.mgf", part);
        scene.add("lib.mgf", lib);
        Options o;
        o.preload = {"lib.mgf"};
        o.max_findings_per_rule = cap;
        o.eager_numerics = eager;
        if (mode == 2) o.filter = &filter;
        o.face_thread_bytes = 0;
        (void)scene.analyze(o);  // once before counting: some tables are built on first use
        WorkScope inline_scope;
        const Model a = scene.analyze(o);
        const WorkCounters inline_work = inline_scope.delta();
        o.face_thread_bytes = 1;
        WorkScope thread_scope;
        const Model b = scene.analyze(o);
        const WorkCounters thread_work = thread_scope.delta();
        const std::string what = fmt::format("scene {} cap {} mode {}", text.size(), cap, mode);
        EXPECT_EQ(full(b), full(a)) << what;
        EXPECT_EQ(check_work(thread_work), check_work(inline_work)) << what;
        EXPECT_GT(b.stats.numbers_parsed, 0u) << what;
        EXPECT_GT(full(a).size(), cap == 1 ? 1u : 3u) << what;  // (one rule's under a cap of 1)
        // The comparison is of something: the faces went to the thread where there is a core
        // for it.
        EXPECT_EQ(a.stats.faces_threaded, 0u);
        if (b.stats.face_thread_refused) {
          EXPECT_EQ(b.stats.faces_threaded, 0u) << what;  // the system had no thread to give
        } else if (std::thread::hardware_concurrency() >= 2) {
          EXPECT_GT(b.stats.faces_threaded, 0u) << what;
        } else {
          EXPECT_EQ(b.stats.faces_threaded, 0u) << what;
        }
      }
  // The filter hides something there: counts past the cap differ from the unfiltered run's.
  {
    Scene scene(near_threshold_faces());
    Options o;
    o.max_findings_per_rule = 1;
    const std::vector<std::string> unfiltered = full(scene.analyze(o));
    o.filter = &filter;
    EXPECT_NE(full(scene.analyze(o)), unfiltered);
  }
  // The capped run of the big scene really has left-out findings summed up.
  Scene scene(main_text);
  scene.add("part.mgf", part);
  Options o;
  o.max_findings_per_rule = 3;
  o.face_thread_bytes = 1;
  const Model m = scene.analyze(o);
  std::size_t summaries = 0;
  for (const Diagnostic& d : m.diagnostics[m.main_file])
    summaries += d.message.find("more MGF") != std::string::npos;
  EXPECT_GE(summaries, 3u);
}

TEST(FaceThread, TheRealScenesFindTheSame) {
  std::vector<fs::path> files = example_scenes();
  const fs::path corpus = MGF_CORPUS_DIR;
  if (fs::exists(corpus))
    for (const auto& e : fs::recursive_directory_iterator(corpus))
      if (e.is_regular_file() && e.path().extension() == ".mgf") files.push_back(e.path());
  ASSERT_GT(files.size(), 5u);
  std::uint64_t faces_threaded = 0;
  bool refused = false;
  for (const fs::path& p : files) {
    lint::DiskFileSource disk;
    Options inline_run, threaded;
    inline_run.face_thread_bytes = 0;
    threaded.face_thread_bytes = 1;
    const Model b = analyze_disk(p, disk, threaded);
    EXPECT_EQ(full(b), full(analyze_disk(p, disk, inline_run))) << p;
    faces_threaded += b.stats.faces_threaded;
    refused |= b.stats.face_thread_refused;
  }
  // The corpus has thousands of faces; the example scenes a dozen.
  if (std::thread::hardware_concurrency() >= 2 && !refused) {
    EXPECT_GT(faces_threaded, fs::exists(corpus) ? 1000u : 0u);
  }
}

// ---- scale invariance ---------------------------------------------------------------------------

// The text with every coordinate, translation, radius and length multiplied by 2^e (exact for
// these magnitudes: only the exponent changes). Normals, angles, scale factors and counts stay.
std::string scaled(const std::string& text, int e) {
  std::istringstream in(text);
  std::string line, out;
  const std::regex number("[+-]?([0-9]+\\.?[0-9]*|\\.[0-9]+)([eE][+-]?[0-9]+)?");
  auto big = [&](const std::string& w) {
    if (!std::regex_match(w, number)) return w;
    return fmt::format("{:.17g}", std::ldexp(syntax::parse_float(w), e));
  };
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string x; words >> x;) w.push_back(x);
    if (w.empty()) {
      out += "\n";
      continue;
    }
    const std::string& k = w[0];
    auto scale_at = [&](std::initializer_list<std::size_t> at) {
      for (std::size_t i : at)
        if (i < w.size()) w[i] = big(w[i]);
    };
    if (k == "p") scale_at({1, 2, 3});
    if (k == "sph") scale_at({2});
    if (k == "cyl") scale_at({2});
    if (k == "cone") scale_at({2, 4});
    if (k == "ring" || k == "torus") scale_at({2, 3});
    if (k == "prism") scale_at({w.size() - 1});
    if (k == "xf" || k == "i")
      for (std::size_t i = 1; i + 3 < w.size(); ++i)
        if (w[i] == "-t") scale_at({i + 1, i + 2, i + 3});
    std::string joined;
    for (const std::string& x : w) joined += (joined.empty() ? "" : " ") + x;
    out += joined + "\n";
  }
  return out;
}

// Rule and line of every finding. Two rules are absolute by definition and excluded: MGF509
// (Radiance rounds |r| <= 1e-6 to zero, whatever the units).
std::vector<std::string> codes_and_lines(const Model& m) {
  std::vector<std::string> out;
  for (const Diagnostic& d : m.diagnostics[m.main_file])
    if (d.rule != RuleId::TinyDimension)
      out.push_back(fmt::format("{}@{}", rule_info(d.rule).code, d.range.start.line + 1));
  return out;
}

TEST(Evaluation, ScalingTheWholeFileBy2ToThePower300ChangesNothing) {
  std::vector<std::string> scenes = {kHard};
  for (const char* name : {"cube_room.mgf", "transforms.mgf"})
    scenes.push_back(
        test::read_file((fs::path(MGF_SOURCE_DIR) / "tests/examples" / name).string()));
  for (const std::string& text : scenes) {
    const auto expected = codes_and_lines(Scene(text).analyze());
    for (int e : {300, -300}) {
      const std::string s = scaled(text, e);
      EXPECT_EQ(codes_and_lines(Scene(s).analyze()), expected) << "2^" << e << "\n" << s;
    }
  }
}

// ---- no NaN or infinity -------------------------------------------------------------------------

TEST(Evaluation, NoNanOrInfinityInMessagesOrDumps) {
  const std::vector<std::string> hostile = {
      kHard,
      "v a =\n\tp 1.7e308 1.7e308 1.7e308\n\tn 1e308 1e308 1e308\nv b =\n\tp -1.7e308 0 0\n"
      "v c =\n\tp 0 -1.7e308 1e-300\nf a b c\nsph a 1.7e308\ncyl a 1e308 b\ncone a 1e308 b 1e-308\n"
      "ring a 1e-308 1e308\ntorus a 1e-308 1e308\nprism a b c 1.7e308\nfh a b c - a b c\n",
      "v a =\n\tp 1e300 0 0\nxf -s 1e300 -t 1e308 1e308 1e308\nsph a 1e300\nf a a a\nxf\n"
      "xf -i 1000 -s 1e10 -rz 1e300\nsph a 1\nxf\nxf -a 1000000 -s 1e-300 -a 1000000 -s 1e300\n"
      "sph a 1\nxf\n",
      "c a =\n\tcxy 1e-300 1e-300\nc b =\n\tcspec 360 830 1e308 -1e308 1e308\nc c =\n\tcct 1e308\n"
      "c d =\n\tcmix 1e308 a -1e308 b 1e308 c\nc e =\n\tcmix 1e-300 a 1e-300 d\nc f =\n"
      "\tcspec 1 1e300 1 1\nc g =\n\tcct 1e-300\nc h =\n\tcxy 0.999999999 1e-300\n"
      "m x =\n\tc a\n\trd .1\n\tc d\n\trs .1 0\n\tc e\n\ttd .1\n\tc f\n\ted 1\n\tc g\n\tts .1 "
      "0\n\tc h\n"
      "\trd .2\n",
  };
  EXPECT_TRUE(has_non_finite_word("x: inf,"));
  EXPECT_TRUE(has_non_finite_word("\"nan\""));
  EXPECT_FALSE(has_non_finite_word("sent to infinity"));
  for (const std::string& text : hostile) {
    Scene scene(text);
    const Model m = scene.analyze();
    for (const auto& list : m.diagnostics)
      for (const Diagnostic& d : list) EXPECT_FALSE(has_non_finite_word(d.message)) << d.message;
    const std::string dump = lint::dump_model(m);
    EXPECT_FALSE(has_non_finite_word(dump)) << dump;
    EXPECT_TRUE(nlohmann::json::accept(dump));
  }
}

// ---- includes: replaying a summary under another world ------------------------------------------

TEST(Replay, SummariesRespectTheWorldTheyWereRecordedIn) {
  const std::string needle = "v o =\n\tp 0 0 0\nsph o 0.001\n";
  auto both = [&](const std::string& main) {
    Scene s(main);
    s.add("needle.mgf", needle);
    Options off;
    off.memoize_includes = false;
    const Model a = s.analyze(), b = s.analyze(off);
    EXPECT_EQ(full(a), full(b)) << main;
    return a;
  };
  // Harmless worlds: replayed.
  EXPECT_GT(both("i needle.mgf\ni needle.mgf -t 1 0 0\ni needle.mgf -rz 30 -s 2\n")
                .stats.includes_replayed,
            0u);
  // A world where the needle collapses: read again, and the finding is made.
  const Model far = both("i needle.mgf\ni needle.mgf -t 1e15 0 0\ni needle.mgf\n");
  EXPECT_EQ(test::findings_of(far), (Findings{"needle.mgf|MGF317@3:1"}));
  // ... and one where the include's own transform underflows with the enclosing one.
  const Model tiny = both("xf -s 1e-200\ni needle.mgf\ni needle.mgf -s 1e-200\nxf\n");
  EXPECT_EQ(test::findings_of(tiny), (Findings{"MGF314@3:1"}));
}

}  // namespace
}  // namespace mgf::model
