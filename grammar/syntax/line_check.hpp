// Syntax checks of one logical line against the entity table: keyword, argument count and types,
// names, transform words, face contours, and the line-level limits (length, word count, NUL,
// encoding, stray backslashes). A pure function of the line: no state carries from one line to
// the next, which is what lets editors cache results per line.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "grammar/diagnostic.hpp"
#include "grammar/entities.hpp"
#include "grammar/syntax/scanner.hpp"

namespace mgf::syntax {

// The syntax layer's verdict on a line.
struct SyntaxLine {
  std::optional<Entity> entity;  // nullopt for blank lines and unknown keywords
  std::uint32_t errors = 0;      // error-severity diagnostics found on the line

  // The model interprets only lines that are free of syntax errors; the reference parser would
  // have stopped at the others.
  bool usable() const { return entity && errors == 0; }
};

// Logical-line byte limits (REFERENCE.md §1.3).
inline constexpr std::uint32_t kSpecMaxLineBytes = 4096;       // the specification
inline constexpr std::uint32_t kReferenceMaxLineBytes = 4094;  // what Radiance's parser accepts
inline constexpr std::size_t kMaxWords = 1023;                 // keyword included

// Checks `line` (scanned from `text`). Diagnostics go to `out`; with a null `out` the check only
// counts errors (a dry run, used to ask "would this be a valid entity?"). A `gate` decides which
// findings are stored (the model's per-rule cap); the verdict counts every error either way.
SyntaxLine check_line(const LogicalLine& line, std::string_view text, std::vector<Diagnostic>* out,
                      FindingGate* gate = nullptr);

namespace detail {
// The verdict on a line the checker would find nothing wrong with, decided in one pass over its
// words for the shapes that make up most of a file (positional numbers and names, `K name =`):
// the line's entity, which has no errors; nullopt when the line needs the full check.
// check_line() asks this first. (Only the entity is returned: an optional SyntaxLine comes
// back through memory, and that round trip cost a tenth of a mesh's analysis.)
std::optional<Entity> clean_verdict(const LogicalLine& line, std::string_view text);
// check_line() without that shortcut: what the shortcut is tested against.
SyntaxLine check_line_in_full(const LogicalLine& line, std::string_view text,
                              std::vector<Diagnostic>* out, FindingGate* gate = nullptr);
}  // namespace detail

// The keyword closest to an unknown one, for "did you mean" (case change, prefix, one edit).
std::optional<Entity> suggest_entity(std::string_view unknown_keyword);

// The file-level findings about line ends (CR-only line ends), once the whole buffer has been
// scanned. Appended to `out`.
void check_line_ends(const LineEndCounts& ends, std::vector<Diagnostic>& out);

// Runs the scanner and check_line() over a whole buffer and adds the file-level findings (line
// end portability). Diagnostics are appended in source order.
void check_syntax(std::string_view text, std::vector<Diagnostic>& out);

}  // namespace mgf::syntax
