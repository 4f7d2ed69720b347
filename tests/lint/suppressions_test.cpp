// Inline suppressions through the engine: what each directive hides, and what is reported about
// directives that hide nothing or are malformed.
#include "lint/suppressions.hpp"

#include <gtest/gtest.h>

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

TEST(Suppressions, TextWithoutTheWordIsNotScanned) {
  const Suppressions s = parse_suppressions("sph a 1\n# disable-next-line MGF101\n");
  EXPECT_TRUE(s.empty());
}

}  // namespace
}  // namespace mgf::lint
