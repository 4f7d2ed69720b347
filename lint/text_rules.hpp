// The checks that look at a file's bytes rather than at its entities: trailing blanks (MGF603,
// trailing-whitespace) and the configured line-end style (MGF604, line-end-style); plus the
// whole-file fix of MGF501 (cr-line-end), which the syntax layer reports once per file without
// keeping the position of every CR.
//
// They are style rules of the linter, not facts of the language, so they live in the lint
// library beside configuration (which decides the line-end style) rather than in grammar/. They
// are pure functions of the text, like the syntax layer.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/diagnostic.hpp"
#include "lint/config.hpp"

namespace mgf::lint {

// Trailing-blank findings listed per file: an exporter that ends every line with a blank would
// otherwise give a million-line mesh a million findings (5.9 s and 780 MB for the 31 MB mesh).
inline constexpr std::uint32_t kMaxTrailingFindings = 1000;

// Appends the trailing-whitespace findings (one per physical line, the first `max_trailing`;
// then one at the first line left out that counts the rest, and whose fix removes the blanks of
// every one of them; 0 lists all) and, unless `style` is Any, one line-end-style finding whose
// fix rewrites every line end of another kind. Each finding carries its fix.
void check_text(std::string_view text, LineEnds style, std::vector<Diagnostic>& out,
                std::uint32_t max_trailing = kMaxTrailingFindings);

// The message of the trailing-blank finding at the first line past the cap, which counts `more`
// lines (its own among them) after the first `kept`.
std::string trailing_summary_message(std::uint64_t more, std::uint32_t kept = kMaxTrailingFindings);

// Gives every MGF501 finding in `diagnostics` (made for `text`) its fix: each lone CR becomes LF.
void add_text_fixes(std::string_view text, std::vector<Diagnostic>& diagnostics);

}  // namespace mgf::lint
