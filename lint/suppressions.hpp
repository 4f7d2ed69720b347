// Inline suppressions: whole-line MGF comments that hide findings (MGF has no trailing comments,
// so a directive is always a line of its own, and every MGF reader already ignores it).
//
//   # mgflint: disable-next-line CODE[,CODE...]   the next logical line that is not a directive
//   # mgflint: disable CODE[,CODE...]             from here to the matching `enable` (or the end)
//   # mgflint: enable CODE[,CODE...]
//   # mgflint: disable-file CODE[,CODE...]        the whole file, wherever the comment is
//
// CODE is anything a rule selector accepts (MGF101, unknown-entity, portability, MGF5, all). A
// reason may follow ` -- `. Malformed directives are reported (MGF602 invalid-suppression), and so
// is every selector that suppressed nothing (MGF601 unused-suppression), because a stale
// suppression would silently hide the next real problem on that line.
//
// Part of the lint library so that mgflint and the language server suppress identically.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "grammar/diagnostic.hpp"
#include "lint/rule_selector.hpp"

namespace mgf::lint {

enum class DirectiveKind : std::uint8_t { DisableNextLine, Disable, Enable, DisableFile };

// One selector of a directive, with the physical lines it covers (inclusive).
struct SuppressionEntry {
  RuleSelector selector;
  Range range;  // the selector word in the comment
  DirectiveKind kind = DirectiveKind::Disable;
  std::uint32_t first_line = 0, last_line = 0;
  bool used = false;
};

struct Suppressions {
  std::vector<SuppressionEntry> entries;  // in source order; Enable entries are not kept
  std::vector<Diagnostic> problems;       // MGF602 findings, in source order

  bool empty() const { return entries.empty() && problems.empty(); }

  // True if some entry covers `d` (its rule, and the line where it starts); marks every such
  // entry used.
  bool suppress(const Diagnostic& d);
};

// Reads the directives of a file. Pure function of the text; cheap when the text never mentions
// `mgflint`.
Suppressions parse_suppressions(std::string_view text);

// The MGF601 finding for an entry that suppressed nothing. `enabled` tells whether the rules it
// names are enabled at all, which changes what the message says.
Diagnostic unused_suppression(const SuppressionEntry& entry, bool enabled);

}  // namespace mgf::lint
