#include "lint/cli/options.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <optional>

#include "lint/rule_selector.hpp"

namespace mgf::lint {
namespace {

// Splits "--name=value", and a short option with its value attached ("-j2", "-Ilib", "-oout",
// as compilers and getopt take them); for "--name" or "-j" alone the value comes from the next
// argument if the option requires one.
struct Arg {
  std::string_view name;
  std::optional<std::string_view> value;
};

Arg split(std::string_view a) {
  const auto eq = a.find('=');
  if (a.starts_with("--") && eq != std::string_view::npos)
    return {a.substr(0, eq), a.substr(eq + 1)};
  constexpr std::string_view kShortWithValue = "jIo";
  if (a.size() > 2 && a[0] == '-' && kShortWithValue.find(a[1]) != std::string_view::npos)
    return {a.substr(0, 2), a.substr(2)};
  return {a, std::nullopt};
}

// A comma-separated list of rule selectors ("MGF101,unknown-entity,style").
bool selectors(std::string_view option, std::string_view list, std::vector<RuleSelector>& out,
               std::string& error) {
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string_view word = list.substr(start, comma - start);
    if (!word.empty()) {
      auto s = parse_selector(word);
      if (!s) {
        error = fmt::format("{}: {}", option, unknown_selector_message(word));
        return false;
      }
      out.push_back(std::move(*s));
    }
    start = comma + 1;
  }
  if (out.empty()) {
    error = fmt::format("{} needs a list of rules", option);
    return false;
  }
  return true;
}

bool number(std::string_view option, std::string_view v, std::size_t& out, std::string& error) {
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  if (ec != std::errc() || end != v.data() + v.size()) {
    error = fmt::format("{} needs a non-negative integer, not '{}'", option, v);
    return false;
  }
  return true;
}

}  // namespace

