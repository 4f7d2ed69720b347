// Output formats of mgflint, asserted character for character.
#include "lint/report.hpp"

#include <gtest/gtest.h>

#include "tests/support/diagnostics_matchers.hpp"

namespace mgf::lint {
namespace {

std::string render(std::string_view text, OutputFormat format) {
  const auto d = test::syntax_diagnostics(text);
  std::string out;
  append_report(out, "scene.mgf", text, d, {format, false});
  return out;
}

TEST(Report, GccFormatIsOneLinePerFinding) {
  EXPECT_EQ(render("v a =\np 0 0\nSph a 1\n", OutputFormat::Gcc),
            "scene.mgf:2:1: error: `p` takes 3 arguments (usage: p x y z); found 2 [MGF102]\n"
            "scene.mgf:3:1: warning: unknown entity `Sph`; did you mean `sph`? [MGF101]\n");
}

TEST(Report, NotesPrintAsNoteInGccFormat) {
  EXPECT_EQ(render("# \xc3\xa9t\xc3\xa9\n", OutputFormat::Gcc),
            "scene.mgf:1:3: note: non-ASCII character; MGF is an ASCII format [MGF504]\n");
}

TEST(Report, TextFormatUnderlinesTheRange) {
  EXPECT_EQ(render("\trd 0,5\n", OutputFormat::Text),
            "scene.mgf:1:5: error: the argument of `rd` must be a number; `0,5` is not (the "
            "decimal separator must be `.`) [MGF103]\n"
            " 1 |     rd 0,5\n"
            "   |        ^~~\n");
}

TEST(Report, ExcerptOfAPointPastTheEnd) {
  const std::string text = "p 1\n";
  EXPECT_EQ(source_excerpt(text, Range{{0, 3, 3}, {0, 3, 3}}), " 1 | p 1\n   |    ^\n");
}

TEST(Report, ExcerptShowsUnprintableBytesAsQuestionMarks) {
  const std::string text("p 1\x01 2\n", 7);
  EXPECT_EQ(source_excerpt(text, Range{{0, 2, 2}, {0, 4, 4}}), " 1 | p 1? 2\n   |   ^~\n");
}

TEST(Report, ExcerptKeepsUtf8AsOneColumn) {
  const std::string text = "# \xc3\xa9 x\n";
  EXPECT_EQ(source_excerpt(text, Range{{0, 5, 5}, {0, 6, 6}}), " 1 | # \xc3\xa9 x\n   |     ^\n");
}

// Wide characters (CJK, emoji) take two terminal columns: the underline covers both, and what
// follows stays under its own text.
TEST(Report, ExcerptUnderlinesWideCharactersInFull) {
  const std::string text = "sph a 1 \xe6\x97\xa5\xe6\x9c\xac\xe8\xaa\x9e 2\n";  // 日本語
  EXPECT_EQ(source_excerpt(text, Range{{0, 8, 8}, {0, 17, 17}}),
            " 1 | " + text.substr(0, text.size() - 1) + "\n   |         ^~~~~~\n");
  EXPECT_EQ(source_excerpt(text, Range{{0, 18, 18}, {0, 19, 19}}),
            " 1 | " + text.substr(0, text.size() - 1) + "\n   |                ^\n");
  const std::string emoji = "# \xf0\x9f\x98\x80 x\n";  // U+1F600
  EXPECT_EQ(source_excerpt(emoji, Range{{0, 7, 7}, {0, 8, 8}}),
            " 1 | # \xf0\x9f\x98\x80 x\n   |      ^\n");
}

TEST(Report, ExcerptWindowsLongLines) {
  const std::string text = "# " + std::string(500, 'a') + " X " + std::string(500, 'b') + "\n";
  const std::string e = source_excerpt(text, Range{{0, 503, 503}, {0, 504, 504}});
  EXPECT_TRUE(e.starts_with(" 1 | ...")) << e;
  EXPECT_LT(e.size(), 400u);
  const auto caret = e.find('^');
  const auto x = e.find('X');
  ASSERT_NE(caret, std::string::npos);
  ASSERT_NE(x, std::string::npos);
  EXPECT_EQ(caret - e.find('\n') - 1, x) << "caret under the X";
}

TEST(Report, MultiLineRangeUnderlinesToTheEndOfTheFirstLine) {
  const std::string text = "f a \\\n b\n";
  EXPECT_EQ(source_excerpt(text, Range{{0, 2, 2}, {1, 2, 8}}), " 1 | f a \\\n   |   ^~~\n");
}

TEST(Report, ColourUsesAnsiAndResets) {
  const auto d = test::syntax_diagnostics("p 0 0\n");
  std::string out;
  append_report(out, "x.mgf", "p 0 0\n", d, {OutputFormat::Text, true});
  EXPECT_NE(out.find("\033[1;31merror"), std::string::npos);
  EXPECT_NE(out.find("\033[0m"), std::string::npos);
}

}  // namespace
}  // namespace mgf::lint
