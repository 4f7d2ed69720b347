#include "server/protocol/position_encoding.hpp"

namespace mgf::lsp {
namespace {

// Length of the valid UTF-8 sequence starting at line[i], or 1 when the byte does not start one
// (stray continuation byte, overlong form, surrogate, beyond U+10FFFF, truncated).
std::size_t sequence_length(std::string_view line, std::size_t i) {
  const auto b0 = static_cast<unsigned char>(line[i]);
  if (b0 < 0x80) return 1;
  std::size_t n;
  unsigned char lo = 0x80, hi = 0xbf;  // allowed range of the second byte
  if (b0 >= 0xc2 && b0 <= 0xdf) {
    n = 2;
  } else if (b0 >= 0xe0 && b0 <= 0xef) {
    n = 3;
    if (b0 == 0xe0) lo = 0xa0;
    if (b0 == 0xed) hi = 0x9f;
  } else if (b0 >= 0xf0 && b0 <= 0xf4) {
    n = 4;
    if (b0 == 0xf0) lo = 0x90;
    if (b0 == 0xf4) hi = 0x8f;
  } else {
    return 1;
  }
  if (i + n > line.size()) return 1;
  const auto b1 = static_cast<unsigned char>(line[i + 1]);
  if (b1 < lo || b1 > hi) return 1;
  for (std::size_t k = 2; k < n; ++k) {
    const auto b = static_cast<unsigned char>(line[i + k]);
    if (b < 0x80 || b > 0xbf) return 1;
  }
  return n;
}

// UTF-16 code units of a sequence of `length` bytes: 2 for four-byte (astral) characters.
std::uint32_t utf16_units(std::size_t length) {
  return length == 4 ? 2 : 1;
}

}  // namespace

PositionEncoding negotiate_position_encoding(const Json& client_capabilities) {
  const Json* offered = member_path(client_capabilities, {"general", "positionEncodings"});
  if (offered && offered->is_array())
    for (const Json& e : *offered)
      if (e.is_string() && e.get_ref<const std::string&>() == "utf-8")
        return PositionEncoding::Utf8;
  return PositionEncoding::Utf16;
}

std::string_view encoding_name(PositionEncoding encoding) {
  return encoding == PositionEncoding::Utf8 ? "utf-8" : "utf-16";
}

std::uint32_t to_client_column(std::string_view line, std::uint32_t byte_column,
                               PositionEncoding encoding) {
  const std::size_t limit = std::min<std::size_t>(byte_column, line.size());
  if (encoding == PositionEncoding::Utf8) {
    // Still snap to a character start, so both directions agree on where characters begin.
    std::size_t i = 0;
    while (i < limit) {
      const std::size_t n = sequence_length(line, i);
      if (i + n > limit) break;
      i += n;
    }
    return static_cast<std::uint32_t>(i);
  }
  std::uint32_t units = 0;
  std::size_t i = 0;
  while (i < limit) {
    const std::size_t n = sequence_length(line, i);
    if (i + n > limit) break;
    units += utf16_units(n);
    i += n;
  }
  return units;
}

std::uint32_t to_byte_column(std::string_view line, std::uint32_t character,
                             PositionEncoding encoding) {
  std::size_t i = 0;
  std::uint32_t units = 0;
  while (i < line.size()) {
    const std::size_t n = sequence_length(line, i);
    const std::uint32_t width =
        encoding == PositionEncoding::Utf8 ? static_cast<std::uint32_t>(n) : utf16_units(n);
    if (units + width > character) break;
    units += width;
    i += n;
  }
  return static_cast<std::uint32_t>(i);
}

}  // namespace mgf::lsp
