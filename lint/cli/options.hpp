// Command-line options of mgflint. Parsing is separate from running so that every usage error
// is tested without spawning processes. Rule selectors and severities are validated here, so an
// unknown rule on the command line is a usage error (exit 2) before anything is read.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lint/config.hpp"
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
  std::string explain;                      // rule code or name for --explain
  std::string stdin_filename;               // --stdin-filename
  bool dump_model = false;                  // --dump-model
  std::string output_file;                  // --output-file ("" for standard output)
  bool statistics = false;                  // --statistics
  bool work_counters = false;               // --work-counters
  bool quiet = false;                       // --quiet
  std::optional<std::size_t> max_warnings;  // --max-warnings
  unsigned jobs = 0;                        // --jobs (0: one per hardware thread)
  std::string config_file;                  // --config
  bool no_config = false;                   // --no-config
  bool fix = false;                         // --fix
  bool diff = false;                        // --diff
  bool force_exclude = false;               // --force-exclude
  // What the command line layers over the configuration: --select, --extend-select, --ignore,
  // --rule, --preload, --include-path, --line-ends, --glob, --exclude.
  CommandLineSettings settings;
};

struct ParsedOptions {
  Options options;
  std::string error;  // non-empty: a usage error, to be reported with exit status 2
};

// Parses the arguments after the program name. Never throws and never exits: a usage error is
// ParsedOptions::error (the options parsed up to it are not to be used).
ParsedOptions parse_options(std::span<const std::string_view> args);

// The text of --help, wrapped to 80 columns.
std::string help_text();

}  // namespace mgf::lint
