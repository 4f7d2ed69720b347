// Per-entity syntax checks: every entity with too few, exactly enough and too many arguments and
// with wrong argument types. The expectations are written by hand from REFERENCE.md §2.2–2.3,
// independently of the entity table the checker uses.
#include "grammar/syntax/line_check.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include "grammar/entities.hpp"
#include "tests/support/diagnostics_matchers.hpp"

namespace mgf::syntax {
namespace {

using test::syntax_diagnostics;
using test::syntax_findings;

struct EntityCase {
  const char* keyword;
  const char* valid;                       // exactly right
  const char* too_few;                     // one argument short; nullptr if none can be short
  const char* too_many;                    // one argument over; nullptr if unbounded
  const char* wrong_type;                  // a type error
  std::vector<std::string> type_findings;  // what wrong_type reports
  bool bare_valid = false;                 // the keyword alone is a complete entity
};

// Column numbers below are 1-based byte columns of the offending word.
const EntityCase kCases[] = {
    {"#", "# anything at all 1 2 3 = -", nullptr, nullptr, nullptr, {}, true},
    {"o", "o chair.leg", nullptr, "o a b", "o 1x", {"MGF104@1:3"}, true},
    {"xf", "xf -t 1 2 3 -rz 90", "xf -t 1 2", "xf -t 1 2 3 4", "xf -t 1 x 3", {"MGF105@1:9"}, true},
    {"i", "i lib/tile.mgf -t 5 0 0", "i", nullptr, "i lib/tile.mgf -rx", {"MGF105@1:16"}},
    {"ies", "ies lamp.ies -m 2.5 -rz 90", "ies", nullptr, "ies lamp.ies -m x", {"MGF105@1:17"}},
    {"c", "c red = base", nullptr, "c red = base x", "c red x", {"MGF103@1:7"}, true},
    {"m", "m paint = base", nullptr, "m paint = base x", "m 2paint =", {"MGF104@1:3"}, true},
    {"v", "v a = b", nullptr, "v a = b c", "v a = 1", {"MGF103@1:7"}, true},
    {"cxy", "cxy .3 .3", "cxy .3", "cxy .3 .3 .3", "cxy .3 y", {"MGF103@1:8"}},
    {"cspec",
     "cspec 380 780 1 2",
     "cspec 380 780 1",
     nullptr,
     "cspec 380 780 1 x",
     {"MGF103@1:17"}},
    {"cct", "cct 2856", "cct", "cct 2856 1", "cct hot", {"MGF103@1:5"}},
    {"cmix",
     "cmix .5 a .5 b",
     "cmix .5 a .5",
     "cmix .5 a .5 b 1",
     "cmix a .5 b .5",
     {"MGF103@1:6", "MGF103@1:8", "MGF103@1:11", "MGF103@1:13"}},
    {"sides", "sides 1", "sides", "sides 1 2", "sides 1.0", {"MGF103@1:7"}},
    {"rd", "rd .5", "rd", "rd .5 .5", "rd 0,5", {"MGF103@1:4"}},
    {"td", "td .1", "td", "td .1 .1", "td x", {"MGF103@1:4"}},
    {"ed", "ed 100", "ed", "ed 100 1", "ed 1d2", {"MGF103@1:4"}},
    {"rs", "rs .04 .05", "rs .04", "rs .04 .05 1", "rs .04 rough", {"MGF103@1:8"}},
    {"ts", "ts .8 0", "ts .8", "ts .8 0 0", "ts inf 0", {"MGF103@1:4"}},
    {"ir", "ir 1.5 0", "ir 1.5", "ir 1.5 0 0", "ir 1.5 0x1", {"MGF103@1:8"}},
    {"p", "p 1 -2 +.25e1", "p 1 2", "p 1 2 3 4", "p 1 2 nan", {"MGF103@1:7"}},
    {"n", "n 0 0 1", "n 0 0", "n 0 0 1 0", "n 0 0 z", {"MGF103@1:7"}},
    {"f", "f a b c", "f a b", nullptr, "f a b 3", {"MGF103@1:7"}},
    {"fh", "fh a b c d - e f g", "fh a b", nullptr, "fh a b c - d e", {"MGF106@1:10"}},
    {"sph", "sph c 0.5", "sph c", "sph c 0.5 1", "sph 0.5 c", {"MGF103@1:5", "MGF103@1:9"}},
    {"cyl", "cyl a 1 b", "cyl a 1", "cyl a 1 b c", "cyl a b 1", {"MGF103@1:7", "MGF103@1:9"}},
    {"cone", "cone a 1 b 0", "cone a 1 b", "cone a 1 b 0 1", "cone a 1 b zero", {"MGF103@1:12"}},
    {"prism", "prism a b c 1", "prism a b 1", nullptr, "prism a b c x", {"MGF103@1:13"}},
    {"ring", "ring c 0 1", "ring c 0", "ring c 0 1 2", "ring c 0 big", {"MGF103@1:10"}},
    {"torus",
     "torus c 1 2",
     "torus c 1",
     "torus c 1 2 3",
     "torus 1 c 2",
     {"MGF103@1:7", "MGF103@1:9"}},
};

TEST(LineCheck, TableCoversEveryEntity) {
  std::set<std::string> covered;
  for (const EntityCase& c : kCases) covered.insert(c.keyword);
  for (const EntitySpec& s : entity_table())
    EXPECT_TRUE(covered.count(std::string(s.keyword))) << s.keyword;
  EXPECT_EQ(covered.size(), entity_table().size());
}

// xf's operands are transform words: their count errors are malformed transforms.
std::string count_code(const EntityCase& c) {
  return std::string(c.keyword) == "xf" ? "MGF105" : "MGF102";
}

TEST(LineCheck, ExactlyRightIsClean) {
  for (const EntityCase& c : kCases) EXPECT_CLEAN(c.valid);
}

TEST(LineCheck, OneShortIsAnArgumentCountError) {
  for (const EntityCase& c : kCases) {
    if (!c.too_few) continue;  // nothing of it is required
    const auto f = syntax_findings(c.too_few);
    ASSERT_EQ(f.size(), 1u) << c.too_few;
    EXPECT_TRUE(f[0].starts_with(count_code(c))) << c.too_few << " gave " << f[0];
  }
}

TEST(LineCheck, OneOverIsAnArgumentCountError) {
  for (const EntityCase& c : kCases) {
    if (!c.too_many) continue;  // takes any number of arguments
    const auto f = syntax_findings(c.too_many);
    ASSERT_EQ(f.size(), 1u) << c.too_many;
    EXPECT_TRUE(f[0].starts_with(count_code(c))) << c.too_many << " gave " << f[0];
  }
}

TEST(LineCheck, WrongTypeIsReportedAtTheWord) {
  for (const EntityCase& c : kCases) {
    if (c.wrong_type) {
      EXPECT_EQ(syntax_findings(c.wrong_type), c.type_findings) << c.wrong_type;
    }
  }
}

TEST(LineCheck, KeywordAlone) {
  for (const EntityCase& c : kCases) {
    const auto f = syntax_findings(c.keyword);
    if (c.bare_valid)
      EXPECT_TRUE(f.empty()) << c.keyword << " alone is valid";
    else
      EXPECT_EQ(f, (std::vector<std::string>{"MGF102@1:1"})) << c.keyword;
  }
}

// ---- messages -----------------------------------------------------------------------------------

TEST(LineCheck, CountMessagesNameTheUsage) {
  const auto d = syntax_diagnostics("p 0 0\n");
  EXPECT_EQ(test::message_of(d, "MGF102"), "`p` takes 3 arguments (usage: p x y z); found 2");
}

TEST(LineCheck, TrailingCommentIsExplained) {
  const auto d = syntax_diagnostics("p 0 0 0 # corner\n");
  EXPECT_EQ(test::findings(d), (std::vector<std::string>{"MGF102@1:9"}));
  EXPECT_NE(test::message_of(d, "MGF102").find("no trailing comments"), std::string::npos);
}

TEST(LineCheck, OddCmixIsAGroupingError) {
  const auto d = syntax_diagnostics("cmix 1 a 2 b 3\n");
  EXPECT_EQ(test::message_of(d, "MGF102"),
            "`cmix` takes its arguments in groups of 2 (usage: cmix w1 c1 w2 c2 "
            "...); found 5");
}

TEST(LineCheck, NumberHints) {
  struct Case {
    const char* line;
    const char* hint;
  };
  for (const Case c :
       {Case{"rd 0,5", "decimal separator"}, Case{"rd 0x1", "hexadecimal"},
        Case{"rd inf", "infinities"}, Case{"rd -NaN", "infinities"},
        Case{"rd 1d-1", "exponent is written with `e`"}, Case{"rd 1e", "exponent has no digits"},
        Case{"rd 1e+", "exponent has no digits"}}) {
    const auto d = syntax_diagnostics(c.line);
    EXPECT_NE(test::message_of(d, "MGF103").find(c.hint), std::string::npos) << c.line;
  }
}

TEST(LineCheck, IllegalNames) {
  struct Case {
    const char* line;
    const char* problem;
  };
  for (const Case c :
       {Case{"v 1st =", "not a digit"}, Case{"m _ =", "after its leading underscores"},
        Case{"c _1 =", "not a digit"}, Case{"o -a", "start with a letter"},
        Case{"v caf\xc3\xa9 =", "must be ASCII"}, Case{"c = =", "start with a letter"}}) {
    const auto d = syntax_diagnostics(c.line);
    EXPECT_NE(test::message_of(d, "MGF104").find(c.problem), std::string::npos) << c.line;
  }
}

// `c red=` is the select form with the (legal) name `red=`; `c a b` needs `=`.
TEST(LineCheck, EqualsMustBeASeparateWord) {
  EXPECT_CLEAN("c red=");
  EXPECT_FINDINGS("c a b", "MGF103@1:5");
  EXPECT_FINDINGS("c a =b", "MGF103@1:5");
  EXPECT_NE(test::message_of(syntax_diagnostics("c a =b"), "MGF103").find("blank after"),
            std::string::npos);
}

TEST(LineCheck, UnknownEntitiesSuggestKeywords) {
  struct Case {
    const char* line;
    const char* suggestion;
  };
  for (const Case c : {Case{"Sph a 1", "`sph`"}, Case{"F a b c", "`f`"},
                       Case{"sphere a 1", "`sph`"}, Case{"cylinder a 1 b", "`cyl`"},
                       Case{"xform -t 1 0 0", "`xf`"}, Case{"torsu c 1 2", "`torus`"},
                       Case{"cmx 1 a 1 b", "`cmix`"}, Case{"RING c 0 1", "`ring`"}}) {
    const auto d = syntax_diagnostics(c.line);
    EXPECT_NE(test::message_of(d, "MGF101").find(std::string("did you mean ") + c.suggestion),
              std::string::npos)
        << c.line;
  }
  EXPECT_EQ(test::message_of(syntax_diagnostics("qqq 1"), "MGF101"), "unknown entity `qqq`");
}

TEST(LineCheck, NumberAsKeywordSuggestsMissingP) {
  const auto d = syntax_diagnostics("v l_1 =\n\t0 0 0\n");
  EXPECT_EQ(test::findings(d), (std::vector<std::string>{"MGF101@2:2"}));
  EXPECT_NE(test::message_of(d, "MGF101").find("`p 0 0 0`"), std::string::npos);
}

TEST(LineCheck, PathAsKeyword) {
  const auto d = syntax_diagnostics("/usr/people/x/room.rad\n");
  EXPECT_NE(test::message_of(d, "MGF101").find("file path"), std::string::npos);
}

TEST(LineCheck, HashWordIsNotAComment) {
  const auto d = syntax_diagnostics("#reception\n");
  ASSERT_EQ(test::findings(d), (std::vector<std::string>{"MGF114@1:1"}));
  ASSERT_EQ(d[0].fix.size(), 1u);
  EXPECT_EQ(d[0].fix[0].text, " ");
  EXPECT_EQ(d[0].fix[0].range.start.offset, 1u);
  EXPECT_CLEAN("#\n# \n#\tx\n");
}

TEST(LineCheck, FaceHoleContours) {
  EXPECT_CLEAN("fh a b c - d e f - g h i");
  EXPECT_FINDINGS("fh a b - a b c", "MGF106@1:4");
  EXPECT_FINDINGS("fh a b c - a d", "MGF106@1:10");
  EXPECT_FINDINGS("fh a b c -", "MGF116@1:10");
  EXPECT_FINDINGS("fh a b c - - d e f", "MGF116@1:10");
  EXPECT_FINDINGS("fh - a b c", "MGF106@1:4");
  EXPECT_FINDINGS("fh a b c -x d e f", "MGF103@1:10");
  EXPECT_FINDINGS("fh a b c - d e 1", "MGF103@1:16");
}

TEST(LineCheck, IntegerArgumentsMustFit) {
  EXPECT_FINDINGS("sides 99999999999", "MGF113@1:7");
  EXPECT_FINDINGS("xf -i 2147483648 -rz 1", "MGF113@1:7");
  EXPECT_CLEAN("xf -i 2147483647 -rz 1");
}

TEST(LineCheck, NumberRangeFindings) {
  EXPECT_FINDINGS("p 1e999 -1e400 1", "MGF110@1:3", "MGF110@1:9");
  EXPECT_FINDINGS("rd 1e-400", "MGF111@1:4");
  EXPECT_FINDINGS("xf -t 4e-320 0 0", "MGF112@1:7");
  EXPECT_FINDINGS("xf -rz 1e999", "MGF110@1:8");
}

TEST(LineCheck, WordLimit) {
  std::string f = "f";
  for (int i = 0; i < 1022; ++i) f += " a";
  EXPECT_CLEAN(f);  // 1023 words
  const auto d = syntax_diagnostics(f + " a");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].rule, RuleId::TooManyWords);
  std::string comment = "#";
  for (int i = 0; i < 1023; ++i) comment += " w";
  EXPECT_EQ(test::findings(syntax_diagnostics(comment)).size(), 1u) << "comments count too";
}

