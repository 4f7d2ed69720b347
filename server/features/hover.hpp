// textDocument/hover for what the entity table knows without the context model: an entity
// keyword (its documentation and signature), one of its arguments (the signature with that
// argument highlighted, and the argument's documentation), and transform options and their
// operands in `xf`, `i` and `ies`. Hover on names (what a colour, material or vertex holds at that
// line) needs the model and is not answered here.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "grammar/source_range.hpp"
#include "server/dispatch/method_table.hpp"
#include "server/documents/line_table.hpp"
#include "server/features/session.hpp"

namespace mgf::lsp {

struct HoverInfo {
  std::string markdown;
  Range range;  // the word hovered, in engine positions
};

// Hover at byte `offset` of `text` (whose line table is `lines`); nullopt where there is nothing
// to say (blank space, comment text, unknown keywords, names). Pure; any text is valid input.
std::optional<HoverInfo> hover_at(std::string_view text, const LineTable& lines,
                                  std::uint32_t offset);

// Markdown without emphasis and code marks, for clients that accept only plain text.
std::string markdown_to_plaintext(std::string_view markdown);

void register_hover(MethodTable& table, Session& session);

}  // namespace mgf::lsp
