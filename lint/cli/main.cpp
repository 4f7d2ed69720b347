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
#include <vector>

#include "grammar/syntax/line_check.hpp"
#include "lint/catalog_doc.hpp"
#include "lint/cli/options.hpp"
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

  std::size_t errors = 0, warnings = 0, notes = 0, files_with_findings = 0;
  for (const std::string& path : files) {
    SourceFile file;
    std::string problem;
    const std::string shown = path == "-" ? "<stdin>" : path;
    if (!file.open(path, problem)) {
      error_message(fmt::format("{}: {}", shown, problem));
      io_ok = false;
      continue;
    }
    std::vector<Diagnostic> diagnostics;
    syntax::check_syntax(file.text(), diagnostics);
    if (!diagnostics.empty()) ++files_with_findings;
    for (const Diagnostic& d : diagnostics) {
      if (d.severity == Severity::Error)
        ++errors;
      else if (d.severity == Severity::Warning)
        ++warnings;
      else
        ++notes;
    }
    std::string out;
    append_report(out, shown, file.text(), diagnostics, style);
    write_stdout(out);
  }
  if (o.format == OutputFormat::Text && errors + warnings + notes > 0) {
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
    write_stdout(
        fmt::format("{} in {} of {}\n", counts, files_with_findings, plural(files.size(), "file")));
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