TEST(LineCheck, SuggestEntityIsConservative) {
  EXPECT_EQ(suggest_entity("FH"), Entity::FaceHoles);
  EXPECT_EQ(suggest_entity("prisms"), Entity::Prism);
  EXPECT_FALSE(suggest_entity("zzzzzz"));
  EXPECT_FALSE(suggest_entity("q"));
  EXPECT_FALSE(suggest_entity(""));
  // The English words of the one-letter keywords.
  EXPECT_EQ(suggest_entity("vertex"), Entity::Vertex);
  EXPECT_EQ(suggest_entity("Color"), Entity::Color);
  EXPECT_EQ(suggest_entity("colour"), Entity::Color);
  EXPECT_EQ(suggest_entity("include"), Entity::Include);
  EXPECT_EQ(suggest_entity("face"), Entity::Face);
  EXPECT_EQ(suggest_entity("material"), Entity::Material);
  EXPECT_EQ(suggest_entity("transform"), Entity::Transform);
}

TEST(LineCheck, AByteOrderMarkIsNamed) {
  // Radiance reads the mark as part of the first keyword: one finding that says so, and no
  // separate non-ASCII note for the invisible bytes.
  const auto d = syntax_diagnostics("\xEF\xBB\xBFv a =\n\tp 0 0 0\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].rule, RuleId::UnknownEntity);
  EXPECT_EQ(d[0].range.start.offset, 0u);
  EXPECT_EQ(d[0].range.end.offset, 4u);
  EXPECT_EQ(d[0].message,
            "the file begins with a UTF-8 byte-order mark, which Radiance's parser reads as part "
            "of the keyword `v`: the line is an unknown entity and is skipped (save the file "
            "without a byte-order mark)");
  EXPECT_EQ(test::findings(syntax_diagnostics("\xEF\xBB\xBF\n")),
            (std::vector<std::string>{"MGF101@1:1"}));
  // Another non-ASCII character at the start is no mark: its note stays.
  EXPECT_EQ(test::findings(syntax_diagnostics("\xC3\xA9t 1\n")),
            (std::vector<std::string>{"MGF101@1:1", "MGF504@1:1"}));
  // Elsewhere the same bytes are an ordinary zero-width no-break space.
  EXPECT_EQ(test::findings(syntax_diagnostics("# a\n\xEF\xBB\xBFv a =\n")),
            (std::vector<std::string>{"MGF101@2:1", "MGF504@2:1"}));
}

// A dry run (null output) counts exactly the errors a real run reports.
TEST(LineCheck, DryRunCountsTheSameErrors) {
  for (const char* text : {"p 0 0", "sph 0.5 c", "xf -t 1 -rxx", "cmix a 1 b", "v 1x = 2", "f a b",
                           "fh a - b", "rd 1e999", "p 1 2 3"}) {
    Scanner s(text);
    LogicalLine l;
    ASSERT_TRUE(s.next(l));
    std::vector<Diagnostic> out;
    const SyntaxLine real = check_line(l, text, &out);
    const SyntaxLine dry = check_line(l, text, nullptr);
    EXPECT_EQ(real.errors, dry.errors) << text;
    std::size_t errors = 0;
    for (const Diagnostic& d : out) errors += d.severity == Severity::Error;
    EXPECT_EQ(real.errors, errors) << text;
  }
}

// The shortcut for clean lines (detail::clean_verdict) against the full check: every line it
// decides must be one the full check finds nothing in, with the same entity; over every case of
// the table above (valid, short, long, mistyped), lines with the limits and flags it must leave
// alone, and every line of the corpus and of the bundled examples. It must also decide the
// common lines, or the check_line() fast path would be tested on nothing.
TEST(LineCheck, CleanVerdictOnlyDecidesCleanLines) {
  std::size_t decided = 0, lines = 0;
  auto check_text = [&](std::string_view text, const std::string& where) {
    Scanner s(text);
    LogicalLine l;
    while (s.next(l)) {
      ++lines;
      const std::optional<Entity> clean = detail::clean_verdict(l, text);
      if (!clean) continue;
      ++decided;
      std::vector<Diagnostic> out;
      const SyntaxLine full = detail::check_line_in_full(l, text, &out);
      ASSERT_TRUE(out.empty() && full.errors == 0 && full.entity == *clean)
          << where << ": `" << text.substr(l.begin, l.end - l.begin) << "`";
    }
  };
  for (const EntityCase& c : kCases)
    for (const char* t : {c.valid, c.too_few, c.too_many, c.wrong_type})
      if (t) check_text(t, c.keyword);
  for (const char* t : {"p 1 2 3\\\n",
                        "p 1 2 3 \\\n4",
                        "f a b c\r\n",
                        "p 1 2 1e999",
                        "p 1 2 4e-320",
                        "p 1 2 1e-400",
                        "v a = =",
                        "v = = a",
                        "v a b c d",
                        "f a\x01 b c",
                        "f a b \xc3\xa9",
                        "sides 1",
                        "f _a b c",
                        "f a b -",
                        "cmix .5 a .5",
                        "cmix 1 a 1 b",
                        "m m = m",
                        "c c",
                        "v",
                        "o a",
                        "xf",
                        "i x.mgf",
                        "# c",
                        "f a b c\\ \n",
                        "sph a 1\\"})
    check_text(t, "edge");
  check_text(std::string("p 1 2 3 ") + std::string(5000, ' ') + "\n", "long line");
  check_text(
      "f" + std::string(2000, ' ') +
          [] {
            std::string s;
            for (int i = 0; i < 1100; ++i) s += " v";
            return s;
          }(),
      "many words");
  const std::size_t edge_decided = decided;
  EXPECT_GT(edge_decided, 20u);
  namespace fs = std::filesystem;
  for (const char* dir : {MGF_CORPUS_DIR, MGF_SOURCE_DIR "/tests/examples"}) {
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::recursive_directory_iterator(dir))
      if (e.path().extension() == ".mgf") {
        std::ifstream in(e.path(), std::ios::binary);
        const std::string text((std::istreambuf_iterator<char>(in)), {});
        check_text(text, e.path().string());
      }
  }
  EXPECT_GT(decided, edge_decided);
}

