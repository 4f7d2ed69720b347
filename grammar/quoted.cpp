#include "grammar/quoted.hpp"

#include <fmt/format.h>

#include "grammar/utf8.hpp"

namespace mgf {
namespace {}  // namespace

std::string quoted(std::string_view word, std::size_t max_bytes) {
  std::string out = "`";
  std::size_t i = 0;
  for (; i < word.size() && i < max_bytes;) {
    const auto c = static_cast<unsigned char>(word[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
      ++i;
    } else if (std::size_t len = c >= 0x80 ? utf8::sequence_length(word, i) : 0; len > 0) {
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
