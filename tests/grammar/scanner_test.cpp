// Physical and logical lines, continuation and tokens (REFERENCE.md §1.1–1.4).
#include "grammar/syntax/scanner.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace mgf::syntax {
namespace {

struct ScannedLine {
  std::vector<std::string> words;
  std::uint32_t first_line, last_line;
  LineEnd line_end;
};

std::vector<ScannedLine> scan(std::string_view text) {
  Scanner s(text);
  LogicalLine l;
  std::vector<ScannedLine> out;
  std::uint32_t expected_begin = 0;
  while (s.next(l)) {
    EXPECT_EQ(l.begin, expected_begin) << "lines must tile the buffer";
    EXPECT_LE(l.begin, l.end);
    EXPECT_LE(l.end, l.next);
    expected_begin = l.next;
    ScannedLine sl{{}, l.first_line, l.last_line, l.line_end};
    for (const Token& t : l.tokens) sl.words.emplace_back(t.text(text));
    out.push_back(sl);
  }
  EXPECT_EQ(expected_begin, text.size()) << "every byte belongs to a line";
  return out;
}

using Words = std::vector<std::string>;

// A caller that reads one line ahead (the model's fold) keeps the line before intact: its words
// and continuations are still those of its own line after the next call.
TEST(Scanner, ALineOutlivesTheNextCall) {
  const std::string text = "v a =\n\tp 1 2 \\\n3\nf a b c d e\n";
  Scanner s(text);
  LogicalLine lines[2];
  ASSERT_TRUE(s.next(lines[0]));
  std::vector<Words> seen;
  std::vector<std::size_t> continued;
  for (unsigned current = 0, more = 1; more; current ^= 1) {
    more = s.next(lines[current ^ 1]);
    Words w;
    for (const Token& t : lines[current].tokens) w.emplace_back(t.text(text));
    seen.push_back(w);
    continued.push_back(lines[current].continuations.size());
  }
  EXPECT_EQ(seen, (std::vector<Words>{
                      {"v", "a", "="}, {"p", "1", "2", "3"}, {"f", "a", "b", "c", "d", "e"}}));
  EXPECT_EQ(continued, (std::vector<std::size_t>{0, 1, 0}));
}

TEST(Scanner, EmptyBufferHasNoLines) {
  EXPECT_TRUE(scan("").empty());
}

TEST(Scanner, FinalLineEndStartsNoLine) {
  const auto lines = scan("v a =\np 1 2 3\n");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].words, (Words{"v", "a", "="}));
  EXPECT_EQ(lines[1].words, (Words{"p", "1", "2", "3"}));
}

TEST(Scanner, LastLineWithoutLineEnd) {
  const auto lines = scan("p 1 2 3");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].line_end, LineEnd::None);
  EXPECT_EQ(lines[0].words.size(), 4u);
}

TEST(Scanner, BlankLinesAreLinesWithoutWords) {
  const auto lines = scan("\n  \t\n\nf a b c\n");
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_TRUE(lines[0].words.empty());
  EXPECT_TRUE(lines[1].words.empty());
  EXPECT_EQ(lines[3].first_line, 3u);
}

TEST(Scanner, AllThreeLineEnds) {
  const auto lf = scan("a\nb\n");
  const auto crlf = scan("a\r\nb\r\n");
  const auto cr = scan("a\rb\r");
  for (const auto* lines : {&lf, &crlf, &cr}) {
    ASSERT_EQ(lines->size(), 2u);
    EXPECT_EQ((*lines)[0].words, (Words{"a"}));
    EXPECT_EQ((*lines)[1].words, (Words{"b"}));
    EXPECT_EQ((*lines)[1].first_line, 1u);
  }
  EXPECT_EQ(lf[0].line_end, LineEnd::Lf);
  EXPECT_EQ(crlf[0].line_end, LineEnd::CrLf);
  EXPECT_EQ(cr[0].line_end, LineEnd::Cr);
}

