// mgflint: the command-line linter. Parses the options, finds the inputs and their
// configuration, runs the engine over them (lint/run.hpp), and prints the findings in the chosen
// format. Everything that decides *what* is reported lives in the lint library, so that the
// language server reports the same; this file only decides where output goes and the exit status:
// 0 (no errors, warnings within --max-warnings), 1 (otherwise), 2 (usage, configuration or I/O
// problems).
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "grammar/model/model.hpp"
#include "lint/catalog_doc.hpp"
#include "lint/cli/options.hpp"
#include "lint/disk_file_source.hpp"
#include "lint/fix.hpp"
#include "lint/inputs.hpp"
#include "lint/machine_report.hpp"
#include "lint/model_dump.hpp"
#include "lint/report.hpp"
#include "lint/run.hpp"
#include "lint/source_file.hpp"

namespace {

namespace fs = std::filesystem;
using namespace mgf;
using namespace mgf::lint;

void write_to(std::FILE* f, std::string_view s) {
  std::fwrite(s.data(), 1, s.size(), f);
}

void error_message(std::string_view message) {
  fmt::print(stderr, "mgflint: {}\n", message);
}

bool use_color(ColorChoice choice, bool to_terminal) {
  switch (choice) {
    case ColorChoice::Always:
      return true;
    case ColorChoice::Never:
      return false;
    case ColorChoice::Auto: {
      const char* no_color = std::getenv("NO_COLOR");
      return to_terminal && !(no_color && *no_color);
    }
  }
  return false;
}

std::string plural(std::size_t n, std::string_view word) {
  return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
}

// Writes to standard output; false, with a message, when that fails (a full disk, a closed
// descriptor): the report or the fixed text would otherwise be lost with exit status 0.
bool write_stdout(std::string_view s) {
  write_to(stdout, s);
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    error_message(fmt::format("cannot write to standard output: {}",
                              std::error_code(errno, std::generic_category()).message()));
    return false;
  }
  return true;
}

// Whether --output-file names a file the run read (an include, a preload, an `ies` file): the
// report would replace it. Said, and refused, before anything is written.
bool output_overwrites_read_file(const Options& o, DiskFileSource& disk) {
  if (o.output_file.empty() || !disk.has_read(o.output_file)) return false;
  error_message(fmt::format(
      "--output-file {} is a file this run reads (an include or a preload); the report would "
      "overwrite it",
      o.output_file));
  return true;
}

// The report goes to standard output or to --output-file.
bool deliver(const Options& o, std::string_view report) {
  if (o.output_file.empty()) return write_stdout(report);
  std::FILE* f = std::fopen(o.output_file.c_str(), "wb");
  if (!f) {
    error_message(fmt::format("{}: cannot write the report: {}", o.output_file,
                              std::error_code(errno, std::generic_category()).message()));
    return false;
  }
  // The reason is said, as for standard output (a full disk, a quota).
  errno = 0;
  write_to(f, report);
  int error = 0;
  if (std::fflush(f) != 0 || std::ferror(f)) error = errno != 0 ? errno : EIO;
  if (std::fclose(f) != 0 && error == 0) error = errno != 0 ? errno : EIO;
  if (error != 0) {
    error_message(fmt::format("{}: cannot write the report: {}", o.output_file,
                              std::error_code(error, std::generic_category()).message()));
    return false;
  }
  return true;
}

struct Tally {
  std::size_t errors = 0, warnings = 0, notes = 0;
};

Tally tally(const std::vector<ReportedFile>& files) {
  Tally t;
  for (const ReportedFile& f : files)
    for (const Diagnostic& d : f.diagnostics) {
      const std::size_t n = 1 + d.unlisted;  // a summary counts what it stands for
      if (d.severity == Severity::Error)
        t.errors += n;
      else if (d.severity == Severity::Warning)
        t.warnings += n;
      else
        t.notes += n;
    }
  return t;
}

