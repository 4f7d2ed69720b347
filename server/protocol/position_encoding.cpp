#include "server/protocol/position_encoding.hpp"

#include <algorithm>

#include "grammar/utf8.hpp"

namespace mgf::lsp {
namespace {

// Length of the valid UTF-8 sequence starting at line[i], or 1 when the byte does not start one
// (each such byte counts as one character, as a replacement character would).
std::size_t sequence_length(std::string_view line, std::size_t i) {
  return std::max<std::size_t>(1, utf8::sequence_length(line, i));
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
  return static_cast<std::uint32_t>(utf8::utf16_units_before(line, limit));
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
