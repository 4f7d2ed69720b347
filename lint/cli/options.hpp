// Command-line options of mgflint. Parsing is separate from running so that every usage error
// is tested without spawning processes.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lint/report.hpp"

namespace mgf::lint {

enum class ColorChoice { Auto, Always, Never };
enum class Action { Lint, Help, Version, ListRules, Explain };
enum class CatalogFormat { Text, Markdown };

struct Options {
  Action action = Action::Lint;
  std::vector<std::string> inputs;  // files, directories, or "-" for standard input
  OutputFormat format = OutputFormat::Text;
  ColorChoice color = ColorChoice::Auto;
  CatalogFormat catalog_format = CatalogFormat::Text;
  std::string explain;  // rule code or name for --explain
  std::vector<std::string> preload;  // --preload, in order
  std::string stdin_filename;        // --stdin-filename
  bool dump_model = false;           // --dump-model
};

struct ParsedOptions {
  Options options;
  std::string error;  // non-empty: a usage error, to be reported with exit status 2
};

ParsedOptions parse_options(std::span<const std::string_view> args);

std::string help_text();

}  // namespace mgf::lint
