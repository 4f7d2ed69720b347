// Inline suppressions through the engine: what each directive hides, and what is reported about
// directives that hide nothing or are malformed.
#include "lint/suppressions.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "tests/lint/lint_fixture.hpp"

namespace mgf::lint {
namespace {

using test::findings;
using test::Findings;

TEST(Suppressions, WithoutDirectivesEverythingIsReported) {
  EXPECT_EQ(findings("Sph a 1\np 0 0\n"), (Findings{"MGF101@1:1", "MGF102@2:1"}));
}

TEST(Suppressions, DisableNextLineHidesTheNextLineOnly) {
  EXPECT_EQ(findings("# mgflint: disable-next-line MGF101\nSph a 1\nSph a 2\n"),
            (Findings{"MGF101@3:1"}));
  // By name, several at once, with spaces after commas, and with a reason.
  EXPECT_EQ(findings("# mgflint: disable-next-line unknown-entity, MGF603 -- generated\n"
                     "Sph a 1 2 \n"),
            (Findings{}));
}

TEST(Suppressions, OneUseOfAnUndefinedNameHidesNoOther) {
  EXPECT_EQ(findings("# mgflint: disable-next-line MGF203\nm wood\nm wood\n"),
            (Findings{"MGF203@3:3"}));
}

TEST(Suppressions, NextLineMeansTheNextLogicalLineAfterOtherDirectives) {
  // Directives stack, blank lines are skipped, and a continued line is covered whole.
  EXPECT_EQ(findings("# mgflint: disable-next-line MGF101\n"
                     "# mgflint: disable-next-line MGF103\n"
                     "\n"
                     "Sph a \\\n  x\n"
                     "sph a x\n"),
            (Findings{"MGF601@2:30", "MGF103@6:7"}));  // line 4 has no MGF103
  // An ordinary comment is a line: the suppression applies to it and hides nothing.
  EXPECT_EQ(findings("# mgflint: disable-next-line MGF101\n# note\nSph a 1\n"),
            (Findings{"MGF601@1:30", "MGF101@3:1"}));
}

TEST(Suppressions, DisableEnableRanges) {
  EXPECT_EQ(findings("Sph a 1\n"
                     "# mgflint: disable MGF101,MGF102\n"
                     "Sph a 2\n"
                     "p 0 0\n"
                     "# mgflint: enable MGF101\n"
                     "Sph a 3\n"
                     "p 0 0\n"),
            (Findings{"MGF101@1:1", "MGF101@6:1"}));  // MGF102 stays disabled to the end
}

TEST(Suppressions, EnableMatchesTheSameSelector) {
  // `enable MGF101` does not close `disable syntax`: the family stays disabled.
  EXPECT_EQ(findings("# mgflint: disable syntax\nSph a 1\n# mgflint: enable MGF101\nSph a 2\n"),
            (Findings{"MGF602@3:19"}));
}

TEST(Suppressions, DisableFileWorksFromAnywhere) {
  EXPECT_EQ(findings("Sph a 1\np 0 0\n# mgflint: disable-file MGF101\n"), (Findings{"MGF102@2:1"}));
  EXPECT_EQ(findings("Sph a 1\np 0 0\n# mgflint: disable-file all\n"), (Findings{}));
}

TEST(Suppressions, FamiliesAndPrefixes) {
  EXPECT_EQ(findings("# mgflint: disable-file MGF1\nSph a 1\np 0 0\n"), (Findings{}));
  EXPECT_EQ(findings("# mgflint: disable-file portability\nSph a 1\n"),
            (Findings{"MGF601@1:25", "MGF101@2:1"}));
}

TEST(Suppressions, UnusedOnesAreReportedAtTheirRule) {
  EXPECT_EQ(findings("# mgflint: disable-next-line MGF101,MGF102\nSph a 1\n"),
            (Findings{"MGF601@1:37"}));
  EXPECT_EQ(findings("# mgflint: disable MGF102\n# fine\n# mgflint: enable MGF102\n"),
            (Findings{"MGF601@1:20"}));
  EXPECT_EQ(findings("# fine\n# mgflint: disable-next-line MGF101\n"), (Findings{"MGF601@2:30"}));
}

TEST(Suppressions, UnusedMessagesSayWhy) {
  model::MemoryFileSource files;
  const Config c = test::config_from(R"({"rules": {"MGF205": "off"}})");
  auto l = test::lint(files, "/project/m.mgf",
                      "# mgflint: disable-next-line MGF205\nv a =\n"
                      "# mgflint: disable-next-line MGF101\n# fine\n"
                      "# mgflint: disable-next-line MGF101\n",
                      c);
  ASSERT_EQ(l.findings, (Findings{"MGF601@1:30", "MGF601@3:30", "MGF601@5:30"}));
  const auto& d = l.result.files[0].diagnostics;
  EXPECT_EQ(d[0].message,
            "this suppression of MGF205 hides nothing: the rule is turned off by the configuration "
            "here");
  EXPECT_EQ(d[1].message,
            "this suppression of MGF101 hides nothing: no MGF101 finding on the next line");
  EXPECT_EQ(d[2].message, "this suppression of MGF101 hides nothing: no line follows it");
}

// The line-end findings are one per file: a line's suppression of one that hides nothing says
// to use disable-file (found by review: it looked as if a line end could be exempted).
TEST(Suppressions, ALineEndRuleIsSuppressedForTheFile) {
  model::MemoryFileSource files;
  const Config c = test::config_from(R"({"line-ends": "lf"})");
  auto l = test::lint(files, "/project/m.mgf",
                      "# a\r\n# b\n# mgflint: disable-next-line MGF604\n# c\r\n", c);
  ASSERT_EQ(l.findings, (Findings{"MGF604@1:4", "MGF601@3:30"}));
  EXPECT_NE(l.result.files[0].diagnostics[1].message.find("disable-file hides them"),
            std::string::npos)
      << l.result.files[0].diagnostics[1].message;
  auto hidden =
      test::lint(files, "/project/n.mgf", "# mgflint: disable-file MGF604\n# a\r\n# b\n# c\r\n", c);
  EXPECT_EQ(hidden.findings, (Findings{}));
}

// As every rule, MGF601 lists 1,000 findings per file; the first left out counts the rest.
TEST(Suppressions, UnusedOnesAreCapped) {
  std::string text;
  for (int i = 0; i < 1500; ++i) text += "# mgflint: disable-file MGF101\n";
  const test::Findings f = findings(text);
  ASSERT_EQ(f.size(), 1001u);
  EXPECT_EQ(f.back(), "MGF601@1001:25");
  // ... and the one that names unused-suppression still hides what it covers.
  EXPECT_EQ(findings("# mgflint: disable-file unused-suppression\n" + text), Findings{});
}

TEST(Suppressions, UnusedSuppressionCanItselfBeSuppressed) {
  EXPECT_EQ(findings("# mgflint: disable-file unused-suppression\n"
                     "# mgflint: disable-next-line MGF101\n# fine\n"),
            (Findings{}));
  // ... but a suppression of it that hides nothing is reported.
  EXPECT_EQ(findings("# mgflint: disable-file unused-suppression\n# fine\n"),
            (Findings{"MGF601@1:25"}));
}

TEST(Suppressions, MalformedDirectivesAreReported) {
  EXPECT_EQ(findings("# mgflint: disabel MGF101\nSph a 1\n"),
            (Findings{"MGF602@1:12", "MGF101@2:1"}));
  EXPECT_EQ(findings("# mgflint: disable-next-line MGF1O1\nSph a 1\n"),
            (Findings{"MGF602@1:30", "MGF101@2:1"}));
  EXPECT_EQ(findings("# mgflint: disable-next-line\nSph a 1\n"),
            (Findings{"MGF602@1:12", "MGF101@2:1"}));
  EXPECT_EQ(findings("# mgflint:\n"), (Findings{"MGF602@1:3"}));
  EXPECT_EQ(findings("# mgflint: enable MGF101\n"), (Findings{"MGF602@1:19"}));
  EXPECT_EQ(findings("# mgflint:disable MGF101\n"), (Findings{"MGF602@1:3"}));
  EXPECT_EQ(findings("# mgflint disable-file MGF101\n"), (Findings{"MGF602@1:3"}));
  // Prose that mentions the linter is not a directive.
  EXPECT_EQ(findings("# mgflint is run by the CI\n# mgflint: is not needed here\n"),
            (Findings{"MGF602@2:12"}));
}

TEST(Suppressions, MalformedDirectiveMessages) {
  const Suppressions s = parse_suppressions(
      "# mgflint: disabel MGF101\n# mgflint: disable-next-line MGF1O1\n# mgflint: enable MGF102\n");
  ASSERT_EQ(s.problems.size(), 3u);
  EXPECT_EQ(s.problems[0].message,
            "unknown directive `disabel`; expected disable-next-line, disable, enable or "
            "disable-file");
  EXPECT_EQ(s.problems[1].message, "unknown rule 'MGF1O1'; did you mean 'MGF101'?");
  EXPECT_EQ(s.problems[2].message, "`enable MGF102` has no matching `disable MGF102` before it");
}

// The diagnostics of the input, MGF601 among them.
std::vector<Diagnostic> lint_capped(const std::string& text) {
  model::MemoryFileSource files;
  return test::lint(files, "/project/main.mgf", text, default_config("/project"))
      .result.files[0]
      .diagnostics;
}
// The line (1-based) of `text` where `needle` is.
std::uint32_t line_of(const std::string& text, const std::string& needle) {
  return static_cast<std::uint32_t>(
      std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(text.find(needle)),
                 '\n') +
      1);
}
std::size_t count_rule(const std::vector<Diagnostic>& ds, RuleId r) {
  return static_cast<std::size_t>(
      std::count_if(ds.begin(), ds.end(), [&](const Diagnostic& d) { return d.rule == r; }));
}

TEST(Suppressions, PastACapTheyHideWhatIsOnlyCounted) {
  // 1,500 unknown keywords: 1,000 are listed, the rest counted in one summary. A suppression of
  // one line past the cap, and a disabled region over the line where the summary would stand:
  // what they hide is not counted, the summary stands at the first line after the region, and
  // neither suppression is reported as unused.
  std::string text;
  for (int i = 0; i < 1500; ++i) {
    if (i == 1000) text += "# mgflint: disable unknown-entity\n";
    if (i == 1010) text += "# mgflint: enable unknown-entity\n";
    if (i == 1200) text += "# mgflint: disable-next-line MGF101\n";
    text += "vv a" + std::to_string(i) + "\n";
  }
  const std::vector<Diagnostic> ds = lint_capped(text);
  EXPECT_EQ(count_rule(ds, RuleId::UnusedSuppression), 0u);
  ASSERT_EQ(ds.size(), 1001u);
  const Diagnostic& summary = ds.back();
  EXPECT_EQ(summary.range.start.line + 1, line_of(text, "vv a1010\n"));
  EXPECT_EQ(summary.message,
            "489 more MGF101 findings in this file are not listed, from here on (the first 1,000 "
            "are)");
  EXPECT_EQ(summary.unlisted, 488u);
}

TEST(Suppressions, PastTheNameCapsTheyHideWhatIsOnlyCounted) {
  // 1,200 spheres on undefined vertices and 1,200 unused ones: of each rule 1,000 are listed and
  // the rest counted; a name suppressed past the cap is not counted, and its suppression is used.
  std::string text = "v g0 =\n\tp 0 0 0\n";
  for (int i = 0; i < 1200; ++i) {
    if (i == 1100) text += "# mgflint: disable-next-line unused-definition\n";
    text += fmt::format("v u{} =\n\tp {} 0 0\n", i, i);
  }
  for (int i = 0; i < 1200; ++i) {
    if (i == 1100) text += "# mgflint: disable-next-line undefined-vertex\n";
    text += fmt::format("sph w{} 1\n", i);
  }
  text += "sph g0 1\n";
  const std::vector<Diagnostic> ds = lint_capped(text);
  EXPECT_EQ(count_rule(ds, RuleId::UnusedSuppression), 0u);
  for (const RuleId r : {RuleId::UnusedDefinition, RuleId::UndefinedVertex}) {
    SCOPED_TRACE(rule_info(r).code);
    const auto summary = std::find_if(ds.begin(), ds.end(), [&](const Diagnostic& d) {
      return d.rule == r && d.message.find(" more ") != std::string::npos;
    });
    ASSERT_NE(summary, ds.end());
    EXPECT_TRUE(summary->message.starts_with("199 more")) << summary->message;
    EXPECT_EQ(summary->unlisted, 198u);
    EXPECT_EQ(count_rule(ds, r), 1001u);
  }
}

TEST(Suppressions, TheTrailingBlankSummaryMovesOffASuppressedLine) {
  // 1,200 lines end in a blank; the line where the summary would stand is suppressed, so it
  // stands at the next, counts one line fewer, and its fix leaves the suppressed line alone.
  std::string text;
  for (int i = 0; i < 1200; ++i) {
    if (i == 1000) text += "# mgflint: disable-next-line trailing-whitespace\n";
    text += "# c" + std::to_string(i) + " \n";
  }
  const std::vector<Diagnostic> ds = lint_capped(text);
  EXPECT_EQ(count_rule(ds, RuleId::UnusedSuppression), 0u);
  ASSERT_EQ(ds.size(), 1001u);
  const Diagnostic& summary = ds.back();
  EXPECT_EQ(summary.range.start.line + 1, line_of(text, "# c1001 \n"));
  EXPECT_EQ(summary.unlisted, 198u);
  EXPECT_EQ(summary.fix.size(), 199u);
  EXPECT_TRUE(summary.message.starts_with("199 more")) << summary.message;
}

TEST(Suppressions, TextWithoutTheWordIsNotScanned) {
  const Suppressions s = parse_suppressions("sph a 1\n# disable-next-line MGF101\n");
  EXPECT_TRUE(s.empty());
}

}  // namespace
}  // namespace mgf::lint
