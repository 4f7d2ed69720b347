// Incremental analysis, first tier: edits that change only the layout of a document.
//
// The engine's meaning of a line is a function of its words, its syntax verdict and its line
// end (ARCHITECTURE "Incremental analysis"), and a comment line means nothing to it. An edit that
// leaves every word of the lines it touches in place (blanks inserted or removed, lines
// re-indented, empty lines added or deleted), or changes only the text of comments, therefore
// leaves the model's state unchanged after those lines: the fold would retrace every
// step it took before, only at other columns and lines. So instead of analysing again, the server
// keeps the earlier model and maps positions through a LayoutMap per edit, re-running only what
// reads layout: the syntax checks and the trailing-blank rule on the touched lines. Each map
// spans only the lines one edit touched (the texts compared are the previous version and the
// current one), so edits scattered over a large file stay as cheap as the first.
//
// The check is conservative. Anything it cannot prove equal sends the edit to a full analysis:
// a word changed, added or removed outside a comment (or a comment turned into an entity, or a
// suppression comment typed); a backslash continuation or a CR in or next to the touched
// lines; syntax findings that differ (a line now over the reference's length limit); a line count
// change in a file whose messages quote line numbers; suppression comments anywhere in the file;
// a configured CR LF line-end style. tests/server/layout_edit_test.cpp proves that what it
// accepts gives exactly the diagnostics of a full analysis.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "grammar/source_range.hpp"
#include "server/analysis/text_change.hpp"

namespace mgf::lsp::analysis {

struct AnalysisInput;
struct AnalysisResult;
struct Snapshot;

// How the positions of one text (the base, which a model was built from) move to those of an
// edited text with the same words. Built by between(); immutable.
class LayoutMap {
 public:
  // The map from `base` to `current`, or nullopt when the two differ in more than layout (see
  // above). Costs a scan of the touched lines, plus a comparison of the two texts unless
  // `changed` says where they differ.
  static std::optional<LayoutMap> between(std::string_view base, std::string_view current,
                                          const std::optional<TextChange>& changed = {});

  // Base position -> current position (and back). Positions on a word keep their place in the
  // word; positions in blanks keep their distance from the word before, clamped to the blanks;
  // the end of a line stays the end of the line.
  Position to_current(const Position& p) const;
  Range to_current(const Range& r) const;
  std::uint32_t to_base_offset(std::uint32_t current_offset) const;

  // The touched lines: [begin, base_end) of the base and [begin, current_end) of the current
  // text, whole physical lines starting at line `first_line` of both.
  std::uint32_t begin() const { return begin_; }
  std::uint32_t base_end() const { return base_end_; }
  std::uint32_t current_end() const { return current_end_; }
  std::uint32_t first_line() const { return first_line_; }
  std::int64_t line_delta() const { return line_delta_; }
  std::int64_t byte_delta() const {
    return static_cast<std::int64_t>(current_end_) - static_cast<std::int64_t>(base_end_);
  }
  // The current text of the touched lines.
  std::string_view current_region() const { return current_region_; }
  bool in_base_region(std::uint32_t offset) const { return offset >= begin_ && offset < base_end_; }

 private:
  struct Word {
    std::uint32_t base_column, current_column, length;
  };
  // A touched line that has words, in both texts.
  struct Line {
    std::uint32_t base_line, current_line;      // physical line numbers
    std::uint32_t base_start, current_start;    // offsets of the line starts
    std::uint32_t base_length, current_length;  // bytes before the line end
    std::vector<Word> words;
  };
  Position map(const Position& p, bool forward) const;

  std::uint32_t begin_ = 0, base_end_ = 0, current_end_ = 0, first_line_ = 0;
  std::uint32_t base_lines_ = 0, current_lines_ = 0;  // physical lines in the touched ranges
  std::int64_t line_delta_ = 0;
  bool at_eof_ = false;  // the touched lines end the text without a line end
  std::vector<Line> lines_;
  std::string current_region_;
};

// The analysis of `input` made from `previous`, the last analysis of the same document (full or
// itself made by this function) with the same settings and files, when the document's text
// differs from the one `previous` describes only in layout: the same model with one more
// position map, the findings of `previous` mapped, the touched lines' syntax and trailing-blank
// findings computed afresh. nullopt when that cannot be proven, or after 1024 such reuses in a
// row (the caller then analyses in full). Never throws for any text.
std::optional<AnalysisResult> reanalyze_layout(const std::shared_ptr<const Snapshot>& previous,
                                               const AnalysisInput& input);

}  // namespace mgf::lsp::analysis