ParsedOptions parse_options(std::span<const std::string_view> args) {
  ParsedOptions r;
  Options& o = r.options;
  CommandLineSettings& s = o.settings;
  bool only_inputs = false;
  bool format_given = false;  // --format applies to reports only
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    if (only_inputs || a == "-" || !a.starts_with("-")) {
      o.inputs.emplace_back(a);
      continue;
    }
    if (a == "--") {
      only_inputs = true;
      continue;
    }
    const Arg arg = split(a);
    auto value = [&]() -> std::optional<std::string_view> {
      if (arg.value) return arg.value;
      if (i + 1 < args.size()) return args[++i];
      r.error = fmt::format("option {} needs a value", arg.name);
      return std::nullopt;
    };
    // An on/off option takes no value: "--fix=no" is a mistake to report, not a "--fix".
    auto no_value = [&]() {
      if (!arg.value) return true;
      r.error = fmt::format("option {} takes no value (found '{}')", arg.name, a);
      return false;
    };
    const std::string_view n = arg.name;
    if (n == "-h" || n == "--help") {
      if (!no_value()) return r;
      o.action = Action::Help;
    } else if (n == "--version") {
      if (!no_value()) return r;
      o.action = Action::Version;
    } else if (n == "--format") {
      const auto v = value();
      if (!v) return r;
      format_given = true;
      if (*v == "text")
        o.format = OutputFormat::Text;
      else if (*v == "gcc")
        o.format = OutputFormat::Gcc;
      else if (*v == "json")
        o.format = OutputFormat::Json;
      else if (*v == "sarif")
        o.format = OutputFormat::Sarif;
      else if (*v == "github")
        o.format = OutputFormat::Github;
      else {
        r.error =
            fmt::format("unknown --format '{}' (expected text, gcc, json, sarif or github)", *v);
        return r;
      }
    } else if (n == "--color") {
      const auto v = value();
      if (!v) return r;
      if (*v == "auto")
        o.color = ColorChoice::Auto;
      else if (*v == "always")
        o.color = ColorChoice::Always;
      else if (*v == "never")
        o.color = ColorChoice::Never;
      else {
        r.error = fmt::format("unknown --color '{}' (expected auto, always or never)", *v);
        return r;
      }
    } else if (n == "--list-rules") {
      o.action = Action::ListRules;
      if (arg.value) {
        if (*arg.value == "text")
          o.catalog_format = CatalogFormat::Text;
        else if (*arg.value == "markdown")
          o.catalog_format = CatalogFormat::Markdown;
        else {
          r.error = fmt::format("unknown --list-rules format '{}' (expected text or markdown)",
                                *arg.value);
          return r;
        }
      }
    } else if (n == "--preload") {
      const auto v = value();
      if (!v) return r;
      if (!s.paths.preload) s.paths.preload.emplace();
      s.paths.preload->emplace_back(*v);
    } else if (n == "-I" || n == "--include-path") {
      const auto v = value();
      if (!v) return r;
      if (!s.paths.include_path) s.paths.include_path.emplace();
      s.paths.include_path->emplace_back(*v);
    } else if (n == "--line-ends") {
      const auto v = value();
      if (!v) return r;
      if (*v == "lf")
        s.paths.line_ends = LineEnds::Lf;
      else if (*v == "crlf")
        s.paths.line_ends = LineEnds::CrLf;
      else if (*v == "any")
        s.paths.line_ends = LineEnds::Any;
      else {
        r.error = fmt::format("unknown --line-ends '{}' (expected lf, crlf or any)", *v);
        return r;
      }
    } else if (n == "--stdin-filename") {
      const auto v = value();
      if (!v) return r;
      o.stdin_filename = *v;
    } else if (n == "--dump-model") {
      if (!no_value()) return r;
      o.dump_model = true;
    } else if (n == "--explain") {
      const auto v = value();
      if (!v) return r;
      o.action = Action::Explain;
      o.explain = *v;
    } else if (n == "-o" || n == "--output-file") {
      const auto v = value();
      if (!v) return r;
      if (v->empty()) {
        r.error = "--output-file needs a file name";
        return r;
      }
      o.output_file = *v == "-" ? std::string() : std::string(*v);  // "-": standard output
    } else if (n == "--statistics") {
      if (!no_value()) return r;
      o.statistics = true;
    } else if (n == "--work-counters") {
      if (!no_value()) return r;
      o.work_counters = true;
    } else if (n == "-q" || n == "--quiet") {
      if (!no_value()) return r;
      o.quiet = true;
    } else if (n == "--max-warnings") {
      const auto v = value();
      if (!v) return r;
      std::size_t count = 0;
      if (!number("--max-warnings", *v, count, r.error)) return r;
      o.max_warnings = count;
    } else if (n == "-j" || n == "--jobs") {
      const auto v = value();
      if (!v) return r;
      std::size_t count = 0;
      if (!number("--jobs", *v, count, r.error)) return r;
      if (count > 1024) {
        r.error = fmt::format("--jobs {} is more than the limit of 1024", count);
        return r;
      }
      o.jobs = static_cast<unsigned>(count);
    } else if (n == "--config") {
      const auto v = value();
      if (!v) return r;
      o.config_file = *v;
    } else if (n == "--no-config") {
      if (!no_value()) return r;
      o.no_config = true;
    } else if (n == "--select") {
      const auto v = value();
      if (!v) return r;
      if (!s.rules.select) s.rules.select.emplace();
      if (!selectors("--select", *v, *s.rules.select, r.error)) return r;
    } else if (n == "--extend-select") {
      const auto v = value();
      if (!v) return r;
      if (!selectors("--extend-select", *v, s.rules.extend_select, r.error)) return r;
    } else if (n == "--ignore") {
      const auto v = value();
      if (!v) return r;
      if (!selectors("--ignore", *v, s.rules.ignore, r.error)) return r;
    } else if (n == "--rule") {
      const auto v = value();
      if (!v) return r;
      const auto eq = v->find('=');
      SeveritySetting level;
      if (eq == std::string_view::npos || !parse_severity(v->substr(eq + 1), level)) {
        r.error = fmt::format(
            "--rule needs RULE=SEVERITY with SEVERITY off, hint, info, warning or error, not '{}'",
            *v);
        return r;
      }
      auto sel = parse_selector(v->substr(0, eq));
      if (!sel) {
        r.error = fmt::format("--rule: {}", unknown_selector_message(v->substr(0, eq)));
        return r;
      }
      s.rules.rules.emplace_back(std::move(*sel), level);
    } else if (n == "--glob") {
      const auto v = value();
      if (!v) return r;
      if (!s.files) s.files.emplace();
      s.files->emplace_back(*v);
    } else if (n == "--exclude") {
      const auto v = value();
      if (!v) return r;
      if (!s.exclude) s.exclude.emplace();
      s.exclude->emplace_back(*v);
    } else if (n == "--force-exclude") {
      if (!no_value()) return r;
      o.force_exclude = true;
    } else if (n == "--fix") {
      if (!no_value()) return r;
      o.fix = true;
    } else if (n == "--diff") {
      if (!no_value()) return r;
      o.diff = true;
    } else {
      r.error = fmt::format("unknown option '{}'", a);
      return r;
    }
  }
  if (o.action == Action::ListRules || o.action == Action::Explain) {
    // (`--list-rules markdown` for `--list-rules=markdown` would otherwise print the text table
    // and drop the word.)
    if (!o.inputs.empty())
      r.error = fmt::format(
          "{} takes no input files, but '{}' was given{}",
          o.action == Action::ListRules ? "--list-rules" : "--explain", o.inputs.front(),
          o.action == Action::ListRules &&
                  (o.inputs.front() == "markdown" || o.inputs.front() == "text")
              ? fmt::format(" (for the format, --list-rules={})", o.inputs.front())
              : "");
    else if (format_given)
      r.error = o.action == Action::ListRules
                    ? "--format does not apply to --list-rules (use --list-rules=text or "
                      "--list-rules=markdown)"
                    : "--format does not apply to --explain, which prints text";
    return r;
  }
  if (o.action != Action::Lint) return r;
  if (o.inputs.empty()) {
    r.error = "no input files (use - for standard input)";
  } else if (o.fix && o.diff) {
    r.error = "--fix and --diff cannot be combined (--diff shows what --fix would write)";
  } else if (!o.config_file.empty() && o.no_config) {
    r.error = "--config and --no-config cannot be combined";
  } else if (o.dump_model && o.inputs.size() != 1) {
    r.error = "--dump-model takes exactly one input";
  } else if ((o.fix || o.diff) && o.dump_model) {
    r.error = "--dump-model cannot be combined with --fix or --diff";
  } else if (format_given && (o.diff || o.dump_model)) {
    r.error = o.diff ? "--format does not apply to --diff, which prints a unified diff"
                     : "--format does not apply to --dump-model, which prints JSON";
  } else if (std::count(o.inputs.begin(), o.inputs.end(), "") > 0) {
    // (An unset variable, most often: said as such, not as "mgflint: : cannot open".)
    r.error = "an input is an empty path ('')";
  } else if (std::count(o.inputs.begin(), o.inputs.end(), "-") > 1) {
    r.error = "standard input (-) can be read only once";
  } else if (!o.stdin_filename.empty() &&
             std::find(o.inputs.begin(), o.inputs.end(), "-") == o.inputs.end()) {
    r.error = "--stdin-filename names standard input, but - is not among the inputs";
  }
  return r;
}

