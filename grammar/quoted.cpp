#include "grammar/quoted.hpp"

#include <fmt/format.h>

namespace mgf {
namespace {

// Length of the valid UTF-8 sequence starting at s[i] (above ASCII), or 0.
std::size_t utf8_sequence(std::string_view s, std::size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  std::size_t len = c >= 0xc2 && c <= 0xdf   ? 2
                    : c >= 0xe0 && c <= 0xef ? 3
                    : c >= 0xf0 && c <= 0xf4 ? 4
                                             : 0;
  if (len == 0 || i + len > s.size()) return 0;
  for (std::size_t k = 1; k < len; ++k)
    if ((static_cast<unsigned char>(s[i + k]) & 0xc0) != 0x80) return 0;
  return len;
}

}  // namespace

std::string quoted(std::string_view word, std::size_t max_bytes) {
  std::string out = "`";
  std::size_t i = 0;
  for (; i < word.size() && i < max_bytes;) {
    const auto c = static_cast<unsigned char>(word[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
      ++i;
    } else if (std::size_t len = c >= 0x80 ? utf8_sequence(word, i) : 0; len > 0) {
      out.append(word.substr(i, len));
      i += len;
    } else {
      out += fmt::format("\\x{:02X}", c);
      ++i;
    }
  }
  if (i < word.size()) out += "...";
  out += '`';
  return out;
}

}  // namespace mgf