TEST(Scanner, CrCrLfIsTwoLines) {
  const auto lines = scan("a\r\r\nb");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].line_end, LineEnd::Cr);
  EXPECT_EQ(lines[1].line_end, LineEnd::CrLf);
  EXPECT_EQ(lines[2].first_line, 2u);
}

TEST(Scanner, CountsLineEnds) {
  Scanner s("a\nb\r\nc\rd\re");
  LogicalLine l;
  while (s.next(l)) {
  }
  EXPECT_EQ(s.line_ends().lf, 1u);
  EXPECT_EQ(s.line_ends().crlf, 1u);
  EXPECT_EQ(s.line_ends().cr, 2u);
  EXPECT_EQ(s.line_ends().first_cr.line, 2u);
  EXPECT_EQ(s.line_ends().first_cr.offset, 6u);
}

// "p 1\" LF "2 3" yields the tokens 1, 2, 3: a continuation is white space.
TEST(Scanner, ContinuationIsWhiteSpace) {
  const auto lines = scan("p 1\\\n2 3\n");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].words, (Words{"p", "1", "2", "3"}));
  EXPECT_EQ(lines[0].first_line, 0u);
  EXPECT_EQ(lines[0].last_line, 1u);
}

TEST(Scanner, ContinuationNeverGluesWords) {
  const auto lines = scan("p 12\\\n3 4\n");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].words, (Words{"p", "12", "3", "4"}));
}

TEST(Scanner, LoneBackslashLineContinues) {
  const auto lines = scan("p 1 \\\n\\\n 2 3\n");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].words, (Words{"p", "1", "2", "3"}));
  EXPECT_EQ(lines[0].last_line, 2u);
}

// Spec: CR LF is a line end, so a backslash before it continues (unlike the reference).
TEST(Scanner, BackslashBeforeCrLfContinues) {
  Scanner s("p 1 2 \\\r\n3\r\n");
  LogicalLine l;
  ASSERT_TRUE(s.next(l));
  ASSERT_EQ(l.tokens.size(), 4u);
  ASSERT_EQ(l.continuations.size(), 1u);
  EXPECT_EQ(l.continuations[0].line_end, LineEnd::CrLf);
  EXPECT_EQ(l.continuations[0].backslash.column, 6u);
  EXPECT_FALSE(s.next(l));
}

TEST(Scanner, BackslashBeforeLoneCrContinues) {
  const auto lines = scan("p 1 \\\r2 3\r");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].words, (Words{"p", "1", "2", "3"}));
}

TEST(Scanner, BackslashAtEndOfBufferIsAWordByte) {
  Scanner s("p 1 2 3\\");
  LogicalLine l;
  ASSERT_TRUE(s.next(l));
  ASSERT_EQ(l.tokens.size(), 4u);
  EXPECT_EQ(l.tokens[3].text("p 1 2 3\\"), "3\\");
  EXPECT_TRUE(l.flags & kLineStrayBackslash);
  EXPECT_EQ(l.stray_backslash.column, 7u);
}

TEST(Scanner, BackslashFollowedByBlankIsAWord) {
  const std::string text = "p 1 2 \\ \n3\n";
  Scanner s(text);
  LogicalLine l;
  ASSERT_TRUE(s.next(l));
  ASSERT_EQ(l.tokens.size(), 4u);
  EXPECT_EQ(l.tokens[3].text(text), "\\");
  EXPECT_TRUE(l.flags & kLineStrayBackslash);
  ASSERT_TRUE(s.next(l));
  EXPECT_EQ(l.tokens.size(), 1u);
}

TEST(Scanner, CommentsContinueToo) {
  const auto lines = scan("# a comment \\\nstill the comment\nv a =\n");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].words, (Words{"#", "a", "comment", "still", "the", "comment"}));
}

TEST(Scanner, TokenizerBlanksAreSpaceTabVtFf) {
  const auto lines = scan("p\t1\v2\f3 \t 4\n");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].words, (Words{"p", "1", "2", "3", "4"}));
}

