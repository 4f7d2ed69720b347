// Rule selectors: the words that name a set of rules in configuration files, on the command line
// and in inline suppressions. One parser for all three, so that `MGF101`, `unknown-entity`,
// `syntax`, `MGF1` and `all` mean the same wherever they are written.
#pragma once

#include <bitset>
#include <optional>
#include <string>
#include <string_view>

#include "grammar/rules.hpp"

namespace mgf::lint {

// Enough bits for every rule of the catalog (a unit test checks the catalog fits).
inline constexpr std::size_t kMaxRules = 128;
using RuleSet = std::bitset<kMaxRules>;

inline std::size_t rule_index(RuleId id) {
  return static_cast<std::size_t>(id);
}

struct RuleSelector {
  std::string text;  // canonical spelling: a code ("MGF101"), a family ("syntax"), a code
                     // prefix ("MGF1"), or "all"
  RuleSet rules;     // the rules it names (never empty)
};

// Parses one selector, case-insensitively for codes, prefixes, families and `all`; rule names are
// the catalog's kebab-case names. nullopt if it names no rule.
std::optional<RuleSelector> parse_selector(std::string_view word);

// Every rule of the catalog.
RuleSet all_rules();

// The error message for a word parse_selector() rejected, with a suggestion when one is close.
std::string unknown_selector_message(std::string_view word);

}  // namespace mgf::lint