std::string help_text() {
  return R"(mgflint - check MGF (Materials and Geometry Format) files

Usage:
  mgflint [options] PATH...
  mgflint --list-rules[=text|markdown]
  mgflint --explain CODE

Each PATH is a file, a directory (searched recursively for the files matching
the configured patterns, *.mgf by default, skipping hidden entries and version
control folders), or - for standard input. Findings are printed in source
order, files in the order given (directories in sorted order), whatever the
number of jobs.

Output:
  --format=FORMAT       output format for findings:
                          text    file:line:column, severity, message and code,
                                  then the source line with the range underlined
                                  (default)
                          gcc     one line per finding: file:line:column:
                                  error|warning|note: message [CODE]
                          json    one JSON object (schema version 1, see README)
                          sarif   SARIF 2.1.0 (GitHub code scanning and others)
                          github  GitHub Actions annotations (::error ...::...)
  -o, --output-file F   write the report to F instead of standard output (- for
                        standard output; never a file the run reads); also the
                        text of --list-rules and --explain
  --color=WHEN          colour the text format: auto (default: when standard
                        output is a terminal and NO_COLOR is unset), always,
                        never
  --statistics          also print the number of findings per rule
  --work-counters       also print, on standard error, the numeric work the
                        analyses did (colour conversions, transforms built,
                        faces analysed, predicates, tessellations): what the
                        scene's checks called for, and no more (not with
                        --diff or --dump-model)
  -q, --quiet           print only errors (no warnings, notes or summary)
  --max-warnings N      exit 1 when there are more than N warnings (said on
                        standard error, with --quiet too)