TEST(Scanner, NoQuotingNoEscapes) {
  const auto lines = scan("i \"my file.mgf\"\n");
  EXPECT_EQ(lines[0].words, (Words{"i", "\"my", "file.mgf\""}));
}

TEST(Scanner, PositionsOnContinuedLines) {
  const std::string text = "f a\\\n  bb \\\n\tc\n";
  Scanner s(text);
  LogicalLine l;
  ASSERT_TRUE(s.next(l));
  ASSERT_EQ(l.tokens.size(), 4u);
  const Token& b = l.tokens[2];
  EXPECT_EQ(b.line, 1u);
  EXPECT_EQ(b.column, 2u);
  EXPECT_EQ(b.offset, 7u);
  EXPECT_EQ(b.length, 2u);
  const Token& c = l.tokens[3];
  EXPECT_EQ(c.line, 2u);
  EXPECT_EQ(c.column, 1u);
  EXPECT_EQ(text.substr(c.offset, c.length), "c");
  EXPECT_EQ(l.byte_length(), text.size());
}

TEST(Scanner, RecordsNulAndEncoding) {
  static constexpr char raw[] = "p 1\0 2 3\n# caf\xc3\xa9\n# caf\xe9\n";
  const std::string text(raw, sizeof raw - 1);
  Scanner s(text);
  LogicalLine l;
  ASSERT_TRUE(s.next(l));
  EXPECT_TRUE(l.flags & kLineHasNul);
  EXPECT_EQ(l.first_nul.column, 3u);
  EXPECT_EQ(l.tokens.size(), 4u) << "a NUL does not truncate the line";
  ASSERT_TRUE(s.next(l));
  EXPECT_TRUE(l.flags & kLineNonAscii);
  EXPECT_FALSE(l.flags & kLineInvalidUtf8);
  EXPECT_EQ(l.first_non_ascii.column, 5u);
  ASSERT_TRUE(s.next(l));
  EXPECT_TRUE(l.flags & kLineInvalidUtf8);
  EXPECT_EQ(l.first_bad_utf8.column, 5u);
}

TEST(Scanner, InvalidUtf8Forms) {
  // overlong, surrogate, above U+10FFFF, truncated, lone continuation
  for (const char* bad : {"\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xe2\x82", "\x80"}) {
    const std::string text = std::string("# ") + bad + "\n";
    Scanner s(text);
    LogicalLine l;
    ASSERT_TRUE(s.next(l));
    EXPECT_TRUE(l.flags & kLineInvalidUtf8) << text;
  }
  const std::string good = "# \xe2\x82\xac \xf0\x9f\x98\x80\n";
  Scanner s(good);
  LogicalLine l;
  ASSERT_TRUE(s.next(l));
  EXPECT_FALSE(l.flags & kLineInvalidUtf8);
}

TEST(Scanner, ClassifiesTokens) {
  const std::string text = "cone a 1 b -.5e1 =\n";
  Scanner s(text);
  LogicalLine l;
  ASSERT_TRUE(s.next(l));
  ASSERT_EQ(l.tokens.size(), 6u);
  EXPECT_EQ(l.tokens[0].cls, TokenClass::Name);
  EXPECT_EQ(l.tokens[2].cls, TokenClass::Integer);
  EXPECT_EQ(l.tokens[4].cls, TokenClass::Float);
  EXPECT_EQ(l.tokens[5].cls, TokenClass::Other);
}

TEST(Scanner, SeekRestartsAtALine) {
  const std::string text = "a\nb c\nd\n";
  Scanner s(text);
  s.seek(2, 1);
  LogicalLine l;
  ASSERT_TRUE(s.next(l));
  EXPECT_EQ(l.first_line, 1u);
  EXPECT_EQ(l.tokens[1].text(text), "c");
}

}  // namespace
}  // namespace mgf::syntax
