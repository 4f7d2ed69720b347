// Fixes: every fixable rule's fix yields a file that re-lints without that finding, and changes
// nothing else; conflicting fixes; atomic writes; unified diffs.
#include "lint/fix.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>

#include "tests/lint/lint_fixture.hpp"
#include "tests/support/diagnostics_matchers.hpp"

namespace mgf::lint {
namespace {

struct RoundTrip {
  std::string fixed;
  test::Findings before, after;
};

RoundTrip round_trip(const std::string& text, const std::string& config_json = "{}") {
  const Config c = test::config_from(config_json);
  model::MemoryFileSource files;
  LintOptions o;
  o.config = &c;
  o.main_key = "/project/m.mgf";
  RoundTrip r;
  r.before = test::lint(files, "/project/m.mgf", text, c).findings;
  r.fixed = fix_text("/project/m.mgf", text, files, o).text;
  r.after = test::lint(files, "/project/m.mgf", r.fixed, c).findings;
  return r;
}

bool has_rule(const test::Findings& f, std::string_view code) {
  return std::any_of(f.begin(), f.end(), [&](const std::string& s) { return s.starts_with(code); });
}

// Each fixable rule with a text that triggers it, the exact fixed text, and the configuration
// that enables it.
struct FixCase {
  const char* code;
  std::string text;
  std::string fixed;
  std::string config = "{}";
};

TEST(Fix, EveryFixableRuleHasARoundTripCase) {
  const std::vector<FixCase> cases = {
      {"MGF114", "#reception area\nv a =\n", "# reception area\nv a =\n"},
      {"MGF501", "v a =\rp 0 0 0\rf a a a\r", "v a =\np 0 0 0\nf a a a\n"},
      {"MGF502", "c x =\r\ncspec 380 780 1 2 \\\r\n  3 4\r\n",
       "c x =\r\ncspec 380 780 1 2 \\\n  3 4\r\n"},
      {"MGF603", "v a = \t\n\tp 0 0 0  \n", "v a =\n\tp 0 0 0\n"},
      {"MGF604", "v a =\r\n\tp 0 0 0\r\n", "v a =\n\tp 0 0 0\n", R"({"line-ends": "lf"})"},
      {"MGF604", "v a =\n\tp 0 0 \\\n 0\n", "v a =\r\n\tp 0 0 \\\n 0\r\n",
       R"({"line-ends": "crlf"})"},
  };
  std::set<std::string> covered;
  for (const FixCase& c : cases) {
    const RoundTrip r = round_trip(c.text, c.config);
    EXPECT_TRUE(has_rule(r.before, c.code)) << c.code << " not triggered";
    EXPECT_FALSE(has_rule(r.after, c.code)) << c.code << " still reported after the fix";
    EXPECT_EQ(r.fixed, c.fixed) << c.code;
    covered.insert(c.code);
  }
  for (const RuleInfo& r : rule_catalog())
    if (r.fixable) {
      EXPECT_TRUE(covered.count(std::string(r.code))) << r.code << " has no fix test";
    }
}

TEST(Fix, ACommentsCrLfContinuationIsNotFixed) {
  // Radiance reads the `sph` (its continuation does not join), the specification makes it part
  // of the comment: removing the CR would make Radiance drop it too, so there is no safe fix.
  const std::string text = "v a =\r\n\tp 0 0 0\r\n# note \\\r\nsph a 1\r\n";
  const RoundTrip r = round_trip(text);
  EXPECT_TRUE(has_rule(r.before, "MGF502"));
  EXPECT_EQ(r.fixed, text);
}

TEST(Fix, AWouldBeCommentsCrLfContinuationIsNotFixedEither) {
  // `#foo \` CR LF: MGF114's fix makes it a comment, and joined as it stands the next line would
  // be part of an unknown entity; either way Radiance would lose the `v` it reads now.
  const std::string text = "#foo \\\r\nv a =\r\n\tp 0 0 0\r\nsph a 1\r\n";
  const RoundTrip r = round_trip(text);
  EXPECT_TRUE(has_rule(r.before, "MGF502"));
  EXPECT_EQ(r.fixed, "# foo \\\r\nv a =\r\n\tp 0 0 0\r\nsph a 1\r\n");
  const RoundTrip crlf = round_trip(text, R"({"line-ends": "lf"})");
  EXPECT_EQ(crlf.fixed, "# foo \\\r\nv a =\n\tp 0 0 0\nsph a 1\n");
}

TEST(Fix, NoFixTakesALinePastWhatRadiancesParserReads) {
  // 4094 bytes with the line end is the most Radiance's parser reads: a fix that adds a byte
  // (MGF114's blank, MGF604's CR) is withheld there, and the finding says so.
  const std::string at_limit = "#" + std::string(4092, 'x') + "\nv a =\n\tp 0 0 0\nsph a 1\n";
  const RoundTrip r = round_trip(at_limit);
  EXPECT_TRUE(has_rule(r.before, "MGF114"));
  EXPECT_EQ(r.fixed, at_limit);
  const std::string one_shorter = "#" + std::string(4091, 'x') + "\nsph a 1\n";
  EXPECT_EQ(round_trip(one_shorter).fixed, "# " + std::string(4091, 'x') + "\nsph a 1\n");
  // A line of 1023 words (the most Radiance's parser reads) gets no 1024th; one of 1022 does.
  std::string words = "#w";
  for (int i = 1; i < 1022; ++i) words += " w";
  EXPECT_EQ(round_trip(words + "\n").fixed, "# " + words.substr(1) + "\n");
  words += " w";
  EXPECT_EQ(round_trip(words + "\n").fixed, words + "\n");
  // CR LF: the long line keeps its LF, the others are converted.
  const std::string comment = "# " + std::string(4091, 'x') + "\n";
  const RoundTrip ends = round_trip(comment + "v a =\n", R"({"line-ends": "crlf"})");
  EXPECT_EQ(ends.fixed, comment + "v a =\r\n");
  EXPECT_EQ(ends.after, (test::Findings{"MGF604@1:4094"}));
  // Both on one line: MGF114's blank fits alone, the CR with it would not; the blank wins.
  const std::string both = "#ab " + std::string(4088, 'x') + "\n";
  EXPECT_EQ(round_trip(both, R"({"line-ends": "crlf"})").fixed,
            "# ab " + std::string(4088, 'x') + "\n");
}

// A lone CR is a line end to the specification and a blank to Radiance's parser, which reads on
// to the LF: a fix must not change either reading through it (each of these was changed).
TEST(Fix, LoneCarriageReturnsKeepBothReadings) {
  // MGF603: deleting a line of blanks between a lone CR and a LF made them one CR LF, which then
  // joined `sph` to `foo \` for both readers (MGF502's fix in the next round). Before a CR LF
  // the blanks go: CR CR LF is still two line ends.
  for (const std::string& text : {std::string("v a =\np 0 0 0\nfoo \\\r \nsph a 1\n"),
                                  std::string("v a =\r\np 0 0 0\r\n# see C:\\\r \nsph a 1\n")}) {
    const RoundTrip r = round_trip(text, R"({"rules": {"MGF603": "warning"}})");
    EXPECT_TRUE(has_rule(r.before, "MGF603"));
    EXPECT_EQ(r.fixed, text);
  }
  EXPECT_EQ(
      round_trip("p 0 0 0\r   \r\nfoo\n", R"({"rules": {"MGF603": "warning", "MGF501": "off"}})")
          .fixed,
      "p 0 0 0\r\r\nfoo\n");
  // MGF502: the backslash is on a line of its own to the specification, but a lone CR makes it
  // part of the comment before it to Radiance: deleting its CR would join the face to that
  // comment, for Radiance.
  const std::string comment = "v a =\nv b =\nv c =\n# triangle\r\\\r\nf a b c\n";
  const RoundTrip c = round_trip(comment);
  EXPECT_TRUE(has_rule(c.before, "MGF502"));
  EXPECT_EQ(c.fixed, comment);
  // MGF114: Radiance's line runs on through the lone CR; with the blank it would be 4095 bytes.
  const std::string joined = "#x" + std::string(2000, 'a') + "\r# " + std::string(2088, 'b') + "\n";
  const RoundTrip j = round_trip(joined);
  EXPECT_TRUE(has_rule(j.before, "MGF114"));
  EXPECT_EQ(j.fixed, joined);
  // ... and so are its words: 1023 across the CR, with the blank 1024.
  std::string words = "#w";
  for (int i = 1; i < 1000; ++i) words += " w";
  words += "\r";
  for (int i = 0; i < 23; ++i) words += " w";
  EXPECT_EQ(round_trip(words + "\n").fixed, words + "\n");
}

// MGF114's blank would make `#mgflint:` a suppression comment, which switches findings off: no
// fix, and the finding says what to write if that is meant.
TEST(Fix, AWouldBeDirectiveIsNotMadeOne) {
  const std::string text = "#mgflint: disable-file all\nsph q 1\n";
  const RoundTrip r = round_trip(text);
  EXPECT_EQ(r.before, (test::Findings{"MGF114@1:1", "MGF201@2:5"}));
  EXPECT_EQ(r.fixed, text);
  // Nor a malformed one (the blank would add an MGF602); prose that starts with the word is fixed.
  for (const std::string& meant :
       {std::string("#mgflint:disable MGF201\n"), std::string("#mgflint disable-file all\n")})
    EXPECT_EQ(round_trip(meant + "sph q 1\n").fixed, meant + "sph q 1\n");
  EXPECT_EQ(round_trip("#mgflint is run by CI\n").fixed, "# mgflint is run by CI\n");
}

// A `#word` line continued by `\` CR LF swallows the next line as it stands (an unknown entity)
// and as the comment MGF114's fix makes it: MGF117 says so before the fix as after it.
TEST(Fix, AWouldBeCommentSwallowingAnEntityIsSaidBeforeTheFix) {
  const RoundTrip r = round_trip("#x \\\r\nsph a 1\r\n");
  EXPECT_TRUE(has_rule(r.before, "MGF117"));
  EXPECT_TRUE(has_rule(r.after, "MGF117"));
  for (const std::string& f : r.after) EXPECT_TRUE(has_rule(r.before, f.substr(0, 6))) << f;
}

TEST(Fix, EveryOtherByteIsPreserved) {
  // Binary junk, non-ASCII, NUL, unknown entities: only the trailing blank goes.
  const std::string text =
      std::string("# \xc3\xa9t\xc3\xa9 \nfoo \x01 bar\n") + std::string(1, '\0') + "x\nsph a 1\n";
  const RoundTrip r = round_trip(text);
  std::string expected = text;
  expected.erase(expected.find(" \n"), 1);
  EXPECT_EQ(r.fixed, expected);
}

TEST(Fix, SeveralRoundsUntilStable) {
  // `#x ` needs the comment fix and the trailing-blank fix; CR-only line ends with a CR LF
  // continuation style request overlap with cr-line-end: everything converges.
  EXPECT_EQ(round_trip("#x  \n").fixed, "# x\n");
  const RoundTrip r =
      round_trip("v a =\r\tp 0 0 0 \rv b =\r\tp 1 0 0\rsph b 1\r", R"({"line-ends": "lf"})");
  EXPECT_EQ(r.fixed, "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nsph b 1\n");
  EXPECT_EQ(r.after, (test::Findings{"MGF205@1:3"}));  // the unused vertex has no fix
}

TEST(Fix, SuppressedAndDisabledFindingsAreNotFixed) {
  EXPECT_EQ(round_trip("# mgflint: disable-next-line MGF603\np 0 0 0 \n").fixed,
            "# mgflint: disable-next-line MGF603\np 0 0 0 \n");
  EXPECT_EQ(round_trip("p 0 0 0 \n", R"({"ignore": ["trailing-whitespace"]})").fixed, "p 0 0 0 \n");
}

TEST(Fix, OverlappingFixesAreAppliedOneAtATime) {
  std::vector<Diagnostic> d(3);
  d[0].fix = {{{{0, 1, 1}, {0, 3, 3}}, "X"}};
  d[1].fix = {{{{0, 2, 2}, {0, 4, 4}}, "Y"}};  // overlaps the first: skipped
  d[2].fix = {{{{0, 5, 5}, {0, 5, 5}}, "Z"}, {{{0, 0, 0}, {0, 0, 0}}, "<"}};
  std::string out;
  EXPECT_EQ(apply_fixes("abcdefg", d, out), 2u);
  EXPECT_EQ(out, "<aXdeZfg");
  // An edit beyond the text is never applied.
  std::vector<Diagnostic> bad(1);
  bad[0].fix = {{{{0, 5, 5}, {0, 9, 9}}, ""}};
  EXPECT_EQ(apply_fixes("abc", bad, out), 0u);
  EXPECT_EQ(out, "abc");
}

// The rule apply_fixes() follows, spelled out pair by pair: a fix is taken when none of its
// edits overlaps or starts where another of its edits or an edit taken before does.
std::string apply_pairwise(std::string_view text, const std::vector<Diagnostic>& ds) {
  const auto conflict = [](const TextEdit& a, const TextEdit& b) {
    const std::uint32_t ab = a.range.start.offset, ae = a.range.end.offset,
                        bb = b.range.start.offset, be = b.range.end.offset;
    return (ab < be && bb < ae) || ab == bb;
  };
  std::vector<TextEdit> taken;
  for (const Diagnostic& d : ds) {
    bool ok = !d.fix.empty();
    for (std::size_t i = 0; i < d.fix.size() && ok; ++i) {
      ok = d.fix[i].range.start.offset <= d.fix[i].range.end.offset &&
           d.fix[i].range.end.offset <= text.size();
      for (const TextEdit& t : taken) ok = ok && !conflict(d.fix[i], t);
      for (std::size_t j = 0; j < i; ++j) ok = ok && !conflict(d.fix[i], d.fix[j]);
    }
    if (ok) taken.insert(taken.end(), d.fix.begin(), d.fix.end());
  }
  std::sort(taken.begin(), taken.end(), [](const TextEdit& a, const TextEdit& b) {
    return a.range.start.offset < b.range.start.offset;
  });
  std::string out;
  std::size_t at = 0;
  for (const TextEdit& t : taken) {
    out += text.substr(at, t.range.start.offset - at);
    out += t.text;
    at = t.range.end.offset;
  }
  return out + std::string(text.substr(at));
}

TEST(Fix, TakesExactlyTheFixesThatConflictWithNoneBefore) {
  // Random fixes of one to four edits (empty ones, ones at the same place, ones out of order)
  // over a short text, so that every way two edits can meet comes up.
  std::mt19937 rng(7);
  const std::string text = "0123456789abcdef";
  for (int round = 0; round < 3000; ++round) {
    std::vector<Diagnostic> ds(1 + rng() % 6);
    for (Diagnostic& d : ds)
      for (std::size_t k = 1 + rng() % 4; k-- > 0;) {
        const auto b = static_cast<std::uint32_t>(rng() % 17);
        const auto e = std::min(b + static_cast<std::uint32_t>(rng() % 4),
                                static_cast<std::uint32_t>(17 + rng() % 2));
        d.fix.push_back(
            {{{0, b, b}, {0, e, e}}, std::string(1, static_cast<char>('A' + rng() % 26))});
      }
    std::string out;
    apply_fixes(text, ds, out);
    ASSERT_EQ(out, apply_pairwise(text, ds)) << "round " << round;
  }
}

TEST(Fix, ALineSuppressedPastTheTrailingBlankCapKeepsItsBlank) {
  // 1,200 lines end in a blank: the 1,001st finding counts the last 200 and fixes them all,
  // except the one a suppression comment covers (whose suppression is then used).
  std::string text, want;
  for (int i = 0; i < 1200; ++i) {
    if (i == 1100) {
      text += "# mgflint: disable-next-line trailing-whitespace\n";
      want += "# mgflint: disable-next-line trailing-whitespace\n";
    }
    text += "# c \n";
    want += i == 1100 ? "# c \n" : "# c\n";
  }
  const RoundTrip r = round_trip(text);
  EXPECT_FALSE(has_rule(r.before, "MGF601")) << "the suppression hides a line the summary counts";
  EXPECT_EQ(r.before.size(), 1001u);
  EXPECT_EQ(r.fixed, want);
  EXPECT_TRUE(r.after.empty());
}

TEST(Fix, ASyntaxRulesSummaryFixesEveryLineItCounts) {
  // 1,500 `#word` lines (MGF114, a blank missing after `#`): the model lists 1,000 and the
  // summary at the 1,001st collects the fix of each line it counts, so one --fix cleans them
  // all, except a line whose suppression hides it (and is then used).
  std::string text, want;
  for (int i = 0; i < 1500; ++i) {
    if (i == 1300) {
      text += "# mgflint: disable-next-line comment-needs-space\n";
      want += "# mgflint: disable-next-line comment-needs-space\n";
    }
    text += "#c" + std::to_string(i) + "\n";
    want += (i == 1300 ? "#c" : "# c") + std::to_string(i) + "\n";
  }
  const RoundTrip r = round_trip(text);
  EXPECT_FALSE(has_rule(r.before, "MGF601"));
  EXPECT_EQ(r.before.size(), 1001u);
  EXPECT_EQ(r.fixed, want);
  EXPECT_TRUE(r.after.empty()) << r.after.size();
  // In one round (an editor's fix-all applies one): the summary carries the 499 edits.
  model::MemoryFileSource files;
  const test::Linted l = test::lint(files, "/project/m.mgf", text, default_config("/project"));
  const std::vector<Diagnostic>& ds = l.result.files[0].diagnostics;
  ASSERT_EQ(ds.size(), 1001u);
  EXPECT_EQ(ds.back().fix.size(), 499u);
  EXPECT_EQ(ds.back().unlisted, 498u);
}

TEST(Fix, IncludedFilesAreNotChanged) {
  model::MemoryFileSource files;
  files.add("/project/lib.mgf", "#lib  \n");
  const Config c = default_config("/project");
  LintOptions o;
  o.config = &c;
  const FixOutcome f = fix_text("/project/m.mgf", "i lib.mgf \n", files, o);
  EXPECT_EQ(f.text, "i lib.mgf\n");
  EXPECT_EQ(f.fixes, 1u);
}

TEST(Fix, WriteAtomicallyKeepsModeAndSymlinks) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("mgflint-fix-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path target = dir / "real.mgf", link = dir / "link.mgf";
  std::ofstream(target) << "old\n";
  ::chmod(target.c_str(), 0640);
  fs::create_symlink("real.mgf", link);
  std::string error;
  ASSERT_TRUE(write_atomically(link.string(), "new\n", error)) << error;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(mgf::test::read_file(target.string()), "new\n");
  struct stat st {};
  ASSERT_EQ(::stat(target.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  // No temporary file is left behind.
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 2u);
  EXPECT_FALSE(write_atomically((dir / "missing.mgf").string(), "x", error));
  EXPECT_NE(error.find("cannot resolve"), std::string::npos) << error;
  fs::remove_all(dir);
}

TEST(Diff, UnifiedFormatWithContext) {
  const std::string before = "1\n2\n3\n4 \n5\n6\n7\n8\n9\n10\n11\n12\n13 \n14\n";
  const std::string after = "1\n2\n3\n4\n5\n6\n7\n8\n9\n10\n11\n12\n13\n14\n";
  EXPECT_EQ(unified_diff(before, after, "m.mgf"),
            "--- m.mgf\n+++ m.mgf\n"
            "@@ -1,7 +1,7 @@\n 1\n 2\n 3\n-4 \n+4\n 5\n 6\n 7\n"
            "@@ -10,5 +10,5 @@\n 10\n 11\n 12\n-13 \n+13\n 14\n");
  EXPECT_EQ(unified_diff("a", "a", "x"), "");
  // Names as patch -p0 reads them back (git's convention): a tab after one with a blank, C
  // quotes around one with a tab, quote or backslash.
  EXPECT_TRUE(
      unified_diff("a\n", "b\n", "sp ace.mgf").starts_with("--- sp ace.mgf\t\n+++ sp ace.mgf\t\n"));
  EXPECT_TRUE(
      unified_diff("a\n", "b\n", "t\tab \"q\".mgf").starts_with("--- \"t\\tab \\\"q\\\".mgf\"\n"));
}

TEST(Diff, CloseChangesShareAHunkAndAMissingFinalNewlineIsMarked) {
  EXPECT_EQ(unified_diff("a \nb\nc \n", "a\nb\nc\n", "f"),
            "--- f\n+++ f\n@@ -1,3 +1,3 @@\n-a \n+a\n b\n-c \n+c\n");
  EXPECT_EQ(
      unified_diff("x\ny ", "x\ny", "f"),
      "--- f\n+++ f\n@@ -1,2 +1,2 @@\n x\n-y \n\\ No newline at end of file\n+y\n\\ No newline at "
      "end of file\n");
}

TEST(Diff, LinesThatSplit) {
  // A CR-only file is one line for diff; after the fix it has three.
  EXPECT_EQ(unified_diff("a\rb\rc\r", "a\nb\nc\n", "f"),
            "--- f\n+++ f\n@@ -1 +1,3 @@\n-a\rb\rc\r\n\\ No newline at end of file\n+a\n+b\n+c\n");
  EXPECT_EQ(unified_diff("k\na\rb\nz\n", "k\na\nb\nz\n", "f"),
            "--- f\n+++ f\n@@ -1,3 +1,4 @@\n k\n-a\rb\n+a\n+b\n z\n");
}

}  // namespace
}  // namespace mgf::lint
