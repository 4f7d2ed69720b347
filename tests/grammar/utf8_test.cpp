// grammar/utf8.hpp against the well-formed byte sequences of The Unicode Standard, Table 3-7:
// each boundary of each row, and the ill-formed sequences just outside them.
#include "grammar/utf8.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mgf {
namespace {

struct Case {
  const char* name;
  std::string bytes;
  std::size_t length;  // of the sequence at offset 0; 0: ill-formed
};

TEST(Utf8, SequenceLengthFollowsTable3_7) {
  const Case cases[] = {
      {"ASCII", "a", 1},
      {"NUL", std::string(1, '\0'), 1},
      {"U+0080", "\xc2\x80", 2},
      {"U+07FF", "\xdf\xbf", 2},
      {"overlong 2-byte C0", "\xc0\x80", 0},
      {"overlong 2-byte C1", "\xc1\xbf", 0},
      {"U+0800", "\xe0\xa0\x80", 3},
      {"overlong 3-byte", "\xe0\x9f\xbf", 0},
      {"U+D7FF", "\xed\x9f\xbf", 3},
      {"surrogate U+D800", "\xed\xa0\x80", 0},
      {"surrogate U+DFFF", "\xed\xbf\xbf", 0},
      {"U+E000", "\xee\x80\x80", 3},
      {"U+FFFF", "\xef\xbf\xbf", 3},
      {"U+10000", "\xf0\x90\x80\x80", 4},
      {"overlong 4-byte", "\xf0\x8f\xbf\xbf", 0},
      {"U+10FFFF", "\xf4\x8f\xbf\xbf", 4},
      {"above U+10FFFF", "\xf4\x90\x80\x80", 0},
      {"F5 lead", "\xf5\x80\x80\x80", 0},
      {"stray continuation", "\x80", 0},
      {"truncated 2-byte", "\xc3", 0},
      {"truncated 4-byte", "\xf0\x9f\x98", 0},
      {"bad third byte", "\xe2\x82\x28", 0},
      {"bad fourth byte", "\xf0\x9f\x98\x41", 0},
  };
  for (const Case& c : cases) EXPECT_EQ(utf8::sequence_length(c.bytes, 0), c.length) << c.name;
}

TEST(Utf8, ReadsFromAnOffsetAndStopsAtTheEnd) {
  const std::string s = "x\xc3\xa9y\xe2\x82";
  EXPECT_EQ(utf8::sequence_length(s, 1), 2u);
  EXPECT_EQ(utf8::sequence_length(s, 3), 1u);
  EXPECT_EQ(utf8::sequence_length(s, 4), 0u) << "cut short by the end of the view";
  static_assert(utf8::sequence_length("\xe2\x82\xac", 0) == 3, "usable in constant expressions");
}

TEST(Utf8, Utf16UnitsBeforeAByteColumn) {
  // "aé€😀" then a stray continuation byte: 1 + 2 + 3 + 4 + 1 bytes, 1 + 1 + 1 + 2 + 1 units.
  const std::string s = "a\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80\x80";
  struct Column {
    std::size_t bytes, units;
  };
  const Column columns[] = {
      {0, 0}, {1, 1}, {2, 1},                                     // inside é: up to its start
      {3, 2}, {5, 2}, {6, 3}, {8, 3}, {10, 5}, {11, 6}, {99, 6},  // past the end: the end
  };
  for (const Column& c : columns)
    EXPECT_EQ(utf8::utf16_units_before(s, c.bytes), c.units) << c.bytes;
  static_assert(utf8::utf16_units_before("\xf0\x9f\x98\x80", 4) == 2);
}

}  // namespace
}  // namespace mgf
