// The linting engine: one analysis of one input (with everything it includes), turned into the
// findings a user sees under a configuration. mgflint calls it for every input, in parallel; the
// language server calls it for an open document. Both therefore report exactly the same
// diagnostics for the same text and configuration (ARCHITECTURE invariant 2).
//
// Steps, for the input and for each file it includes: the model's diagnostics (syntax,
// references, semantics, physics, portability), the text rules (trailing blanks, line-end style),
// fix data the model does not carry, then the rule table of that file (enabled rules, their
// severities), then the file's inline suppressions (which the model also asks about the findings
// it only counts past a rule's cap, so that its summaries count what is not hidden). Unused
// suppressions are decided separately
// (finish_suppressions) because a file included by several inputs may use a suppression in only
// one of them.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/diagnostic.hpp"
#include "grammar/model/file_source.hpp"
#include "grammar/model/model.hpp"
#include "lint/config.hpp"
#include "lint/suppressions.hpp"

namespace mgf::lint {

struct LintOptions {
  const Config* config = nullptr;                     // required
  const CommandLineSettings* command_line = nullptr;  // optional
  bool from_stdin = false;  // the text is standard input (arrays cannot seek it)
  std::string main_key;     // the input's FileSource key (for include cycles)
  // Keep the model (with every use recorded) in LintResult::model, for editor features. Its
  // string views point into `text` and into the FileSource's files, which must outlive it.
  bool keep_model = false;
  // From this size on, the input's text rules and suppression comments (which need no model)
  // are read on a second thread while the model is built, on machines with more than one core.
  // The findings are the same either way; tests move the threshold to compare.
  std::size_t text_rules_thread_bytes = std::size_t{4} << 20;
  // Fault a large input's model arrays in on a second core ahead of the fold
  // (model::Options::warm_pages). The language server turns it on for every analysis of 8 MiB
  // or more: its first diagnostics for the 100 MB mesh came 0.1 s sooner. mgflint leaves it off:
  // there it measured slower (100 MB mesh: 0.65 s against 0.62 s, median of 8), and with
  // `--jobs` the second core has other files to lint.
  bool warm_pages = false;
  // model::Options::capped_fix_edits: false where the findings' fix edits are neither applied
  // nor printed.
  bool capped_fix_edits = true;
  // Preloads and include directories inside the working directory are used relative to it
  // (the configuration's, which are made absolute from its own directory, and absolute ones of
  // the command line), so that a file found through them is named as through a relative `-I`:
  // reports and SARIF URIs then do not depend on where the repository is checked out. mgflint
  // sets it; the language server needs absolute paths for its URIs.
  bool paths_from_working_directory = false;
};

// Rewrites the absolute paths among `paths` that lie inside the working directory relative to
// it (LintOptions::paths_from_working_directory); the others stay as they are.
void from_working_directory(std::vector<std::string>& paths);

// The findings of one file of an analysis.
struct FileFindings {
  std::string path;                    // as messages show it (the input's path as given)
  std::string key;                     // identity from the FileSource
  std::string_view text;               // the file's content (owned by the caller or the FileSource)
  bool is_input = false;               // the analysed input itself, not an included file
  RuleTable rules;                     // what was in force for this file
  LineEnds line_ends = LineEnds::Any;  // the configured line-end style for this file
  std::vector<Diagnostic> diagnostics;  // enabled, not suppressed, severity applied, in order
  Suppressions suppressions;            // with `used` set by this analysis
};

struct LintResult {
  std::vector<FileFindings> files;    // the input first, then included files in reading order
  std::vector<std::string> problems;  // preload files that could not be read
  std::shared_ptr<const model::Model> model;  // with LintOptions::keep_model; its diagnostics
                                              // are moved out (into `files`)
  model::Options model_options;  // what the model was built with (to rebuild part of it)
};

// Lints `text`, the content of the input `path` ("" for standard input without a name), reading
// includes and preloads through `files`. Never throws for any text.
LintResult lint_text(const std::string& path, std::string_view text, model::FileSource& files,
                     const LintOptions& options);

// Appends the MGF601 findings for the suppressions of `f` that hid nothing (respecting `f.rules`
// and the suppressions that name MGF601 themselves), keeping source order. `used` overrides the
// entries' own flags when given (one flag per entry, for files shared by several analyses).
void finish_suppressions(FileFindings& f, const std::vector<bool>* used = nullptr);

// Sorts findings into source order (by start, stable for findings at the same place).
void sort_findings(std::vector<Diagnostic>& diagnostics);

}  // namespace mgf::lint
