// mgflint: the command-line linter. Reads each input, runs the engine, prints findings in the
// chosen format, and exits 0 (no errors), 1 (errors) or 2 (usage or I/O problems).
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_set>
#include <vector>

#include "grammar/model/model.hpp"
#include "lint/catalog_doc.hpp"
#include "lint/cli/options.hpp"
#include "lint/disk_file_source.hpp"
#include "lint/model_dump.hpp"
#include "lint/report.hpp"
#include "lint/source_file.hpp"

namespace {

namespace fs = std::filesystem;
using namespace mgf;
using namespace mgf::lint;

void write_stdout(std::string_view s) {
  std::fwrite(s.data(), 1, s.size(), stdout);
}

void error_message(std::string_view message) {
  fmt::print(stderr, "mgflint: {}\n", message);
}

bool hidden(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.size() > 1 && name[0] == '.' && name != "..";
}

// Expands directories into their *.mgf files (recursively, sorted, hidden entries skipped).
// Returns false if some input does not exist.
bool expand_inputs(const std::vector<std::string>& inputs, std::vector<std::string>& files) {
  bool ok = true;
  for (const std::string& in : inputs) {
    std::error_code ec;
    if (in != "-" && fs::is_directory(in, ec)) {
      std::vector<std::string> found;
      fs::recursive_directory_iterator it(in, fs::directory_options::skip_permission_denied, ec);
      for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
        if (hidden(it->path())) {
          if (it->is_directory(ec)) it.disable_recursion_pending();
          continue;
        }
        if (it->is_regular_file(ec) && it->path().extension() == ".mgf")
          found.push_back(it->path().string());
      }
      if (ec) {
        error_message(fmt::format("{}: cannot list directory: {}", in, ec.message()));
        ok = false;
      }
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else {
      files.push_back(in);
    }
  }
  return ok;
}

bool use_color(ColorChoice choice) {
  switch (choice) {
    case ColorChoice::Always:
      return true;
    case ColorChoice::Never:
      return false;
    case ColorChoice::Auto: {
      const char* no_color = std::getenv("NO_COLOR");
      return isatty(STDOUT_FILENO) && !(no_color && *no_color);
    }
  }
  return false;
}

int run_lint(const Options& o) {
  std::vector<std::string> files;
  bool io_ok = expand_inputs(o.inputs, files);
  const ReportStyle style{o.format, o.format == OutputFormat::Text && use_color(o.color)};
  DiskFileSource disk;  // shared: includes used by several inputs are read once
  std::unordered_set<std::string> reported;

  std::size_t errors = 0, warnings = 0, notes = 0, files_with_findings = 0, files_seen = 0;
  for (const std::string& path : files) {
    SourceFile file;
    std::string problem;
    const bool is_stdin = path == "-";
    const std::string shown =
        is_stdin ? (o.stdin_filename.empty() ? std::string("<stdin>") : o.stdin_filename) : path;
    if (!file.open(path, problem)) {
      error_message(fmt::format("{}: {}", shown, problem));
      io_ok = false;
      continue;
    }
    model::Options options;
    options.preload = o.preload;
    options.record_references = false;
    options.from_stdin = is_stdin;
    options.main_key = is_stdin ? shown : DiskFileSource::key_for(path);
    options.record_surfaces = o.dump_model;
    // Standard input's includes resolve against --stdin-filename's directory, or the current one.
    const model::Model m = model::analyze(
        is_stdin && o.stdin_filename.empty() ? std::string() : shown, file.text(), disk, options);
    for (const std::string& p : m.problems) {
      error_message(p);
      io_ok = false;
    }
    if (o.dump_model) {  // the exit status still says whether the scene has errors
      write_stdout(dump_model(m));
      for (const std::vector<Diagnostic>& in_file : m.diagnostics)
        for (const Diagnostic& d : in_file) errors += d.severity == Severity::Error;
      continue;
    }
    // The input's findings first, then those of the files it includes, in reading order. A
    // finding in a file that several inputs include is reported once per run.
    std::string out;
    auto emit = [&](model::FileId f) {
      const std::string& name = f == m.main_file ? shown : m.files[f].path;
      std::vector<Diagnostic> fresh;
      for (const Diagnostic& d : m.diagnostics[f])
        if (reported
                .insert(fmt::format("{}\x1f{}\x1f{}\x1f{}", m.files[f].key, d.range.start.offset,
                                    rule_info(d.rule).code, d.message))
                .second)
          fresh.push_back(d);
      if (fresh.empty()) return;
      ++files_with_findings;
      for (const Diagnostic& d : fresh) {
        if (d.severity == Severity::Error)
          ++errors;
        else if (d.severity == Severity::Warning)
          ++warnings;
        else
          ++notes;
      }
      append_report(out, name, m.files[f].text, fresh, style);
    };
    emit(m.main_file);
    for (model::FileId f = 0; f < m.files.size(); ++f)
      if (f != m.main_file && !m.files[f].preloaded) emit(f);
    ++files_seen;
    write_stdout(out);
  }
  if (o.format == OutputFormat::Text && !o.dump_model && errors + warnings + notes > 0) {
    auto plural = [](std::size_t n, std::string_view word) {
      return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
    };
    std::vector<std::string> parts;
    if (errors) parts.push_back(plural(errors, "error"));
    if (warnings) parts.push_back(plural(warnings, "warning"));
    if (notes) parts.push_back(plural(notes, "note"));
    std::string counts = parts[0];
    for (std::size_t i = 1; i < parts.size(); ++i)
      counts += (i + 1 == parts.size() ? " and " : ", ") + parts[i];
    write_stdout(fmt::format("{} in {} of {} checked\n", counts,
                             plural(files_with_findings, "file"), files_seen));
  }
  std::fflush(stdout);
  if (!io_ok) return 2;
  return errors > 0 ? 1 : 0;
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
  switch (o.action) {
    case Action::Help:
      write_stdout(help_text());
      return 0;
    case Action::Version:
      write_stdout(fmt::format("mgflint {}\n", MGF_VERSION));
      return 0;
    case Action::ListRules:
      write_stdout(o.catalog_format == CatalogFormat::Markdown ? catalog_markdown()
                                                               : catalog_table());
      return 0;
    case Action::Explain: {
      const auto id = find_rule(o.explain);
      if (!id) {
        error_message(fmt::format("unknown rule '{}' (see mgflint --list-rules)", o.explain));
        return 2;
      }
      write_stdout(explain_rule(rule_info(*id)));
      return 0;
    }
    case Action::Lint:
      return run_lint(o);
  }
  return 2;
}
