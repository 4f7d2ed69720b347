// textDocument/hover for what the entity table knows without the context model: an entity
// keyword (its documentation and signature), one of its arguments (the signature with that
// argument highlighted, and the argument's documentation), and transform options and their
// operands in `xf`, `i` and `ies`; and, from the document's model (hover_model.cpp), names (what a
// colour, material or vertex holds at that line), include paths, and transform blocks.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "grammar/source_range.hpp"
#include "server/dispatch/method_table.hpp"
#include "server/documents/line_table.hpp"
#include "server/features/model_query.hpp"
#include "server/features/session.hpp"

namespace mgf::lsp {

struct HoverInfo {
  std::string markdown;
  Range range;  // the word hovered, in engine positions
  // The entity table's hover of the same word belongs after this one (an opening `xf`: what
  // this block does, then what the keyword means).
  bool then_keyword = false;
};

// Hover at byte `offset` of `text` (whose line table is `lines`); nullopt where there is nothing
// to say (blank space, comment text, unknown keywords, names). Pure; any text is valid input.
std::optional<HoverInfo> hover_at(std::string_view text, const LineTable& lines,
                                  std::uint32_t offset);

// Hover from the model at byte `offset` of the document: a colour, material or vertex name (the
// version it binds to and its values at that line), an `i`/`ies` path (the file and what it
// defines), an opening `xf` or a closing `xf`/`o` (the block, its world transform and instance
// count). nullopt elsewhere, or without a model. May rebuild the model up to the line (cost
// linear in the text before it); reads files only through the snapshot's source.
std::optional<HoverInfo> model_hover(const DocumentModel& dm, std::uint32_t offset);

// Markdown without emphasis and code marks, for clients that accept only plain text.
std::string markdown_to_plaintext(std::string_view markdown);

void register_hover(MethodTable& table, Session& session);

}  // namespace mgf::lsp