// `errors`: every input the run could not read or write, for the machine reports (the walk's,
// the fixes', the analysis's), as the exit status counts them.
std::string render(const Options& o, const RunResult& run, const std::vector<std::string>& errors,
                   const std::vector<ReportedFile>& shown, bool color) {
  std::string out;
  std::error_code ec;
  MachineReportInput in{&shown,
                        &run.checked,
                        &errors,
                        o.statistics,
                        fs::current_path(ec).string(),
                        o.quiet ? &run.files : nullptr};
  switch (o.format) {
    case OutputFormat::Json:
      return render_json(in);
    case OutputFormat::Sarif:
      return render_sarif(in);
    default:
      break;
  }
  const ReportStyle style{o.format, color};
  for (const ReportedFile& f : shown) append_report(out, f.path, f.text, f.diagnostics, style);
  const Tally t = tally(shown);
  if (o.format == OutputFormat::Text && !o.quiet && t.errors + t.warnings + t.notes > 0) {
    std::vector<std::string> parts;
    if (t.errors) parts.push_back(plural(t.errors, "error"));
    if (t.warnings) parts.push_back(plural(t.warnings, "warning"));
    if (t.notes) parts.push_back(plural(t.notes, "note"));
    std::string counts = parts[0];
    for (std::size_t i = 1; i < parts.size(); ++i)
      counts += (i + 1 == parts.size() ? " and " : ", ") + parts[i];
    // Files with findings include the files the inputs include: counted apart from the inputs.
    fmt::format_to(std::back_inserter(out), "{} in {} ({} checked)\n", counts,
                   plural(distinct_paths(shown), "file"), plural(run.checked.size(), "input"));
  }
  if (o.statistics) {
    const auto counts = rule_statistics(shown);
    if (o.format == OutputFormat::Text && !counts.empty()) out += "\nFindings per rule:\n";
    out += statistics_table(counts);
  }
  return out;
}

// Prints the model of `in`. Returns 0, or 2 when the input or a preload cannot be read or the
// dump cannot be written. Standard input is kept in `in.content`, for the run that follows.
int dump_model_of(const Options& o, InputFile& in, DiskFileSource& disk) {
  SourceFile file;
  std::string problem;
  if (!file.open(in.path, problem)) {
    error_message(fmt::format("{}: {}", in.shown, problem));
    return 2;
  }
  std::string_view text = file.text();
  if (in.path == "-") text = in.content.emplace(text);
  const FileSettings settings = settings_for(*in.config, in.shown, o.settings);
  model::Options mo;
  mo.preload = settings.preload;
  mo.include_path = settings.include_path;
  from_working_directory(mo.preload);  // (named in the dump as in a lint run's reports)
  from_working_directory(mo.include_path);
  mo.record_references = false;
  mo.record_surfaces = true;
  mo.from_stdin = unseekable_stdin(in);
  mo.main_key = main_key_of(in);
  const bool unnamed = in.path == "-" && o.stdin_filename.empty();
  const model::Model m = model::analyze(unnamed ? std::string() : in.shown, text, disk, mo);
  bool ok = true;
  for (const std::string& p : m.problems) {
    error_message(p);
    ok = false;
  }
  if (output_overwrites_read_file(o, disk) || !deliver(o, dump_model(m))) return 2;
  return ok ? 0 : 2;
}

// --work-counters: one counter a line, by the names numerics::WorkCounters gives them, so that
// a script can grep for one.
std::string work_counters_text(const numerics::WorkCounters& w) {
  std::string out = "work counters (every analysis of the run):\n";
  for (const numerics::WorkCounterField& f : numerics::work_counter_fields())
    out += fmt::format("  {:<24}{:>12}\n", f.name, w.*f.member);
  return out;
}

// The exit status of a run whose inputs were all read (io_ok) or not, from what it found.
int exit_status(const Options& o, const Tally& t, bool io_ok) {
  if (!io_ok) return 2;
  if (t.errors > 0) return 1;
  if (o.max_warnings && t.warnings > *o.max_warnings) {
    // Said under --quiet too: it is why the status is 1.
    fmt::print(stderr, "mgflint: {} found, more than --max-warnings {}\n",
               plural(t.warnings, "warning"), *o.max_warnings);
    return 1;
  }
  return 0;
}

// --fix and --diff. Returns the exit status, or -1 to go on and report what remains (--fix).
// Files the fixes could not be written to are added to `problems` (those it could not read are
// the report's run's too).
int fix_or_diff(const Options& o, std::vector<InputFile>& inputs, const RunOptions& ro, bool& io_ok,
                std::vector<std::string>& problems) {
  DiskFileSource disk;
  const std::vector<FixedInput> fixed = fix_inputs(inputs, disk, ro);
  if (output_overwrites_read_file(o, disk)) return 2;  // before any fix is written
  std::string diffs;
  bool changed = false;
  std::set<std::string> diffed;  // one diff per file, however often or under whatever name given
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const FixedInput& f = fixed[i];
    if (!f.read) {
      // With --fix, the report's run below says so (once).
      if (o.diff) error_message(f.error);
      io_ok = false;
      continue;
    }
    if (f.after == f.before) continue;
    changed = true;
    if (o.diff) {
      const std::string key =
          inputs[i].path == "-" ? std::string("-") : DiskFileSource::key_for(inputs[i].path);
      if (diffed.insert(key).second) diffs += unified_diff(f.before, f.after, inputs[i].shown);
      continue;
    }
    if (inputs[i].path == "-") continue;  // written to standard output below
    std::string problem;
    if (!write_atomically(inputs[i].path, f.after, problem)) {
      problems.push_back(fmt::format("{}: cannot apply the fixes: {}", inputs[i].shown, problem));
      error_message(problems.back());
      io_ok = false;
    }
  }
  if (o.diff) {
    if (!deliver(o, diffs)) return 2;
    return !io_ok ? 2 : changed ? 1 : 0;
  }
  // Report what remains, as a normal run over the files as they are now. Standard input is
  // linted from its fixed text, which is printed instead of the report.
  for (std::size_t i = 0; i < inputs.size(); ++i)
    if (inputs[i].path == "-" && fixed[i].read) inputs[i].content = fixed[i].after;
  return -1;
}