Rules (the command line overrides the configuration file):
  --select LIST         enable exactly these rules (comma-separated codes such
                        as MGF101, names such as unknown-entity, families such
                        as portability, code prefixes such as MGF5, or all)
  --extend-select LIST  enable these rules in addition
  --ignore LIST         disable these rules
  --rule RULE=LEVEL     set a rule's severity: off, hint, info, warning, error
                        (repeatable)
  --config FILE         use FILE instead of the nearest .mgflint.json
  --no-config           ignore every configuration file

Files:
  --preload FILE        analyse FILE first, so that the names it defines count
                        as defined (a scene fragment meant to be read after a
                        material or vertex library); repeatable, in order
  -I, --include-path D  search directory D for includes not found beside the
                        including file; repeatable, in order
  --glob PATTERN        in directories, lint the files matching PATTERN instead
                        of *.mgf (repeatable)
  --exclude PATTERN     skip files and folders matching PATTERN (repeatable)
  --force-exclude       apply the exclude patterns to the files and folders
                        named on the command line too (for pre-commit, which
                        names every file)
  --stdin-filename P    name standard input P in messages, find its
                        configuration from P, and resolve its includes relative
                        to P's directory
  -j, --jobs N          lint N files at a time (default: one per processor)

Fixes:
  --fix                 apply the safe fixes in place (atomically), then report
                        what remains; with - the fixed text goes to standard
                        output and the findings to standard error
  --diff                print the fixes as a unified diff instead of applying
                        them; exit 1 if any file would change
  --line-ends=STYLE     require lf or crlf line ends (line-end-style, MGF604;
                        fixable), or any (default)

Information:
  --dump-model          print the resolved model of the single input as JSON
                        (names with every version and value, objects, includes,
                        transforms, statistics) instead of findings; the
                        exit status is as for a normal run (schema:
                        lint/MODEL_DUMP.md)
  --list-rules[=FMT]    print the rule catalog (text table, or markdown with the
                        full documentation of every rule) and exit
  --explain CODE        print the documentation of one rule (by code such as
                        MGF101 or by name such as unknown-entity) and exit
  --version             print the version and exit
  -h, --help            print this help and exit
  --                    treat every following argument as a path

Inline suppressions (whole-line comments):
  # mgflint: disable-next-line CODE[,CODE...]
  # mgflint: disable CODE ... # mgflint: enable CODE
  # mgflint: disable-file CODE

Exit status:
  0  no errors, and no more warnings than --max-warnings (warnings and notes may
     have been printed); with --diff, nothing to change
  1  at least one error, or too many warnings; with --diff, some file would
     change
  2  usage error, invalid configuration, or a file could not be read or written
     (a message on standard error names the problem)
)";
}

}  // namespace mgf::lint
