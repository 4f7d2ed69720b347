// mgflint's configuration: the `.mgflint.json` project file (JSON with comments), found by walking
// up from each input, or named with --config; the settings the command line layers on top; and
// the resolution of both into what applies to one file (FileSettings).
//
// This lives in the lint library, not in the CLI, because the language server must apply exactly
// the same configuration (ARCHITECTURE invariant 2: one engine, the same diagnostics for the same
// text and config). JSON is read here and nowhere deeper (invariant 3): the engine sees only
// FileSettings.
//
// Rule settings come in layers, applied in order: the file's top level, then every override whose
// `files` patterns match the file (in the order written), then the command line. Within a layer,
// `select` replaces the set of enabled rules, `extend-select` adds to it, `ignore` removes from it,
// and `rules` sets single rules' severities in the order written (a severity enables the rule,
// `off` removes it). The starting set is every rule of the catalog at its default severity.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "grammar/rules.hpp"
#include "lint/rule_selector.hpp"

namespace mgf::lint {

// The line-end style the line-end-style rule (MGF604) enforces.
enum class LineEnds : std::uint8_t { Any, Lf, CrLf };

// A rule setting: a severity, or nullopt for `off`.
using SeveritySetting = std::optional<Severity>;

struct RuleLayer {
  std::optional<std::vector<RuleSelector>> select;
  std::vector<RuleSelector> extend_select;
  std::vector<RuleSelector> ignore;
  std::vector<std::pair<RuleSelector, SeveritySetting>> rules;  // in the order written
};

// Settings other than rules, each unset unless the layer sets it. Paths are already resolved
// against the configuration file's directory (or, on the command line, the current one).
struct PathSettings {
  std::optional<std::vector<std::string>> preload;
  std::optional<std::vector<std::string>> include_path;
  std::optional<LineEnds> line_ends;
};

struct Override {
  std::vector<std::string> files;  // patterns, relative to the configuration's directory
  RuleLayer rules;
  PathSettings paths;
};

struct Config {
  std::string path;       // the file read, or "" for the built-in defaults
  std::string directory;  // absolute; the base of relative paths and patterns
  RuleLayer rules;
  PathSettings paths;
  std::optional<std::vector<std::string>> files;  // patterns of files found in directories
  std::vector<std::string> exclude;               // patterns of files and folders to skip
  std::vector<Override> overrides;
};

// What the command line sets; applied after every layer of the file.
struct CommandLineSettings {
  RuleLayer rules;
  PathSettings paths;
  std::optional<std::vector<std::string>> files;
  std::optional<std::vector<std::string>> exclude;
};

// A problem in a configuration file, with the exact place (1-based line and byte column).
struct ConfigError {
  std::string file;
  std::uint32_t line = 0, column = 0;  // 0: no position (the file could not be read)
  std::string message;

  std::string to_string() const;  // "file:line:column: message"
};

struct ConfigResult {
  std::optional<Config> config;  // set on success
  ConfigError error;             // set on failure
};

inline constexpr std::string_view kConfigFileName = ".mgflint.json";

// Parses `text` as the configuration file `path` (JSON with // and /* */ comments; unknown keys,
// wrong types, unknown rules and bad values are errors, located at the offending key or value).
ConfigResult parse_config(std::string_view text, const std::string& path);

// Reads and parses `path`.
ConfigResult load_config(const std::string& path);

// The nearest `.mgflint.json` in `directory` or one of its parents, or nullopt.
std::optional<std::string> find_config(const std::string& directory);

// The built-in configuration (no file): `directory` is the base for relative paths.
Config default_config(const std::string& directory);

// Rule severities in force for one file: enabled rules and their severity.
struct RuleTable {
  RuleSet enabled;
  std::array<Severity, kMaxRules> severity{};

  bool on(RuleId r) const { return enabled.test(rule_index(r)); }
  Severity level(RuleId r) const { return severity[rule_index(r)]; }

  static RuleTable defaults();  // every rule on, at its default severity
  void apply(const RuleLayer& layer);
};

// Everything the engine needs to lint one file.
struct FileSettings {
  RuleTable rules = RuleTable::defaults();
  std::vector<std::string> preload;
  std::vector<std::string> include_path;
  LineEnds line_ends = LineEnds::Any;
};

// The settings for the file at `path` (as given; made relative to the configuration's directory
// to match override patterns): the file's layers, then the command line's.
FileSettings settings_for(const Config& config, const std::string& path,
                          const CommandLineSettings& command_line);

// Parses a severity word: off, hint, info, warning, error. False if it is none of them.
bool parse_severity(std::string_view word, SeveritySetting& out);

}  // namespace mgf::lint