int run_lint(const Options& o) {
  ConfigResolver configs(o.no_config             ? ConfigResolver::Mode::None
                         : o.config_file.empty() ? ConfigResolver::Mode::Discover
                                                 : ConfigResolver::Mode::Fixed,
                         o.config_file);
  InputOptions io{o.stdin_filename, o.settings.files, o.settings.exclude, o.force_exclude};
  ExpandedInputs expanded = expand_inputs(o.inputs, io, configs);
  if (expanded.config_error) {
    error_message(fmt::format("invalid configuration: {}", expanded.config_error->to_string()));
    return 2;
  }
  bool io_ok = expanded.errors.empty();
  for (const std::string& e : expanded.errors) error_message(e);
  // What the report lists as not read (or written): broken links and unlistable folders found
  // by the walk too, not only the analysis's (found by review: exit 2 with a clean report).
  std::vector<std::string> problems = expanded.errors;
  if (expanded.files.empty() && io_ok)
    // Not an error (an empty folder is no problem), but never silent: a pattern that matches
    // nothing would otherwise pass a CI check without checking anything.
    fmt::print(stderr,
               "mgflint: warning: no files to check (the folders hold no file matching the "
               "patterns, or every input is excluded)\n");

  // As compilers' -Wmissing-include-dirs: a mistyped -I would otherwise only show as includes
  // not found.
  if (o.settings.paths.include_path)
    for (const std::string& dir : *o.settings.paths.include_path) {
      std::error_code ec;
      if (!fs::is_directory(dir, ec))
        fmt::print(stderr, "mgflint: warning: include directory {} is not a folder\n", dir);
    }
  // A report written over a scene, or over a configuration file (an input's, or one that
  // excluded every file of its folder), would lose it: refused before anything is read or
  // written. (Includes and preloads are known once read; see output_overwrites_read_file().)
  if (!o.output_file.empty()) {
    std::vector<std::pair<std::string, const char*>> read;
    for (const InputFile& f : expanded.files)
      if (f.path != "-") read.emplace_back(f.path, "one of the inputs");
    // ... and the file that standard input stands for, which the editor or hook that sent it
    // saves (found by review: `mgflint - --stdin-filename scene.mgf -o scene.mgf` replaced it),
    // and a named input --force-exclude skipped.
    if (!o.stdin_filename.empty())
      read.emplace_back(o.stdin_filename, "the file standard input stands for (--stdin-filename)");
    for (const std::string& in : o.inputs)
      if (in != "-") read.emplace_back(in, "one of the inputs");
    for (std::string& config : configs.files_read())
      read.emplace_back(std::move(config), "a configuration file this run reads");
    for (const auto& [path, what] : read) {
      std::error_code ec;
      if (fs::equivalent(o.output_file, path, ec)) {
        error_message(fmt::format("--output-file {} is {}; the report would overwrite it",
                                  o.output_file, what));
        return 2;
      }
    }
  }

  RunOptions ro;
  ro.command_line = &o.settings;
  ro.jobs = o.jobs;

  if (o.dump_model) {
    DiskFileSource disk;
    if (expanded.files.empty() && o.force_exclude) {
      error_message(fmt::format("--dump-model: {} is excluded (--force-exclude)",
                                o.inputs.front() == "-" ? o.stdin_filename : o.inputs.front()));
      return 2;
    }
    if (expanded.files.size() != 1) {
      error_message("--dump-model takes exactly one file");
      return 2;
    }
    if (const int status = dump_model_of(o, expanded.files.front(), disk); status != 0)
      return status;
    // The exit status is that of a normal run over the input (a second analysis): the
    // configuration, suppressions and --max-warnings apply.
    ro.capped_fix_edits = false;
    const RunResult run = lint_inputs(expanded.files, disk, ro);
    for (const std::string& e : run.errors) {
      error_message(e);
      io_ok = false;
    }
    return exit_status(o, tally(run.files), io_ok);
  }

  const bool stdin_fixed = o.fix && (expanded.stdin_excluded ||
                                     std::any_of(expanded.files.begin(), expanded.files.end(),
                                                 [](const InputFile& f) { return f.path == "-"; }));
  if (o.fix || o.diff) {
    const int status = fix_or_diff(o, expanded.files, ro, io_ok, problems);
    if (status >= 0) return status;
  }

  // The report prints fix edits only as JSON and SARIF (the fixes were applied above): the
  // others need not collect every edit a summary past its cap stands for.
  ro.capped_fix_edits = o.format == OutputFormat::Json || o.format == OutputFormat::Sarif;
  DiskFileSource disk;  // shared: includes used by several inputs are read once
  const RunResult run = lint_inputs(expanded.files, disk, ro);
  for (const std::string& e : run.errors) {
    error_message(e);
    io_ok = false;
  }
  problems.insert(problems.end(), run.errors.begin(), run.errors.end());
  if (output_overwrites_read_file(o, disk)) return 2;

  // With --quiet, only the errors are shown, and --statistics counts what is shown (the rest
  // still count for --max-warnings and the JSON summary's left_out_by_quiet): a copy of those
  // alone. (Copying every finding doubled the memory of a run with millions.)
  std::vector<ReportedFile> errors_only;
  if (o.quiet)
    for (const ReportedFile& f : run.files) {
      ReportedFile e{f.path, f.text, {}};
      for (const Diagnostic& d : f.diagnostics)
        if (d.severity == Severity::Error) e.diagnostics.push_back(d);
      if (!e.diagnostics.empty()) errors_only.push_back(std::move(e));
    }
  const std::vector<ReportedFile>& shown = o.quiet ? errors_only : run.files;

  if (stdin_fixed) {
    // `mgflint --fix -`: the fixed text on standard output (an editor replaces its buffer with
    // it), the remaining findings on standard error.
    std::string fixed_text;
    for (std::size_t i = 0; i < expanded.files.size(); ++i)
      if (expanded.files[i].path == "-" && expanded.files[i].content)
        fixed_text += *expanded.files[i].content;
    // Excluded, it is printed as read (as ruff does): printing nothing would empty the buffer of
    // an editor that replaces it with the output (found by review).
    if (expanded.stdin_excluded) {
      SourceFile in;
      std::string problem;
      if (!in.open("-", problem)) {
        error_message(fmt::format("{}: {}", o.stdin_filename, problem));
        return 2;
      }
      fixed_text = in.text();
    }
    if (!write_stdout(fixed_text)) return 2;
    // The findings go to --output-file when there is one, as without --fix.
    if (o.output_file.empty())
      write_to(stderr, render(o, run, problems, shown, use_color(o.color, isatty(STDERR_FILENO))));
    else if (!deliver(o, render(o, run, problems, shown, use_color(o.color, false))))
      return 2;
  } else {
    const bool terminal = o.output_file.empty() && isatty(STDOUT_FILENO);
    if (!deliver(o, render(o, run, problems, shown, use_color(o.color, terminal)))) return 2;
  }
  if (o.work_counters) write_to(stderr, work_counters_text(run.work));

  return exit_status(o, tally(run.files), io_ok);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string_view> args(argv + 1, argv + argc);
  const ParsedOptions parsed = parse_options(args);
  if (!parsed.error.empty()) {
    error_message(parsed.error);
    fmt::print(stderr, "Try 'mgflint --help' for more information.\n");
    return 2;
  }
  const Options& o = parsed.options;
  try {
    switch (o.action) {
      case Action::Help:
        return write_stdout(help_text()) ? 0 : 2;
      case Action::Version:
        return write_stdout(fmt::format("mgflint {}\n", MGF_VERSION)) ? 0 : 2;
      case Action::ListRules:
        // (-o writes it to a file: `mgflint --list-rules=markdown -o RULES.md`.)
        return deliver(o, o.catalog_format == CatalogFormat::Markdown ? catalog_markdown()
                                                                      : catalog_table())
                   ? 0
                   : 2;
      case Action::Explain: {
        const auto id = find_rule(o.explain);
        if (!id) {
          error_message(fmt::format("unknown rule '{}' (see mgflint --list-rules)", o.explain));
          return 2;
        }
        return deliver(o, explain_rule(rule_info(*id))) ? 0 : 2;
      }
      case Action::Lint:
        return run_lint(o);
    }
  } catch (const std::exception& e) {
    error_message(fmt::format("internal error: {}", e.what()));
    return 2;
  }
  return 2;
}
