// Automatic fixes: applying the edits findings carry, repeating until the file is stable, writing
// the result atomically, and showing it as a unified diff (--fix, --diff).
//
// Only safe fixes exist in the catalog: each one changes bytes that cannot alter what the scene
// means (a blank after `#`, the CR of a CR LF continuation, trailing blanks, line ends). Every
// other byte of the file is preserved exactly. Tests check that each fix yields a file that
// re-lints without the finding it fixed.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "grammar/diagnostic.hpp"
#include "grammar/model/file_source.hpp"
#include "lint/engine.hpp"

namespace mgf::lint {

// Applies to `text` the fixes of `diagnostics` that overlap no fix applied before them (in the
// given order); a fix is applied whole or not at all. Writes the result to `out` and returns the
// number of fixes applied.
std::size_t apply_fixes(std::string_view text, std::span<const Diagnostic> diagnostics,
                        std::string& out);

inline constexpr int kMaxFixRounds = 16;

struct FixOutcome {
  std::string text;       // the fixed text (equal to the input when nothing applied)
  std::size_t fixes = 0;  // fixes applied over all rounds
  bool changed = false;
};

// Lints the input `path` with `text` and applies its fixes, then lints the result again, until
// no fix applies (fixes may conflict, and one fix can make another possible). Findings in files
// the input includes are not fixed: only the input's own text changes.
FixOutcome fix_text(const std::string& path, std::string_view text, model::FileSource& files,
                    const LintOptions& options);

// Replaces the file at `path` (following symbolic links) by `text`: writes a temporary file in
// the same directory with the original's permissions, flushes it, and renames it over the
// original, so readers see the old or the new file, never a mixture. Sets `error` on failure.
bool write_atomically(const std::string& path, std::string_view text, std::string& error);

// A unified diff (`diff -u` format, 3 lines of context) from `before` to `after`, both shown as
// `name`; "" when they are equal. Lines are split at LF; a missing final LF is marked as diff
// does, so `patch` applies the output.
std::string unified_diff(std::string_view before, std::string_view after, std::string_view name);

}  // namespace mgf::lint
