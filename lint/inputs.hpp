// From the command line's PATH arguments to the list of files to lint, each with the
// configuration that applies to it. Directories are walked recursively (files matching the
// `files` patterns, `*.mgf` by default; `exclude` patterns pruned; hidden entries and version
// control folders always skipped), in sorted order so that runs are reproducible. Configuration
// files are found by walking up from each input and read once each.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lint/config.hpp"
#include "lint/run.hpp"

namespace mgf::lint {

// Finds and caches configurations: the nearest `.mgflint.json` above a directory, or one fixed
// file for everything (--config), or none at all (--no-config).
class ConfigResolver {
 public:
  enum class Mode { Discover, Fixed, None };

  // For Fixed, `fixed_path` is the file to read; its problems are returned by the first call
  // of for_directory().
  ConfigResolver(Mode mode, std::string fixed_path = {});

  // The configuration for files in `directory`. nullptr on error, with `error` set (a config
  // file that does not parse, or cannot be read).
  const Config* for_directory(const std::string& directory, ConfigError& error);

  // The configuration files read so far (their paths), whether or not any input used them.
  std::vector<std::string> files_read() const;

 private:
  Mode mode_;
  std::string fixed_path_;
  std::map<std::string, const Config*> by_directory_;
  std::map<std::string, std::unique_ptr<Config>> by_file_;
  std::unique_ptr<Config> defaults_;
};

// True for the names of version-control metadata folders (.git, .hg, .svn, .bzr, _darcs, CVS),
// which are skipped even where hidden entries are not.
bool is_vcs_directory(std::string_view name);

struct InputOptions {
  std::string stdin_filename;                       // --stdin-filename ("" if not given)
  std::optional<std::vector<std::string>> files;    // --glob, overriding `files`
  std::optional<std::vector<std::string>> exclude;  // --exclude, overriding `exclude`
  bool force_exclude = false;  // apply `exclude` to files named on the command line too
};

struct ExpandedInputs {
  std::vector<InputFile> files;
  std::vector<std::string> errors;  // "path: problem": unlistable folders, broken links found
  std::optional<ConfigError> config_error;  // the first invalid configuration met (fatal)
  // Standard input was left out (--force-exclude skips the file --stdin-filename names): with
  // --fix it is still printed, unchanged, since an editor replaces its buffer with the output.
  bool stdin_excluded = false;
};

// Expands `paths` (files, directories, "-") in order.
ExpandedInputs expand_inputs(const std::vector<std::string>& paths, const InputOptions& options,
                             ConfigResolver& configs);

}  // namespace mgf::lint
