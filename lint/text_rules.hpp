// The checks that look at a file's bytes rather than at its entities: trailing blanks (MGF603,
// trailing-whitespace) and the configured line-end style (MGF604, line-end-style); plus the
// whole-file fix of MGF501 (cr-line-end), which the syntax layer reports once per file without
// keeping the position of every CR.
//
// They are style rules of the linter, not facts of the language, so they live in the lint
// library beside configuration (which decides the line-end style) rather than in grammar/. They
// are pure functions of the text, like the syntax layer.
#pragma once

#include <string_view>
#include <vector>

#include "grammar/diagnostic.hpp"
#include "lint/config.hpp"

namespace mgf::lint {

// Appends the trailing-whitespace findings (one per physical line) and, unless `style` is Any,
// one line-end-style finding whose fix rewrites every line end of another kind. Each finding
// carries its fix.
void check_text(std::string_view text, LineEnds style, std::vector<Diagnostic>& out);

// Gives every MGF501 finding in `diagnostics` (made for `text`) its fix: each lone CR becomes LF.
void add_text_fixes(std::string_view text, std::vector<Diagnostic>& diagnostics);

}  // namespace mgf::lint
