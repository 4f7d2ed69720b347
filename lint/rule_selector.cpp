#include "lint/rule_selector.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <vector>

#include "grammar/edit_distance.hpp"

namespace mgf::lint {
namespace {

std::string upper(std::string_view s) {
  std::string r(s);
  for (char& c : r) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return r;
}

std::string lower(std::string_view s) {
  std::string r(s);
  for (char& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

constexpr std::array kFamilies = {RuleFamily::Syntax,      RuleFamily::Reference,
                                  RuleFamily::Semantics,   RuleFamily::Physics,
                                  RuleFamily::Portability, RuleFamily::Style};

}  // namespace

RuleSet all_rules() {
  RuleSet s;
  for (const RuleInfo& r : rule_catalog()) s.set(rule_index(r.id));
  return s;
}

std::optional<RuleSelector> parse_selector(std::string_view word) {
  if (word.empty() || rule_catalog().size() > kMaxRules) return std::nullopt;
  const std::string up = upper(word), low = lower(word);
  if (low == "all") return RuleSelector{"all", all_rules()};
  for (RuleFamily f : kFamilies)
    if (low == family_name(f)) {
      RuleSelector s{std::string(family_name(f)), {}};
      for (const RuleInfo& r : rule_catalog())
        if (r.family == f) s.rules.set(rule_index(r.id));
      return s;
    }
  for (const RuleInfo& r : rule_catalog())
    if (up == r.code || word == r.name)
      return RuleSelector{std::string(r.code), RuleSet().set(rule_index(r.id))};
  // A code prefix: "MGF" and one or two digits (a family, or a block of ten).
  if (up.size() > 3 && up.size() < 6 && up.starts_with("MGF") &&
      std::all_of(up.begin() + 3, up.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    RuleSelector s{up, {}};
    for (const RuleInfo& r : rule_catalog())
      if (r.code.starts_with(up)) s.rules.set(rule_index(r.id));
    if (s.rules.any()) return s;
  }
  return std::nullopt;
}

std::string unknown_selector_message(std::string_view word) {
  std::string best;
  std::size_t best_distance = 3;
  const std::string low = lower(word), up = upper(word);
  for (const RuleInfo& r : rule_catalog()) {
    if (const std::size_t d = edit_distance(low, r.name); d < best_distance) {
      best_distance = d;
      best = r.name;
    }
    if (const std::size_t d = edit_distance(up, r.code); d < best_distance) {
      best_distance = d;
      best = r.code;
    }
  }
  for (RuleFamily f : kFamilies)
    if (const std::size_t d = edit_distance(low, family_name(f)); d < best_distance) {
      best_distance = d;
      best = family_name(f);
    }
  return fmt::format("unknown rule '{}'{}", word,
                     best.empty() ? std::string(" (see mgflint --list-rules)")
                                  : fmt::format("; did you mean '{}'?", best));
}

}  // namespace mgf::lint
