// Trailing blanks, the configured line-end style, and the fix data of cr-line-end.
#include "lint/text_rules.hpp"

#include <gtest/gtest.h>

#include "grammar/syntax/line_check.hpp"
#include "lint/fix.hpp"
#include "tests/lint/lint_fixture.hpp"
#include "tests/support/diagnostics_matchers.hpp"

namespace mgf::lint {
namespace {

using test::Findings;

Findings text_findings(std::string_view text, LineEnds style = LineEnds::Any) {
  std::vector<Diagnostic> d;
  check_text(text, style, d);
  sort_findings(d);
  Findings f;
  for (const Diagnostic& x : d)
    f.push_back(std::string(rule_info(x.rule).code) + "@" + std::to_string(x.range.start.line + 1) +
                ":" + std::to_string(x.range.start.column + 1));
  return f;
}

TEST(TrailingWhitespace, EveryKindOfBlankBeforeEveryKindOfLineEnd) {
  EXPECT_EQ(text_findings("p 0 0 0 \nf a b c\t\r\n# x\f\v\r\nsph a 1  "),
            (Findings{"MGF603@1:8", "MGF603@2:8", "MGF603@3:4", "MGF603@4:8"}));
  EXPECT_EQ(text_findings("p 0 0 0\n   \n\n"), (Findings{"MGF603@2:1"}));
  EXPECT_EQ(text_findings(""), (Findings{}));
}

TEST(TrailingWhitespace, BlanksAfterABackslashAreLeftToStrayBackslash) {
  EXPECT_EQ(text_findings("cspec 380 780 1 \\  \n 2\n"), (Findings{}));
  EXPECT_EQ(text_findings("cspec 380 780 1 \\\n 2 \n"), (Findings{"MGF603@2:3"}));
}

TEST(TrailingWhitespace, TheFindingCoversTheBlanksAndItsFixDeletesThem) {
  std::vector<Diagnostic> d;
  check_text("p 0 0 0 \t\n", LineEnds::Any, d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].message, "2 trailing blanks at the end of the line");
  EXPECT_EQ(d[0].range.start.offset, 7u);
  EXPECT_EQ(d[0].range.end.offset, 9u);
  ASSERT_EQ(d[0].fix.size(), 1u);
  EXPECT_EQ(d[0].fix[0].range, d[0].range);
  EXPECT_EQ(d[0].fix[0].text, "");
}

TEST(TrailingWhitespace, PastTheCapOneFindingCountsTheRestAndFixesThemAll) {
  const std::string text = "a \nb\nc \t\nd \ne \nf\ng \n";  // five lines end in blanks
  std::vector<Diagnostic> d;
  check_text(text, LineEnds::Any, d, 2);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[1].message, "2 trailing blanks at the end of the line");
  EXPECT_EQ(d[2].range.start.line, 3u) << "the summary stands at the first line left out";
  EXPECT_EQ(d[2].message,
            "3 more MGF603 findings in this file are not listed, from here on (the first 2 are); "
            "this one's fix removes the trailing blanks of all of them");
  ASSERT_EQ(d[2].fix.size(), 3u);
  EXPECT_EQ(d[2].unlisted, 2u) << "it stands for three lines";
  std::string fixed;
  EXPECT_EQ(apply_fixes(text, d, fixed), 3u);
  EXPECT_EQ(fixed, "a\nb\nc\nd\ne\nf\ng\n");
  // At the cap all are listed; 0 lists every one; the default is a thousand.
  d.clear();
  check_text(text, LineEnds::Any, d, 5);
  EXPECT_EQ(d.size(), 5u);
  d.clear();
  check_text(text, LineEnds::Any, d, 0);
  EXPECT_EQ(d.size(), 5u);
  std::string many;
  for (int i = 0; i < 1500; ++i) many += "p 0 0 0 \n";
  d.clear();
  check_text(many, LineEnds::Any, d);
  ASSERT_EQ(d.size(), 1001u);
  EXPECT_EQ(d.back().fix.size(), 500u);
}