// MGF114's fix is withheld where the line Radiance's parser reads (on through lone CRs, to a LF)
// would grow too long. That line is remembered between calls; it must follow the text: the same
// buffer changed in place (same address, same size) gets the new verdict.
TEST(LineCheck, RadiancesLineFollowsTheText) {
  const auto fixable = [](std::string_view text) {
    std::vector<Diagnostic> out;
    check_syntax(text, out);
    std::vector<bool> r;
    for (const Diagnostic& d : out)
      if (d.rule == RuleId::CommentNeedsSpace) r.push_back(!d.fix.empty());
    return r;
  };
  // 2000 `#w` lines joined by lone CRs: a 6000-byte line to Radiance, so no fix anywhere.
  std::string buf;
  for (int i = 0; i < 2000; ++i) buf += "#w\r";
  buf += "\n";
  const char* const address = buf.data();
  EXPECT_EQ(fixable(buf), std::vector<bool>(2000, false));
  // Every 100th CR made a LF: lines of 300 bytes, every blank fits.
  for (std::size_t i = 299; i < buf.size(); i += 300) buf[i] = '\n';
  ASSERT_EQ(buf.data(), address);
  EXPECT_EQ(fixable(buf), std::vector<bool>(2000, true));
  // And back, in place again.
  for (std::size_t i = 299; i + 1 < buf.size(); i += 300) buf[i] = '\r';
  EXPECT_EQ(fixable(buf), std::vector<bool>(2000, false));
  // At the limit: 4094 bytes with the blank would be 4095; one byte fewer fits. And words: 1023
  // across the CRs leave no room for one more.
  const std::string at_limit = "#" + std::string(2000, 'a') + "\r#" + std::string(2090, 'b') + "\n";
  EXPECT_EQ(fixable(at_limit), (std::vector<bool>{false, false}));
  const std::string under = "#" + std::string(2000, 'a') + "\r#" + std::string(2089, 'b') + "\n";
  EXPECT_EQ(fixable(under), (std::vector<bool>{true, true}));
  std::string words;
  for (int i = 0; i < 1022; ++i) words += "#w\r";
  EXPECT_EQ(fixable(words + "\n"), std::vector<bool>(1022, true)) << "1022 words + 1";
  EXPECT_EQ(fixable(words + "#w\n"), std::vector<bool>(1023, false)) << "1023 words + 1";
}

TEST(LineCheck, UsableOnlyWithoutErrors) {
  const char* text = "sph c 1\nsph c\n# x\nzz\n";
  Scanner s(text);
  LogicalLine l;
  std::vector<bool> usable;
  while (s.next(l)) usable.push_back(check_line(l, text, nullptr).usable());
  EXPECT_EQ(usable, (std::vector<bool>{true, false, true, false}));
}

}  // namespace
}  // namespace mgf::syntax
