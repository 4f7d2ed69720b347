// Number and name syntax (REFERENCE.md §1.7, §1.8) and correctly rounded conversion.
#include "grammar/syntax/lexical.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <clocale>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

namespace mgf::syntax {
namespace {

// Every example REFERENCE.md §1.7 lists as verified against the reference, and a few more edges.
TEST(NumberSyntax, AcceptedFloats) {
  for (const char* w : {"1", "+1", "-1", "007", ".5", "5.", "+.5", "-.5e3", "1e5", "1E+5", "1e-5",
                        "5.e3", "1e999", "0", "-0", "0.0", "00.00e00", "1.5E-3"})
    EXPECT_TRUE(is_float_syntax(w)) << w;
}

TEST(NumberSyntax, RejectedFloats) {
  for (const char* w : {"1e",  "1e+", ".",   "-",   "+",     ".e5", "0x10", "1.5.2", "1e5.",
                        "1,5", "1d5", "inf", "nan", "--5",   "",    "+-5",  "1e5e5", "e5",
                        "1 ",  " 1",  "1f",  "5..", "1e++5", "1.e", "-.",   "0x1p3", "١"})
    EXPECT_FALSE(is_float_syntax(w)) << w;
}

TEST(NumberSyntax, Integers) {
  for (const char* w : {"1", "+1", "-1", "007", "0", "-0", "123456789012345678901234567890"})
    EXPECT_TRUE(is_integer_syntax(w)) << w;
  for (const char* w : {"1.0", "1.", ".1", "1e3", "+", "-", "", "1a", "0x1", "1 "})
    EXPECT_FALSE(is_integer_syntax(w)) << w;
}

TEST(NameSyntax, ReferenceExamples) {
  for (const char* w : {"a", "A1", "fc.xy", "a-b", "a/b", "a=b", "a#", "_a", "__a", "Z~", "a\\b"})
    EXPECT_TRUE(is_name(w)) << w;
  for (const char* w : {"_", "__", "_1", "1a", "-a", "=", "", "caf\xc3\xa9", "\xc3\xa9t\xc3\xa9",
                        "a\x7f", "a\x01", "a b", ".a", "#a"})
    EXPECT_FALSE(is_name(w)) << w;
}

// Every single byte, as nlohmann does for its lexer: the class of a one-byte word.
TEST(Classify, EverySingleByte) {
  for (int b = 0; b < 256; ++b) {
    const char c = static_cast<char>(b);
    const std::string w(1, c);
    const TokenClass cls = classify_word(w).cls;
    if (b >= '0' && b <= '9')
      EXPECT_EQ(cls, TokenClass::Integer) << b;
    else if ((b >= 'a' && b <= 'z') || (b >= 'A' && b <= 'Z'))
      EXPECT_EQ(cls, TokenClass::Name) << b;
    else
      EXPECT_EQ(cls, TokenClass::Other) << b;
  }
}

TEST(Classify, Classes) {
  EXPECT_EQ(classify_word("12").cls, TokenClass::Integer);
  EXPECT_EQ(classify_word("-12").cls, TokenClass::Integer);
  EXPECT_EQ(classify_word("1.").cls, TokenClass::Float);
  EXPECT_EQ(classify_word("1e3").cls, TokenClass::Float);
  EXPECT_EQ(classify_word("e3").cls, TokenClass::Name);
  EXPECT_EQ(classify_word("_x1").cls, TokenClass::Name);
  EXPECT_EQ(classify_word("=").cls, TokenClass::Other);
  EXPECT_EQ(classify_word("-t").cls, TokenClass::Other);
  EXPECT_EQ(classify_word("").cls, TokenClass::Other);
}

TEST(Classify, RangeFlags) {
  EXPECT_EQ(classify_word("1e999").flags, kNumberOverflow);
  EXPECT_EQ(classify_word("-1e309").flags, kNumberOverflow);
  EXPECT_EQ(classify_word(std::string(400, '9')).flags, kNumberOverflow);
  EXPECT_EQ(classify_word("1e-400").flags, kNumberUnderflow);
  EXPECT_EQ(classify_word("-2e-324").flags, kNumberUnderflow);
  EXPECT_EQ(classify_word("4e-320").flags, kNumberSubnormal);
  EXPECT_EQ(classify_word("2.2e-308").flags, kNumberSubnormal);  // just below DBL_MIN
  EXPECT_EQ(classify_word("2.3e-308").flags, 0);
  EXPECT_EQ(classify_word("1.7e308").flags, 0);
  EXPECT_EQ(classify_word("0e999999").flags, 0);  // zero stays zero
  EXPECT_EQ(classify_word("0." + std::string(500, '0')).flags, 0);
  EXPECT_EQ(classify_word("0." + std::string(330, '0') + "1").flags, kNumberUnderflow);
  EXPECT_EQ(classify_word("1e99999999999999999999").flags, kNumberOverflow);  // saturating exponent
  EXPECT_EQ(classify_word("123.456").flags, 0);
}

TEST(ParseFloat, ExactValues) {
  EXPECT_EQ(parse_float("+.5"), 0.5);
  EXPECT_EQ(parse_float("5."), 5.0);
  EXPECT_EQ(parse_float("-.5e3"), -500.0);
  EXPECT_EQ(parse_float("007"), 7.0);
  EXPECT_EQ(parse_float("1E+5"), 1e5);
  EXPECT_TRUE(std::signbit(parse_float("-0")));
  EXPECT_EQ(parse_float("1e999"), std::numeric_limits<double>::infinity());
  EXPECT_EQ(parse_float("-1e999"), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(parse_float("1e-400"), 0.0);
  EXPECT_TRUE(std::signbit(parse_float("-1e-400")));
  EXPECT_EQ(parse_float("4.9406564584124654e-324"), std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(parse_float("2.2250738585072014e-308"), std::numeric_limits<double>::min());
  EXPECT_EQ(parse_float("1.7976931348623157e308"), std::numeric_limits<double>::max());
  // Near-halfway cases that naive digit accumulation gets wrong.
  EXPECT_EQ(parse_float("9007199254740993"), 9007199254740992.0);
  EXPECT_EQ(parse_float("2.47032822920623272e-324"), 0.0);
  EXPECT_EQ(parse_float("2.4703282292062328e-324"), std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(parse_float("0.1"), 0.1);
}

// T-num-1 of numerics.md: the %.17g form of any finite double parses back bit for bit.
TEST(ParseFloat, RoundTripsRandomBitPatterns) {
  std::mt19937_64 rng(20261213);
  char buf[64];
  for (int i = 0; i < 200000; ++i) {
    const double d = std::bit_cast<double>(rng());
    if (!std::isfinite(d)) continue;
    std::snprintf(buf, sizeof buf, "%.17g", d);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(parse_float(buf)), std::bit_cast<std::uint64_t>(d))
        << buf;
  }
}

// T-num-2: agrees with glibc strtod (correctly rounded) on long and short decimal strings.
TEST(ParseFloat, AgreesWithStrtod) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> digits(1, 30), exp(-340, 320), digit(0, 9);
  for (int i = 0; i < 100000; ++i) {
    std::string w;
    const int n = digits(rng);
    for (int k = 0; k < n; ++k) w += static_cast<char>('0' + digit(rng));
    if (i % 3 == 0) w = w.substr(0, w.size() / 2) + "." + w.substr(w.size() / 2);
    w += 'e';
    w += std::to_string(exp(rng));
    ASSERT_TRUE(is_float_syntax(w)) << w;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(parse_float(w)),
              std::bit_cast<std::uint64_t>(std::strtod(w.c_str(), nullptr)))
        << w;
  }
}

// T-num-4: the process locale never changes how numbers read.
TEST(ParseFloat, IgnoresLocale) {
  const char* names[] = {"de_DE.UTF-8", "fr_FR.UTF-8", "de_DE", "C.UTF-8"};
  const char* set = nullptr;
  for (const char* n : names)
    if ((set = std::setlocale(LC_NUMERIC, n))) break;
  EXPECT_EQ(parse_float("1.5"), 1.5);
  // This one takes the strtod_l fallback (from_chars reports it out of range).
  EXPECT_EQ(parse_float("2.4703282292062328e-324"), std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(parse_float("-1.5e999"), -std::numeric_limits<double>::infinity());
  std::setlocale(LC_NUMERIC, "C");
  if (!set) GTEST_SKIP() << "no comma-decimal locale installed; checked with the C locale only";
}

TEST(ParseInteger, Range) {
  EXPECT_EQ(parse_integer("+17"), 17);
  EXPECT_EQ(parse_integer("-0"), 0);
  EXPECT_EQ(parse_integer("9223372036854775807"), std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(parse_integer("9223372036854775808"), std::nullopt);
  EXPECT_EQ(parse_integer("1.0"), std::nullopt);
}

TEST(Lexical, ReferenceAtoi) {
  // C's atoi on a whole word, saturating as glibc's strtol does (then the 16-bit array count).
  const struct {
    const char* word;
    std::int64_t value, instances;
  } cases[] = {
      {"2.5", 2, 2},
      {"1e3", 1, 1},
      {"x", 0, 1},
      {"", 0, 1},
      {"+", 0, 1},
      {"-", 0, 1},
      {"+3x", 3, 3},
      {"-7.5", -7, 1},
      {"32767", 32767, 32767},
      {"32768", 32768, 1},  // -32768
      {"65537", 65537, 1},
      {"65538.5", 65538, 2},
      {"9223372036854775807", std::numeric_limits<std::int64_t>::max(), 1},
      {"99999999999999999999999", std::numeric_limits<std::int64_t>::max(), 1},
      {"-9223372036854775808", std::numeric_limits<std::int64_t>::min(), 1},
      {"-99999999999999999999999", std::numeric_limits<std::int64_t>::min(), 1},
      {"3000000000", 3000000000, 24064},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(reference_atoi(c.word), c.value) << c.word;
    EXPECT_EQ(reference_array_instances(reference_atoi(c.word)), c.instances) << c.word;
  }
}

}  // namespace
}  // namespace mgf::syntax