TEST(LineEndStyle, OnlyWhenConfigured) {
  EXPECT_EQ(text_findings("a\r\nb\rc\n"), (Findings{}));
  EXPECT_EQ(text_findings("a\nb\n", LineEnds::Lf), (Findings{}));
  EXPECT_EQ(text_findings("a\r\nb\r\n", LineEnds::CrLf), (Findings{}));
}

TEST(LineEndStyle, OneFindingAtTheFirstOtherLineEndWithEveryEditInItsFix) {
  std::vector<Diagnostic> d;
  check_text("a\nb\r\nc\r1\r\ne", LineEnds::Lf, d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].rule, RuleId::LineEndStyle);
  EXPECT_EQ(d[0].range.start.line, 1u);
  EXPECT_EQ(d[0].range.start.column, 1u);
  EXPECT_EQ(d[0].message, "3 line ends do not match the configured style LF (2 CR LF, 1 CR)");
  ASSERT_EQ(d[0].fix.size(), 3u);
  EXPECT_EQ(d[0].fix[0].range.start.offset, 3u);
  EXPECT_EQ(d[0].fix[0].range.end.offset, 5u);
  EXPECT_EQ(d[0].fix[0].text, "\n");
  EXPECT_EQ(d[0].fix[1].range.start.offset, 6u);
  EXPECT_EQ(d[0].fix[1].range.end.offset, 7u);
}

// A lone CR among LF ends is a blank to Radiance's parser: where it accepts the line so read, a
// line end would split it, and the style's fix leaves the CR, as MGF501's does (found by review:
// `sph a` CR `1` became `sph a` and `1`, two errors, from a line Radiance reads as `sph a 1`).
TEST(LineEndStyle, LeavesALoneCrThatRadianceReadsAsABlank) {
  for (const LineEnds style : {LineEnds::Lf, LineEnds::CrLf}) {
    const std::string text = style == LineEnds::Lf ? "v a =\n\tp 0 0 0\nsph a\r1\nc\r1\n"
                                                   : "v a =\r\n\tp 0 0 0\r\nsph a\r1\r\nc\r1\r\n";
    std::vector<Diagnostic> d;
    check_text(text, style, d);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].rule, RuleId::LineEndStyle);
    // The CR of `c` CR `1` is fixed: Radiance reads `c 1`, an error, either way.
    ASSERT_EQ(d[0].fix.size(), 1u);
    EXPECT_EQ(text.substr(d[0].fix[0].range.start.offset - 1, 2), "c\r");
    EXPECT_NE(d[0].message.find("; the fix leaves 1 lone CR, where a line end would split what "
                                "Radiance's parser reads as one line"),
              std::string::npos)
        << d[0].message;
  }
}

TEST(LineEndStyle, CrLfKeepsLfOnContinuations) {
  std::vector<Diagnostic> d;
  check_text("cspec 380 780 1 \\\n 2\nsph a 1\n", LineEnds::CrLf, d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].message,
            "2 line ends do not match the configured style CR LF (2 LF); continuation lines "
            "keep LF");
  ASSERT_EQ(d[0].fix.size(), 2u);
  EXPECT_EQ(d[0].fix[0].range.start.offset, 20u);  // after " 2", not after the backslash
  EXPECT_EQ(d[0].fix[0].text, "\r\n");
  // A CR LF continuation is crlf-continuation's business, not this rule's.
  EXPECT_EQ(text_findings("a \\\r\n b\r\n", LineEnds::CrLf), (Findings{}));
}

TEST(LineEndStyle, LfLeavesACommentsCrLfContinuation) {
  // `# note \` CR LF: Radiance reads the next line as an entity; LF would join it to the
  // comment. MGF502 reports it (with no fix); the style's fix leaves it, and so does its count.
  std::vector<Diagnostic> d;
  check_text("v a =\r\n  # note \\\r\nsph a 1\r\np 1 \\\r\n2 3\r\n", LineEnds::Lf, d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].message, "4 line ends do not match the configured style LF (4 CR LF)");
  std::vector<std::uint32_t> starts;
  for (const TextEdit& e : d[0].fix) starts.push_back(e.range.start.offset);
  EXPECT_EQ(starts, (std::vector<std::uint32_t>{5, 26, 33, 38}));  // not 17, the comment's
}

