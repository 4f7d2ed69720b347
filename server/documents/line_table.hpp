// Where each physical line of a document starts, kept up to date in place as edits arrive.
//
// Line ends are LF, CR LF and a lone CR, exactly as the MGF scanner and the LSP specification both
// define them, so engine line numbers and client line numbers are the same numbers. An edit
// re-scans only the bytes it replaced (plus the line it starts on, because an inserted LF can join
// a CR before it into one CR LF) and shifts the starts after it; nothing else is recomputed.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace mgf::lsp {

class LineTable {
 public:
  LineTable() : starts_{0} {}
  explicit LineTable(std::string_view text) { rebuild(text); }

  void rebuild(std::string_view text);

  // Updates the table after the bytes [begin, old_end) of the previous text were replaced by
  // `inserted_length` bytes; `text` is the new text. O(lines after the edit) for the shift,
  // O(edit size) for the scan.
  void apply_edit(std::string_view text, std::uint32_t begin, std::uint32_t old_end,
                  std::uint32_t inserted_length);

  std::uint32_t line_count() const { return static_cast<std::uint32_t>(starts_.size()); }
  std::uint32_t line_start(std::uint32_t line) const { return starts_[line]; }
  // The line containing byte `offset` (the last line for offsets at or past the end).
  std::uint32_t line_of(std::uint32_t offset) const;
  // Offset after the line's content, before its line end (`text` is the document's text).
  std::uint32_t content_end(std::string_view text, std::uint32_t line) const;
  // The line's content without its line end.
  std::string_view line_text(std::string_view text, std::uint32_t line) const;

  // Whether the text has no byte above 0x7F, so that byte, UTF-8 and UTF-16 columns are all the
  // same: position conversions are then O(1), not a walk along the line (a long line asked for
  // thousands of positions, one finding each, cost that many walks of it). Kept on edits; may
  // stay false after the last non-ASCII byte is deleted.
  bool ascii() const { return ascii_; }

  const std::vector<std::uint32_t>& starts() const { return starts_; }
  std::size_t memory_bytes() const { return starts_.capacity() * sizeof(std::uint32_t); }

 private:
  std::vector<std::uint32_t> starts_;  // starts_[0] == 0; strictly increasing
  bool ascii_ = true;
};

}  // namespace mgf::lsp
