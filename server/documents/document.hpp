// An open document: its text, its line table, its version, and the conversions between client
// positions and engine positions (byte offsets, byte columns) that need both. A Document is
// used by one thread at a time: const methods too may update its caches and join the build of
// its line table.
//
// The text is one contiguous buffer because the syntax layer scans contiguous buffers; edits are
// applied in place (a ranged change moves the bytes after it once, which for the largest files we
// serve is a single memmove of at most the file size) and the line table is patched, not rebuilt.
// The buffer is shared with the snapshot of the analysis that read it (shared_text()), so an
// analysis copies nothing; the first edit after that copies the buffer once (copy on write), and
// the snapshot keeps the version it describes.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "grammar/diagnostic.hpp"
#include "grammar/source_range.hpp"
#include "server/analysis/text_change.hpp"
#include "server/documents/line_table.hpp"
#include "server/protocol/position_encoding.hpp"
#include "server/protocol/types.hpp"

namespace mgf::lsp {

// Documents must stay below the engine's 4 GiB offset range; we refuse far earlier.
inline constexpr std::size_t kMaxDocumentBytes = 1u << 30;

// From this size on, an opened document's line table is built on a second thread (below).
inline constexpr std::size_t kLinesOnAThreadBytes = std::size_t{4} << 20;

class Document {
 public:
  // A text of `lines_thread_bytes` or more has its line table built on a second thread, while
  // the first analysis (which needs only the text) runs: on the 100 MB mesh that is 40 ms off
  // the first diagnostics. Whatever reads or edits the table waits for it; nothing else does.
  // Tests move the threshold to compare.
  Document(std::string uri, std::string language_id, std::int64_t version, std::string text,
           std::size_t lines_thread_bytes = kLinesOnAThreadBytes);
  ~Document();
  Document(Document&&) noexcept;
  Document& operator=(Document&&) noexcept;

  // Test hook: when set, the second thread calls it before building a line table. A test slows
  // the build with it, so that what follows the constructor certainly meets a build in progress,
  // or throws from it, as a failed allocation would.
  inline static void (*before_line_build_for_tests)() = nullptr;

  const std::string& uri() const { return uri_; }
  const std::string& language_id() const { return language_id_; }
  std::int64_t version() const { return version_; }
  void set_version(std::int64_t v) { version_ = v; }
  std::string_view text() const { return *text_; }
  // The current text as an immutable buffer: valid for as long as it is held, whatever edits
  // follow (they go to a copy). Starts a new changed_since_shared() record.
  std::shared_ptr<const std::string> shared_text() const;
  // What the edits since the last shared_text() changed: nullopt when nothing did (or the text
  // was never shared).
  std::optional<analysis::TextChange> changed_since_shared() const;
  const LineTable& lines() const { return table(); }

  // Applies one content change. A change without a range replaces the whole text. Positions past
  // the end of a line or of the document are clamped, as the specification says. Takes the change
  // by value so a full-text change moves its text in instead of copying it. Returns false,
  // leaving the document unchanged, when the result would exceed kMaxDocumentBytes.
  bool apply_change(TextDocumentContentChangeEvent change, PositionEncoding encoding);

  // Byte offset of a client position (clamped).
  std::uint32_t offset_of(ClientPosition p, PositionEncoding encoding) const;
  // Engine position (line, byte column, offset) of a client position (clamped).
  Position engine_position(ClientPosition p, PositionEncoding encoding) const;
  // Client position of an engine position; uses the line and byte column, clamped to the document.
  ClientPosition client_position(const Position& p, PositionEncoding encoding) const;
  ClientRange client_range(const Range& r, PositionEncoding encoding) const;
  // `e` widened to whole line ends where it starts or ends between the CR and the LF of a CR LF
  // (the engine's fixes may delete a CR alone; a client cannot address that position), with the
  // text it writes adjusted to keep what it means.
  TextEdit whole_line_ends(TextEdit e) const;
  // Engine position of byte `offset` (clamped to the text).
  Position engine_position_of_offset(std::uint32_t offset) const;

  std::size_t memory_bytes() const;

 private:
  std::string uri_;
  std::string language_id_;
  std::int64_t version_;
  static std::size_t capacity_for(std::size_t size);
  void record_change(std::uint32_t begin, std::uint32_t end, std::size_t inserted);
  // The line table, once a build on the second thread (if any) has been joined.
  LineTable& table() const;
  // A build in progress: its thread, and the table it fills. It reads text_'s buffer, so it is
  // joined before that buffer can change or go: declared before text_, so that a move assignment
  // joins it first; the destructor joins it explicitly; apply_change waits for it.
  struct PendingLines;
  mutable std::unique_ptr<PendingLines> pending_;
  // Our own buffer, written only while nobody else holds it.
  std::shared_ptr<std::string> text_;
  std::vector<std::shared_ptr<std::string>> spares_;  // earlier buffers, for reuse (at most 2)
  mutable LineTable lines_;
  mutable bool tracking_ = false;
  mutable std::optional<analysis::TextChange> changed_;
};

// Converts positions of a text that is not an open document (an included file the analysis read
// from disk), with a line table built on demand.
ClientRange client_range_in(std::string_view text, const LineTable& lines, const Range& r,
                            PositionEncoding encoding);

}  // namespace mgf::lsp
