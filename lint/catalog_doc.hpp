// Human-readable renderings of the rule catalog (grammar/rules.hpp): the `--list-rules` table,
// the `--explain` entry, and lint/RULES.md, which a test keeps identical to this output.
#pragma once

#include <string>

#include "grammar/rules.hpp"

namespace mgf::lint {

std::string catalog_table();                     // one line per rule
std::string catalog_markdown();                  // the whole catalog as a Markdown document
std::string explain_rule(const RuleInfo& rule);  // one rule, plain text

}  // namespace mgf::lint
