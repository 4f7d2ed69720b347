#include "server/documents/document.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <new>
#include <random>
#include <thread>

namespace mgf::lsp {
namespace {

// The line starts of random texts, line feeds at every alignment (the scan reads eight bytes at
// a time), with and without CRs, small and past the size from which the table reserves.
TEST(LineTable, StartsEqualANaiveScan) {
  std::mt19937 rng(11);
  for (const std::size_t size :
       {std::size_t{0}, std::size_t{1}, std::size_t{17}, std::size_t{300}, std::size_t{1} << 21}) {
    for (const char* alphabet : {"a\n", "ab\n\n\n", "a\r\n", "abcdefghijklmnopqrstuvwxyz\n\x80"}) {
      const std::string_view letters(alphabet);
      std::string text(size, ' ');
      for (char& c : text) c = letters[rng() % letters.size()];
      std::vector<std::uint32_t> expected{0};
      for (std::size_t i = 0; i < text.size(); ++i)
        if (text[i] == '\n' || (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n')))
          expected.push_back(static_cast<std::uint32_t>(i + 1));
      EXPECT_EQ(LineTable(text).starts(), expected) << size << " " << alphabet;
    }
  }
}

TEST(LineTable, LineEnds) {
  const LineTable t("a\nbc\r\nd\re\r\r\n");
  EXPECT_EQ(t.starts(), (std::vector<std::uint32_t>{0, 2, 6, 8, 10, 12}));
  EXPECT_EQ(t.line_text("a\nbc\r\nd\re\r\r\n", 1), "bc");
  EXPECT_EQ(t.line_text("a\nbc\r\nd\re\r\r\n", 4), "");
  EXPECT_EQ(t.line_of(0), 0u);
  EXPECT_EQ(t.line_of(5), 1u);
  EXPECT_EQ(t.line_of(6), 2u);
  EXPECT_EQ(t.line_of(99), 5u);
  EXPECT_EQ(LineTable("").line_count(), 1u);
}

// Applies `text.replace(begin, end-begin, insert)` both through the table and by rebuilding.
void check_edit(std::string text, std::uint32_t begin, std::uint32_t end,
                const std::string& insert) {
  LineTable table(text);
  text.replace(begin, end - begin, insert);
  table.apply_edit(text, begin, end, static_cast<std::uint32_t>(insert.size()));
  EXPECT_EQ(table.starts(), LineTable(text).starts())
      << "after replacing [" << begin << "," << end << ") by '" << insert << "'";
}

TEST(LineTable, EditsThatJoinOrSplitCrLf) {
  check_edit("a\rb", 2, 2, "\n");   // CR + inserted LF = one line end
  check_edit("a\r\nb", 2, 2, "x");  // splits CR LF into CR, x, LF
  check_edit("a\r\nb", 1, 2, "");   // deletes the CR of CR LF
  check_edit("a\r\nb", 2, 3, "");   // deletes the LF of CR LF
  check_edit("a\rb", 1, 1, "\r");   // CR CR
  check_edit("a\nb", 1, 1, "\r");   // CR before LF: joins
  check_edit("ab", 1, 1, "\r\n\r\n\n");
  check_edit("a\n\n\nb", 1, 4, "");
  check_edit("\r", 0, 0, "x");
  check_edit("x\r", 2, 2, "\n");
  check_edit("", 0, 0, "\n");
}

TEST(LineTable, RandomEditsMatchARebuild) {
  std::mt19937 rng(42);
  const std::string alphabet = "ab \r\n\n\\";
  std::string text = "v a =\n\tp 0 0 0\r\nf a b c\rsph a 1\n";
  LineTable table(text);
  for (int i = 0; i < 20000; ++i) {
    const auto begin = static_cast<std::uint32_t>(rng() % (text.size() + 1));
    const auto end = static_cast<std::uint32_t>(
        begin + rng() % (std::min<std::size_t>(4, text.size() - begin) + 1));
    std::string insert;
    for (std::uint32_t k = rng() % 4; k > 0; --k) insert += alphabet[rng() % alphabet.size()];
    text.replace(begin, end - begin, insert);
    table.apply_edit(text, begin, end, static_cast<std::uint32_t>(insert.size()));
    ASSERT_EQ(table.starts(), LineTable(text).starts()) << "edit " << i;
    if (text.size() > 300) text.resize(100), table.rebuild(text);
  }
}

// Whether the text is ASCII is known from the table (position conversions are then O(1)), and
// kept across edits: an inserted non-ASCII byte clears it, and it is never set wrongly.
TEST(LineTable, KnowsWhenTheTextIsAscii) {
  std::mt19937 rng(7);
  const std::string alphabet = "ab \r\n\x80\xc3\xa9";
  std::string text = "v a =\n\tp 0 0 0\n";
  LineTable table(text);
  EXPECT_TRUE(table.ascii());
  for (int i = 0; i < 5000; ++i) {
    const auto begin = static_cast<std::uint32_t>(rng() % (text.size() + 1));
    const auto end = static_cast<std::uint32_t>(
        begin + rng() % (std::min<std::size_t>(4, text.size() - begin) + 1));
    std::string insert;
    for (std::uint32_t k = rng() % 3; k > 0; --k)
      insert += alphabet[rng() % (i % 100 < 95 ? 5 : alphabet.size())];
    text.replace(begin, end - begin, insert);
    table.apply_edit(text, begin, end, static_cast<std::uint32_t>(insert.size()));
    const bool ascii = std::all_of(text.begin(), text.end(),
                                   [](char c) { return static_cast<unsigned char>(c) < 0x80; });
    if (table.ascii()) ASSERT_TRUE(ascii) << "edit " << i;
    if (text.size() > 300 || !table.ascii()) text = "p 1 2 3\n", table.rebuild(text);
    ASSERT_EQ(table.ascii(), std::all_of(text.begin(), text.end(), [](char c) {
                return static_cast<unsigned char>(c) < 0x80;
              }));
  }
}

// On an ASCII text the O(1) conversions answer as the walk along the line does, past the line's
// end and past the last line included (found by stress: a finding past the end of a 100 MB line
// walked it once per finding).
TEST(Document, AsciiConversionsEqualTheWalk) {
  const std::string text = "v a =\n\tp 0 0 0\r\nf a b c\rsph a 1";
  const Document ascii("u", "mgf", 1, text);
  const Document walked("u", "mgf", 1, text + "\xc3\xa9");  // the same lines, then a non-ASCII end
  ASSERT_TRUE(ascii.lines().ascii());
  ASSERT_FALSE(walked.lines().ascii());
  for (const PositionEncoding e : {PositionEncoding::Utf8, PositionEncoding::Utf16})
    for (std::uint32_t line = 0; line < 6; ++line)
      for (std::uint32_t column = 0; column < 12; ++column) {
        const ClientPosition c{line, column};
        if (line < 3) EXPECT_EQ(ascii.offset_of(c, e), walked.offset_of(c, e)) << line << column;
        const Position p{line, column, 0};
        if (line < 3)
          EXPECT_EQ(ascii.client_position(p, e), walked.client_position(p, e)) << line << column;
      }
  EXPECT_EQ(ascii.client_position({9, 0, 0}, PositionEncoding::Utf16), (ClientPosition{3, 7}));
}

TEST(Document, RangedAndFullChangesInUtf16) {
  // "é" is 2 bytes / 1 UTF-16 unit; the emoji 4 bytes / 2 units.
  Document d("file:///t.mgf", "mgf", 1, "c \xc3\xa9t\xc3\xa9\n# \xf0\x9f\x98\x80 x\n");
  using E = TextDocumentContentChangeEvent;
  ASSERT_TRUE(d.apply_change(E{ClientRange{{0, 3}, {0, 4}}, "T"}, PositionEncoding::Utf16));
  EXPECT_EQ(d.text(), "c \xc3\xa9T\xc3\xa9\n# \xf0\x9f\x98\x80 x\n");
  ASSERT_TRUE(d.apply_change(E{ClientRange{{1, 4}, {1, 6}}, "y"}, PositionEncoding::Utf16));
  EXPECT_EQ(d.text(), "c \xc3\xa9T\xc3\xa9\n# \xf0\x9f\x98\x80y\n");
  // Past the end of a line clamps to the line end; past the last line to the document end.
  ASSERT_TRUE(d.apply_change(E{ClientRange{{0, 40}, {0, 99}}, "!"}, PositionEncoding::Utf16));
  ASSERT_TRUE(d.apply_change(E{ClientRange{{9, 0}, {9, 0}}, "tail"}, PositionEncoding::Utf16));
  EXPECT_EQ(d.text(), "c \xc3\xa9T\xc3\xa9!\n# \xf0\x9f\x98\x80y\ntail");
  EXPECT_EQ(d.lines().line_count(), 3u);
  ASSERT_TRUE(d.apply_change(E{std::nullopt, "whole\n"}, PositionEncoding::Utf16));
  EXPECT_EQ(d.text(), "whole\n");
  EXPECT_EQ(d.lines().line_count(), 2u);
}

TEST(Document, PositionConversions) {
  const Document d("u", "mgf", 1, "ab\n\xc3\xa9\xf0\x9f\x98\x80z\n");
  EXPECT_EQ(d.offset_of({1, 3}, PositionEncoding::Utf16), 9u);
  EXPECT_EQ(d.offset_of({1, 3}, PositionEncoding::Utf8), 5u);
  const Position z{1, 6, 9};
  EXPECT_EQ(d.client_position(z, PositionEncoding::Utf16), (ClientPosition{1, 3}));
  EXPECT_EQ(d.client_position(z, PositionEncoding::Utf8), (ClientPosition{1, 6}));
  EXPECT_EQ(d.engine_position({1, 3}, PositionEncoding::Utf16), z);
  EXPECT_EQ(d.client_position({7, 0, 0}, PositionEncoding::Utf16), (ClientPosition{2, 0}))
      << "a line past the end maps to the end";
}

// A document whose line table is built on the second thread (threshold 0) answers exactly as
// one built inline, whatever comes first after opening it: a position query, an edit, a move,
// a full replacement, or nothing (destroyed while the build may still run).
TEST(Document, LineTableOnASecondThreadAnswersTheSame) {
  if (std::thread::hardware_concurrency() <= 1) GTEST_SKIP() << "one core: no second thread";
  using E = TextDocumentContentChangeEvent;
  // Each build waits a moment first, so that what follows the constructor meets it in progress.
  static std::atomic<int> builds{0};
  builds = 0;
  Document::before_line_build_for_tests = [] {
    ++builds;
    std::this_thread::sleep_for(std::chrono::microseconds(300));
  };
  std::mt19937 rng(5);
  const char* alphabet = "ab \n\n\r\xc3\xa9";
  for (int round = 0; round < 40; ++round) {
    std::string text(static_cast<std::size_t>(rng() % 5000), ' ');
    for (char& c : text) c = alphabet[rng() % 8];
    const Document inline_built("u", "mgf", 1, text, SIZE_MAX);
    const std::uint32_t lines = inline_built.lines().line_count();
    for (int first = 0; first < 7; ++first) {
      Document d("u", "mgf", 1, text, 0);
      const ClientPosition p{static_cast<std::uint32_t>(rng() % (lines + 1)),
                             static_cast<std::uint32_t>(rng() % 30)};
      switch (first) {
        case 0:  // a query
          EXPECT_EQ(d.offset_of(p, PositionEncoding::Utf16),
                    inline_built.offset_of(p, PositionEncoding::Utf16));
          EXPECT_EQ(d.lines().starts(), inline_built.lines().starts());
          break;
        case 1: {  // an edit, compared with the same edit on the inline document
          Document e("u", "mgf", 1, text, SIZE_MAX);
          ASSERT_TRUE(d.apply_change(E{ClientRange{p, p}, "x\ny"}, PositionEncoding::Utf16));
          ASSERT_TRUE(e.apply_change(E{ClientRange{p, p}, "x\ny"}, PositionEncoding::Utf16));
          EXPECT_EQ(d.text(), e.text());
          EXPECT_EQ(d.lines().starts(), e.lines().starts());
          EXPECT_EQ(d.lines().starts(), LineTable(d.text()).starts());
          break;
        }
        case 2: {  // moved away, then asked
          Document moved = std::move(d);
          EXPECT_EQ(moved.lines().starts(), inline_built.lines().starts());
          EXPECT_EQ(
              moved.client_position(inline_built.engine_position(p, PositionEncoding::Utf8),
                                    PositionEncoding::Utf8),
              inline_built.client_position(inline_built.engine_position(p, PositionEncoding::Utf8),
                                           PositionEncoding::Utf8));
          break;
        }
        case 3:  // replaced whole
          ASSERT_TRUE(d.apply_change(E{std::nullopt, "one\ntwo"}, PositionEncoding::Utf16));
          EXPECT_EQ(d.lines().line_count(), 2u);
          break;
        case 4: {  // assigned over another document whose build may still run
          Document other("u", "mgf", 1, text + "z\n", 0);
          other = std::move(d);
          EXPECT_EQ(other.lines().starts(), inline_built.lines().starts());
          break;
        }
        case 5:  // replaced by an assignment while its own build may still run
          d = Document("u", "mgf", 2, "x\ny\n", SIZE_MAX);
          EXPECT_EQ(d.lines().line_count(), 3u);
          break;
        default:  // nothing: the destructor joins the build
          break;
      }
    }
  }
  // Every document of threshold 0 was built on the thread: seven a round, and case 4's other.
  EXPECT_EQ(builds, 40 * 8);
  Document::before_line_build_for_tests = nullptr;
}

// A build that fails on the second thread (out of memory) does not end the process: the table is
// built again where it is first needed, as for a small document.
TEST(Document, AFailedBuildOnTheSecondThreadIsDoneAgainInline) {
  if (std::thread::hardware_concurrency() <= 1) GTEST_SKIP() << "one core: no second thread";
  Document::before_line_build_for_tests = [] { throw std::bad_alloc(); };
  const std::string text = "a\nbc\r\nd\re\n";
  const Document d("u", "mgf", 1, text, 0);
  EXPECT_EQ(d.lines().starts(), LineTable(text).starts());
  Document::before_line_build_for_tests = nullptr;
}

}  // namespace
}  // namespace mgf::lsp
