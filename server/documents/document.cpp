#include "server/documents/document.hpp"

#include <algorithm>
#include <system_error>
#include <utility>

#include "grammar/model/huge_pages.hpp"

namespace mgf::lsp {
namespace {

// Clients have no position inside a line end, nor past one on the same line; the engine does
// (its fixes replace a CR, or a CR LF, by LF). A byte column past the line's content is the end
// of the content while it is inside the line end, and the start of the next line from the byte
// after it; `end` moves a position between the CR and the LF of a CR LF forward rather than back,
// so that a range covering part of a line end covers all of it.
ClientPosition to_client(std::string_view text, const LineTable& lines, const Position& p,
                         PositionEncoding encoding, bool end = false) {
  if (p.line >= lines.line_count()) {
    const std::uint32_t last = lines.line_count() - 1;
    const std::string_view content = lines.line_text(text, last);
    if (lines.ascii()) return {last, static_cast<std::uint32_t>(content.size())};
    return {last, to_client_column(content, UINT32_MAX, encoding)};
  }
  const std::string_view content = lines.line_text(text, p.line);
  if (p.column > content.size() && p.line + 1 < lines.line_count()) {
    const std::uint64_t at = std::uint64_t{lines.line_start(p.line)} + p.column;
    const std::uint32_t next = lines.line_start(p.line + 1);
    if (at >= next || end) return {p.line + 1, 0};
  }
  if (lines.ascii())
    return {p.line, std::min(p.column, static_cast<std::uint32_t>(content.size()))};
  return {p.line, to_client_column(content, p.column, encoding)};
}

}  // namespace

struct Document::PendingLines {
  LineTable table;
  bool failed = false;   // the build threw (out of memory): table() builds it again, inline
  std::jthread builder;  // declared last: joined before the table goes
};

Document::Document(std::string uri, std::string language_id, std::int64_t version, std::string text,
                   std::size_t lines_thread_bytes)
    : uri_(std::move(uri)),
      language_id_(std::move(language_id)),
      version_(version),
      text_(std::make_shared<std::string>(std::move(text))) {
  // First, so that the buffer the builder reads never moves.
  text_->reserve(capacity_for(text_->size()));
  if (text_->size() >= lines_thread_bytes && std::thread::hardware_concurrency() > 1) {
    try {
      auto pending = std::make_unique<PendingLines>();
      pending->builder = std::jthread([p = pending.get(), text = std::string_view(*text_)] {
        try {
          if (before_line_build_for_tests) before_line_build_for_tests();
          p->table.rebuild(text);
        } catch (...) {
          p->failed = true;  // an exception must not leave the thread (std::terminate)
        }
      });
      pending_ = std::move(pending);
      return;
    } catch (const std::system_error&) {
      // No thread to be had: built here, as for a small text.
    }
  }
  lines_.rebuild(*text_);
}

Document::~Document() {
  pending_.reset();  // the build reads the text, which goes next
}
Document::Document(Document&&) noexcept = default;
Document& Document::operator=(Document&&) noexcept = default;

LineTable& Document::table() const {
  if (pending_) {
    pending_->builder.join();
    const bool failed = pending_->failed;
    if (!failed) lines_ = std::move(pending_->table);
    pending_.reset();
    // Where an allocation failure surfaces for a small document too, and is handled as one.
    if (failed) lines_.rebuild(*text_);
  }
  return lines_;
}

std::size_t Document::capacity_for(std::size_t size) {
  // Head room, so that the first edits of a large file do not reallocate (and page-fault) the
  // whole buffer; typing grows a document by far less than 1/64 of its size.
  return size + size / 64 + 256;
}

bool Document::apply_change(TextDocumentContentChangeEvent change, PositionEncoding encoding) {
  table();  // a pending build reads the text about to change
  if (!change.range) {
    if (change.text.size() > kMaxDocumentBytes) return false;
    const std::size_t old_size = text_->size();
    text_ = std::make_shared<std::string>(std::move(change.text));
    table().rebuild(*text_);
    if (tracking_)
      changed_ = analysis::TextChange{
          0, static_cast<std::uint32_t>(text_->size()),
          static_cast<std::int64_t>(text_->size()) - static_cast<std::int64_t>(old_size)};
    return true;
  }
  const std::uint32_t begin = offset_of(change.range->start, encoding);
  const std::uint32_t end = std::max(begin, offset_of(change.range->end, encoding));
  if (text_->size() - (end - begin) + change.text.size() > kMaxDocumentBytes) return false;
  if (text_.use_count() > 1) {
    // A snapshot holds this version: edit a copy, in a buffer this document used before and
    // nobody holds any more when there is one (its pages are mapped already: a fresh buffer of a
    // 100 MB document costs more in page faults than the copy itself).
    std::shared_ptr<std::string> next;
    for (std::shared_ptr<std::string>& spare : spares_)
      if (spare.use_count() == 1 && spare->capacity() >= text_->size() + change.text.size()) {
        next = std::move(spare);
        break;
      }
    std::erase(spares_, nullptr);
    if (!next) {
      next = std::make_shared<std::string>();
      next->reserve(capacity_for(text_->size()));
      // First touched by the copy below: in huge pages, that is a few faults, not one per 4 KiB.
      model::advise_huge_pages(next->data(), next->capacity());
    }
    next->assign(*text_);
    // The version left behind is a spare once its snapshot lets it go; two suffice (one may be
    // held by the snapshot of the last full analysis, whose model points into it).
    spares_.push_back(std::move(text_));
    if (spares_.size() > 2) spares_.erase(spares_.begin());
    text_ = std::move(next);
  }
  text_->replace(begin, end - begin, change.text);
  table().apply_edit(*text_, begin, end, static_cast<std::uint32_t>(change.text.size()));
  record_change(begin, end, change.text.size());
  return true;
}

void Document::record_change(std::uint32_t begin, std::uint32_t end, std::size_t inserted) {
  if (!tracking_) return;
  const std::int64_t growth = static_cast<std::int64_t>(inserted) - (end - begin);
  if (!changed_) {
    changed_ = analysis::TextChange{begin, static_cast<std::uint32_t>(begin + inserted), growth};
  } else {
    // The union with what earlier edits changed ([b, e) before this edit).
    const std::uint32_t b = std::min(changed_->begin, begin);
    const std::uint32_t e = std::max(changed_->end, end);
    changed_->begin = b;
    changed_->end = static_cast<std::uint32_t>(e + growth);
    changed_->growth += growth;
  }
  changed_->line = table().line_of(changed_->begin);
}

std::size_t Document::memory_bytes() const {
  std::size_t spare = 0;
  for (const auto& s : spares_)
    if (s.use_count() == 1) spare += s->capacity();  // the others belong to snapshots too
  return text_->capacity() + spare + table().memory_bytes();
}

std::shared_ptr<const std::string> Document::shared_text() const {
  tracking_ = true;
  changed_.reset();
  return text_;
}

std::optional<analysis::TextChange> Document::changed_since_shared() const {
  return changed_;
}

std::uint32_t Document::offset_of(ClientPosition p, PositionEncoding encoding) const {
  if (p.line >= table().line_count()) return static_cast<std::uint32_t>(text_->size());
  const std::string_view line = table().line_text(*text_, p.line);
  if (table().ascii())
    return table().line_start(p.line) +
           std::min(p.character, static_cast<std::uint32_t>(line.size()));
  return table().line_start(p.line) + to_byte_column(line, p.character, encoding);
}

Position Document::engine_position(ClientPosition p, PositionEncoding encoding) const {
  const std::uint32_t offset = offset_of(p, encoding);
  const std::uint32_t line = table().line_of(offset);
  return {line, offset - table().line_start(line), offset};
}

ClientPosition Document::client_position(const Position& p, PositionEncoding encoding) const {
  return to_client(*text_, table(), p, encoding);
}

ClientRange Document::client_range(const Range& r, PositionEncoding encoding) const {
  return client_range_in(*text_, table(), r, encoding);
}

ClientRange client_range_in(std::string_view text, const LineTable& lines, const Range& r,
                            PositionEncoding encoding) {
  return {to_client(text, lines, r.start, encoding),
          to_client(text, lines, r.end, encoding, /*end=*/true)};
}

TextEdit Document::whole_line_ends(TextEdit e) const {
  // Only a CR LF has an inside: the LF of one, with its CR before it.
  const auto inside = [&](std::uint32_t offset) {
    return offset > 0 && offset < text_->size() && (*text_)[offset] == '\n' &&
           (*text_)[offset - 1] == '\r';
  };
  if (inside(e.range.start.offset)) {
    const Position at = engine_position_of_offset(e.range.start.offset - 1);
    e.range.start = at;
    e.text.insert(0, "\r");
  }
  if (inside(e.range.end.offset) && e.range.end.offset > e.range.start.offset) {
    e.range.end = engine_position_of_offset(e.range.end.offset + 1);
    e.text += '\n';
  }
  return e;
}

Position Document::engine_position_of_offset(std::uint32_t offset) const {
  const LineTable& t = table();
  const std::uint32_t line = t.line_of(offset);
  return {line, offset - t.line_start(line), offset};
}

}  // namespace mgf::lsp
