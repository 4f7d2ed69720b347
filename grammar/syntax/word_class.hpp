// How the scanner and classify_word() decide where a word ends and what it is, fast. Internal to
// the syntax layer; the grammar itself is documented in lexical.hpp.
//
// Almost every word in real files is "clean": printable ASCII only (0x21..0x7E). The scanner
// finds the end of a clean word eight bytes at a time with SWAR bit tricks, then classifies it
// from its first byte: a letter starts a name (a clean word that starts with a letter is always a
// valid name), a digit, sign or point starts a number candidate, checked by one short pass over
// the number grammar. Words containing other bytes (controls, DEL, non-ASCII) take a byte-wise
// path and are never names or numbers.
#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string_view>

#include "grammar/swar.hpp"
#include "grammar/syntax/lexical.hpp"

namespace mgf::syntax::detail {

// What ends or separates words.
enum Separator : std::uint8_t { kWordByte, kBlankByte, kLfByte, kCrByte };
inline constexpr std::array<std::uint8_t, 256> kSeparator = [] {
  std::array<std::uint8_t, 256> t{};
  t[' '] = t['\t'] = t['\v'] = t['\f'] = kBlankByte;
  t['\n'] = kLfByte;
  t['\r'] = kCrByte;
  return t;
}();

constexpr bool is_clean(unsigned char c) {
  return c >= 0x21 && c <= 0x7e;
}
constexpr bool is_digit(unsigned char c) {
  return static_cast<unsigned char>(c - '0') < 10;
}
constexpr bool is_letter(unsigned char c) {
  return static_cast<unsigned char>((c | 0x20) - 'a') < 26;
}

// Bit 7 of each byte of the result is set for bytes of `x` that are not clean (below 0x21, DEL, or
// above 0x7E). Only the lowest set bit is exact, which is all a search for the first one needs.
constexpr std::uint64_t unclean_bytes(std::uint64_t x) {
  return swar::below(x, 0x21) | swar::equal(x, 0x7f) | (x & swar::kHigh);
}

// Offset of the first unclean byte in p[0..n), or n.
inline std::size_t clean_prefix(const unsigned char* p, std::size_t n) {
  return swar::find_first(p, n, unclean_bytes, [](unsigned char c) { return !is_clean(c); });
}

struct Classified {
  TokenClass cls;
  bool check_range;  // a number that might leave the normal double range
};

// Classifies the clean word w[0..n) (n > 0, every byte printable ASCII). With kTerminated the
// caller guarantees that w[n] is readable and not a digit, so the digit loops need no bounds check.
template <bool kTerminated = false>
inline Classified classify_clean(const unsigned char* w, std::size_t n) {
  const unsigned char c0 = w[0];
  if (is_letter(c0)) return {TokenClass::Name, false};
  if (c0 == '_') {
    std::size_t i = 1;
    while (i < n && w[i] == '_') ++i;
    return {i < n && is_letter(w[i]) ? TokenClass::Name : TokenClass::Other, false};
  }
  // sign? (digit+ ('.' digit*)? | '.' digit+) (('e'|'E') sign? digit+)?
  auto digits_from = [&](std::size_t i) {
    if constexpr (kTerminated) {
      while (is_digit(w[i])) ++i;
    } else {
      while (i < n && is_digit(w[i])) ++i;
    }
    return i;
  };
  std::size_t i = c0 == '+' || c0 == '-';
  const std::size_t int_start = i;
  i = digits_from(i);
  std::size_t digits = i - int_start;
  bool real = false;
  if (i < n && w[i] == '.') {
    real = true;
    const std::size_t frac_start = ++i;
    i = digits_from(i);
    digits += i - frac_start;
  }
  if (digits == 0) return {TokenClass::Other, false};
  std::size_t exp_digits = 0;
  if (i < n && (w[i] == 'e' || w[i] == 'E')) {
    real = true;
    ++i;
    if (i < n && (w[i] == '+' || w[i] == '-')) ++i;
    const std::size_t exp_start = i;
    i = digits_from(i);
    exp_digits = i - exp_start;
    if (exp_digits == 0) return {TokenClass::Other, false};
  }
  if (i != n) return {TokenClass::Other, false};
  // |log10(value)| <= |exponent| + digits: with at most two exponent digits and fewer than 190
  // bytes that stays below 290, far inside the normal range.
  return {real ? TokenClass::Float : TokenClass::Integer, n >= 190 || exp_digits >= 3};
}

// The TokenFlag bits of a number word (precondition: integer or float syntax).
std::uint8_t number_range_flags(std::string_view w);

}  // namespace mgf::syntax::detail
