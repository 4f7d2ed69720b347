// UTF-8 as Unicode defines its well-formed byte sequences (The Unicode Standard, Table 3-7): no
// overlong forms, no surrogates, nothing above U+10FFFF. One definition for every layer: the
// scanner's invalid-UTF-8 finding, words quoted in messages and reports, the server's check of
// JSON strings and its UTF-16 columns.
#pragma once

#include <cstddef>
#include <string_view>

namespace mgf::utf8 {

// Length (1 to 4) of the well-formed sequence that starts at s[i], or 0 when none does there (a
// stray continuation byte, an overlong form, a surrogate, a value above U+10FFFF, a sequence cut
// short by the end of `s`). Requires i < s.size().
constexpr std::size_t sequence_length(std::string_view s, std::size_t i) {
  const auto b0 = static_cast<unsigned char>(s[i]);
  if (b0 < 0x80) return 1;
  std::size_t n;
  unsigned char lo = 0x80, hi = 0xbf;  // the allowed range of the second byte
  if (b0 >= 0xc2 && b0 <= 0xdf) {
    n = 2;
  } else if (b0 >= 0xe0 && b0 <= 0xef) {
    n = 3;
    if (b0 == 0xe0) lo = 0xa0;  // overlong below U+0800
    if (b0 == 0xed) hi = 0x9f;  // surrogates
  } else if (b0 >= 0xf0 && b0 <= 0xf4) {
    n = 4;
    if (b0 == 0xf0) lo = 0x90;  // overlong below U+10000
    if (b0 == 0xf4) hi = 0x8f;  // above U+10FFFF
  } else {
    return 0;
  }
  if (s.size() - i < n) return 0;
  const auto b1 = static_cast<unsigned char>(s[i + 1]);
  if (b1 < lo || b1 > hi) return 0;
  for (std::size_t k = 2; k < n; ++k) {
    const auto b = static_cast<unsigned char>(s[i + k]);
    if (b < 0x80 || b > 0xbf) return 0;
  }
  return n;
}

// UTF-16 code units of s[0, byte_column), the unit of LSP's default positions and of SARIF's
// columns: 2 for a four-byte sequence, 1 for any other character, and 1 for each byte that
// starts no well-formed sequence (as a decoder's replacement character). A column past the end
// of `s` counts as the end; one inside a character counts up to that character's start. One
// definition for the server and the reports, so that they cannot drift apart.
constexpr std::size_t utf16_units_before(std::string_view s, std::size_t byte_column) {
  const std::size_t limit = byte_column < s.size() ? byte_column : s.size();
  std::size_t units = 0, i = 0;
  while (i < limit) {
    std::size_t n = sequence_length(s, i);
    if (n == 0) n = 1;
    if (i + n > limit) break;
    units += n == 4 ? 2 : 1;
    i += n;
  }
  return units;
}

}  // namespace mgf::utf8
