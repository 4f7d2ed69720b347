#include "server/documents/document.hpp"

#include <algorithm>
#include <utility>

namespace mgf::lsp {
namespace {

ClientPosition to_client(std::string_view text, const LineTable& lines, const Position& p,
                         PositionEncoding encoding) {
  if (p.line >= lines.line_count()) {
    const std::uint32_t last = lines.line_count() - 1;
    return {last, to_client_column(lines.line_text(text, last), UINT32_MAX, encoding)};
  }
  return {p.line, to_client_column(lines.line_text(text, p.line), p.column, encoding)};
}

}  // namespace

Document::Document(std::string uri, std::string language_id, std::int64_t version, std::string text)
    : uri_(std::move(uri)),
      language_id_(std::move(language_id)),
      version_(version),
      text_(std::move(text)),
      lines_(text_) {
  // Head room, so that the first edits of a large file do not reallocate (and page-fault) the
  // whole buffer; typing grows a document by far less than 1/64 of its size.
  text_.reserve(text_.size() + text_.size() / 64 + 256);
}

bool Document::apply_change(TextDocumentContentChangeEvent change, PositionEncoding encoding) {
  if (!change.range) {
    if (change.text.size() > kMaxDocumentBytes) return false;
    text_ = std::move(change.text);
    lines_.rebuild(text_);
    return true;
  }
  const std::uint32_t begin = offset_of(change.range->start, encoding);
  const std::uint32_t end = std::max(begin, offset_of(change.range->end, encoding));
  if (text_.size() - (end - begin) + change.text.size() > kMaxDocumentBytes) return false;
  text_.replace(begin, end - begin, change.text);
  lines_.apply_edit(text_, begin, end, static_cast<std::uint32_t>(change.text.size()));
  return true;
}

std::uint32_t Document::offset_of(ClientPosition p, PositionEncoding encoding) const {
  if (p.line >= lines_.line_count()) return static_cast<std::uint32_t>(text_.size());
  return lines_.line_start(p.line) +
         to_byte_column(lines_.line_text(text_, p.line), p.character, encoding);
}

Position Document::engine_position(ClientPosition p, PositionEncoding encoding) const {
  const std::uint32_t offset = offset_of(p, encoding);
  const std::uint32_t line = lines_.line_of(offset);
  return {line, offset - lines_.line_start(line), offset};
}

ClientPosition Document::client_position(const Position& p, PositionEncoding encoding) const {
  return to_client(text_, lines_, p, encoding);
}

ClientRange Document::client_range(const Range& r, PositionEncoding encoding) const {
  return {client_position(r.start, encoding), client_position(r.end, encoding)};
}

ClientRange client_range_in(std::string_view text, const LineTable& lines, const Range& r,
                            PositionEncoding encoding) {
  return {to_client(text, lines, r.start, encoding), to_client(text, lines, r.end, encoding)};
}

}  // namespace mgf::lsp
