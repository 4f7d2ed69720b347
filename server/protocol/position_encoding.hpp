// Client position encodings and the column conversions between them and the engine's byte
// columns (ARCHITECTURE invariant 4: the engine speaks (line, byte column); this is the one place
// that speaks the client's units).
//
// LSP counts `character` in UTF-16 code units unless the client offers another encoding in
// `general.positionEncodings` and the server picks it. We pick UTF-8 whenever it is offered (no
// conversion at all) and otherwise keep the mandatory UTF-16. Conversions work on one line's bytes
// and accept any bytes: a byte that is not part of a valid UTF-8 sequence counts as one code unit
// in either encoding, so positions stay monotonic and round-trip on arbitrary files.
#pragma once

#include <cstdint>
#include <string_view>

#include "server/protocol/json.hpp"

namespace mgf::lsp {

enum class PositionEncoding { Utf16, Utf8 };

// Chooses the encoding from the client's `capabilities` object (as sent in `initialize`).
PositionEncoding negotiate_position_encoding(const Json& client_capabilities);

// "utf-16" or "utf-8", as `ServerCapabilities.positionEncoding` spells it.
std::string_view encoding_name(PositionEncoding encoding);

// Number of `encoding` code units in `line[0, byte_column)`. A byte column past the end of the
// line counts as the end; one inside a multi-byte character counts up to that character's start.
std::uint32_t to_client_column(std::string_view line, std::uint32_t byte_column,
                               PositionEncoding encoding);

// Byte column of client column `character` on `line`. Past the end of the line it is the line's
// length (the LSP rule); a column inside a character (the second half of a UTF-16 surrogate pair,
// or a UTF-8 column inside a sequence) maps to the start of that character.
std::uint32_t to_byte_column(std::string_view line, std::uint32_t character,
                             PositionEncoding encoding);

}  // namespace mgf::lsp
