// A lint run over many inputs: each input is analysed on a pool of worker threads, then the
// results are merged in input order, so the output is identical whatever the number of threads
// (ARCHITECTURE invariant 8). Merging is where a finding in a file included by several inputs is
// reported once (at its first input), and where a suppression in such a file counts as used if
// any analysis used it.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/diagnostic.hpp"
#include "grammar/numerics/work_counters.hpp"
#include "lint/config.hpp"
#include "lint/disk_file_source.hpp"
#include "lint/source_file.hpp"

namespace mgf::lint {

struct InputFile {
  std::string path;                // what to open; "-" is standard input
  std::string shown;               // how messages name it
  const Config* config = nullptr;  // the configuration that applies (never null)
  // The text to lint instead of reading `path` (standard input already read, a fixed text).
  std::optional<std::string> content;
  // Standard input named by --stdin-filename: the buffer of that file (an editor's, a hook's),
  // which Radiance's parser would read from the file itself, so arrays can seek (no MGF513).
  bool stands_for_file = false;
};

// Whether `in` is standard input that stands for no file (its arrays cannot seek it), and the
// FileSource key of the text `in` is (for include cycles): what model::Options::from_stdin and
// main_key get for it.
bool unseekable_stdin(const InputFile& in);
std::string main_key_of(const InputFile& in);

// One file's findings in the merged output.
struct ReportedFile {
  std::string path;
  std::string_view text;
  std::vector<Diagnostic> diagnostics;
};

// How many different files `files` names: an included file whose findings differ between the
// inputs that read it (it sees other names in each) is listed once per such input.
std::size_t distinct_paths(const std::vector<ReportedFile>& files);

struct RunResult {
  std::vector<ReportedFile> files;   // files with findings, in output order
  std::vector<std::string> checked;  // every input that was read, in input order (as shown)
  std::vector<std::string> errors;   // "name: problem" for unreadable inputs and preloads
  // Owners of the inputs' texts (the included files' texts belong to the DiskFileSource).
  std::vector<std::unique_ptr<SourceFile>> sources;
  // The numeric work of every analysis of the run, on every thread (mgflint --work-counters).
  numerics::WorkCounters work;
};

struct RunOptions {
  const CommandLineSettings* command_line = nullptr;
  unsigned jobs = 1;             // worker threads; 0 means one per hardware thread
  bool capped_fix_edits = true;  // LintOptions::capped_fix_edits
};

// Lints every input. Includes are read through `disk`, which must outlive the result.
RunResult lint_inputs(const std::vector<InputFile>& inputs, DiskFileSource& disk,
                      const RunOptions& options);

// The outcome of --fix or --diff for one input.
struct FixedInput {
  bool read = false;
  std::string error;      // "name: problem" when the input could not be read
  std::string before;     // the original text
  std::string after;      // the fixed text
  std::size_t fixes = 0;  // fixes applied
};

// Computes the fixes of every input (in parallel, like lint_inputs), without writing anything.
std::vector<FixedInput> fix_inputs(const std::vector<InputFile>& inputs, DiskFileSource& disk,
                                   const RunOptions& options);

// Runs f(i) for i in `order`, on `jobs` threads taking the next index as they become free.
// Exceptions from f are rethrown (the first one) after all threads have stopped.
void parallel_for(const std::vector<std::size_t>& order, unsigned jobs,
                  const std::function<void(std::size_t)>& f);

// The number of worker threads `jobs` means (0: the hardware threads, at least 1).
unsigned effective_jobs(unsigned jobs);

}  // namespace mgf::lint
