// MGF's lexical rules, exactly as the reference parser applies them (REFERENCE.md §1.4, §1.7,
// §1.8): what a blank is, what an integer, a float and a name are, and how numbers convert.
//
// All functions here are pure, allocation-free and total: any byte string is a valid input.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace mgf::syntax {

// Class of a whole word. Every Integer is also a valid float; Name and the numbers are disjoint.
enum class TokenClass : std::uint8_t { Integer, Float, Name, Other };

// Facts about a numeric word found while classifying it (bits of Token::flags).
enum TokenFlag : std::uint8_t {
  kNumberOverflow = 1 << 0,   // non-zero and beyond the double range: converts to +-infinity
  kNumberUnderflow = 1 << 1,  // non-zero but converts to zero
  kNumberSubnormal = 1 << 2,  // converts to a subnormal double
};

struct WordClass {
  TokenClass cls = TokenClass::Other;
  std::uint8_t flags = 0;  // TokenFlag bits, only for Integer and Float
};

// Blanks of the reference tokenizer inside a physical line: space, TAB, VT, FF. (LF and CR end
// lines; see scanner.hpp.)
constexpr bool is_blank(unsigned char c) {
  return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}

// `integer := sign? digit+`
bool is_integer_syntax(std::string_view word);
// `float := sign? (digit+ ('.' digit*)? | '.' digit+) (('e'|'E') sign? digit+)?`
bool is_float_syntax(std::string_view word);
// `name := '_'* letter graph*` with letter ASCII A-Z/a-z and graph ASCII 0x21..0x7E.
bool is_name(std::string_view word);

// Classifies a word and, for numbers, whether its value leaves the normal double range. Fast path:
// a number whose decimal exponent and digit count keep it far from the limits is not converted.
WordClass classify_word(std::string_view word);

// Converts a word of float syntax (precondition: is_float_syntax) to the nearest double, correctly
// rounded and independent of the C locale. Overflow gives +-infinity and underflow +-0 or the
// nearest subnormal, as IEEE rounding dictates; classify_word() reports both.
double parse_float(std::string_view word);

// Converts a word of integer syntax to a 64-bit value; nullopt when it does not fit.
std::optional<std::int64_t> parse_integer(std::string_view word);

// What C's atoi reads of any word: an optional sign and the digits after it (0 when there are
// none), saturated to 64 bits as glibc's strtol saturates. Radiance's parser reads array counts
// so, unchecked (REFERENCE.md §4.6).
std::int64_t reference_atoi(std::string_view word);

// The instances Radiance's parser makes of an array count it read as `count`: a 16-bit short,
// and one instance for a value below 1.
inline std::int64_t reference_array_instances(std::int64_t count) {
  const auto stored = static_cast<std::int16_t>(static_cast<std::uint16_t>(count));
  return stored < 1 ? 1 : stored;
}

}  // namespace mgf::syntax