TEST(CrLineEndFix, EveryLoneCrBecomesLf) {
  std::vector<Diagnostic> d{make_diagnostic(RuleId::CrLineEnd, {}, "x")};
  add_text_fixes("a\rb\rc\r", d);  // no LF: Radiance's parser reads one line, and rejects it
  ASSERT_EQ(d[0].fix.size(), 3u);
  EXPECT_EQ(d[0].fix[0].range.start.offset, 1u);
  EXPECT_EQ(d[0].fix[2].range.start.offset, 5u);
  EXPECT_EQ(d[0].fix[2].text, "\n");
}

// Among LF line ends Radiance's parser reads a lone CR as a blank: where it accepts the line so
// read, LF may replace a CR only where that keeps the line as it is (words on one side of the CR
// at most, no backslash before it); where it rejects the line anyway, every CR becomes LF.
TEST(CrLineEndFix, AmongLfEndsOnlyWhereRadiancesLineStaysWhole) {
  const std::string text = "p 1\r2 3\n\r  p 4 5 6\nsph a 1 \r\nv b =\\\r  \nc\r\r\n";
  std::vector<Diagnostic> d{make_diagnostic(RuleId::CrLineEnd, {}, "x")};
  add_text_fixes(text, d);
  std::vector<std::uint32_t> fixed;
  for (const auto& e : d[0].fix) fixed.push_back(e.range.start.offset);
  // Kept: `p 1` CR `2 3` (Radiance reads `p 1 2 3`). Fixed: the CR before `  p 4 5 6`, the one
  // after `v b =\` (Radiance reads `v b =\`, an error), and the first of `c` CR CR LF (the CR LF
  // after `sph a 1 ` is no lone CR).
  EXPECT_EQ(fixed, (std::vector<std::uint32_t>{8, 35, 40}));
  EXPECT_NE(d[0].message.find("the fix leaves 1 of them"), std::string::npos) << d[0].message;
  // The message says what Radiance's parser does with such a CR.
  std::vector<Diagnostic> syntax;
  syntax::check_syntax(text, syntax);
  EXPECT_NE(mgf::test::message_of(syntax, "MGF501").find("reads a lone CR as a blank"),
            std::string::npos);
}

// Radiance's line runs over a backslash continuation: `p 1 2 \` LF CR ` 3` is `p 1 2 3` to it.
// A file of CR line ends with one LF at the end is one line to it, which it rejects: all fixed.
TEST(CrLineEndFix, RadiancesLineRunsOverContinuationsAndToTheLf) {
  std::vector<Diagnostic> d{make_diagnostic(RuleId::CrLineEnd, {}, "x")};
  add_text_fixes("v a =\n\tp 1 2 \\\n\r 3\n", d);
  EXPECT_TRUE(d[0].fix.empty());
  std::vector<Diagnostic> e{make_diagnostic(RuleId::CrLineEnd, {}, "x")};
  add_text_fixes("v a =\r\tp 0 0 0\rv b =\r\tp 1 0 0\rsph a 1\n", e);
  EXPECT_EQ(e[0].fix.size(), 4u);
  EXPECT_EQ(e[0].message, "x");
}

TEST(TextRules, RunThroughTheEngineUnderConfiguration) {
  EXPECT_EQ(test::findings("p 0 0 0 \n"), (Findings{"MGF603@1:8"}));
  EXPECT_EQ(test::findings("p 0 0 0 \n", test::config_from(R"({"ignore": ["style"]})")),
            (Findings{}));
  EXPECT_EQ(test::findings("p 0 0 0\r\n", test::config_from(R"({"line-ends": "lf"})")),
            (Findings{"MGF604@1:8"}));
}

}  // namespace
}  // namespace mgf::lint
