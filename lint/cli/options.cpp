#include "lint/cli/options.hpp"

#include <fmt/format.h>

#include <optional>

namespace mgf::lint {
namespace {

// Splits "--name=value"; for "--name" alone the value comes from the next argument if the
// option requires one.
struct Arg {
  std::string_view name;
  std::optional<std::string_view> value;
};

Arg split(std::string_view a) {
  const auto eq = a.find('=');
  if (a.starts_with("--") && eq != std::string_view::npos)
    return {a.substr(0, eq), a.substr(eq + 1)};
  return {a, std::nullopt};
}

}  // namespace

ParsedOptions parse_options(std::span<const std::string_view> args) {
  ParsedOptions r;
  Options& o = r.options;
  bool only_inputs = false;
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
    if (arg.name == "-h" || arg.name == "--help") {
      o.action = Action::Help;
    } else if (arg.name == "--version") {
      o.action = Action::Version;
    } else if (arg.name == "--format") {
      const auto v = value();
      if (!v) return r;
      if (*v == "text")
        o.format = OutputFormat::Text;
      else if (*v == "gcc")
        o.format = OutputFormat::Gcc;
      else {
        r.error = fmt::format("unknown --format '{}' (expected text or gcc)", *v);
        return r;
      }
    } else if (arg.name == "--color") {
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
    } else if (arg.name == "--list-rules") {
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
    } else if (arg.name == "--preload") {
      const auto v = value();
      if (!v) return r;
      o.preload.emplace_back(*v);
    } else if (arg.name == "--stdin-filename") {
      const auto v = value();
      if (!v) return r;
      o.stdin_filename = *v;
    } else if (arg.name == "--dump-model") {
      o.dump_model = true;
    } else if (arg.name == "--explain") {
      const auto v = value();
      if (!v) return r;
      o.action = Action::Explain;
      o.explain = *v;
    } else {
      r.error = fmt::format("unknown option '{}'", a);
      return r;
    }
  }
  if (o.action == Action::Lint && o.inputs.empty())
    r.error = "no input files (use - for standard input)";
  return r;
}

std::string help_text() {
  return R"(mgflint - check MGF (Materials and Geometry Format) files

Usage:
  mgflint [options] PATH...
  mgflint --list-rules[=text|markdown]
  mgflint --explain CODE

Each PATH is a file, a directory (searched recursively for *.mgf files, skipping
hidden entries), or - for standard input. Findings are printed in source order,
files in the order given (directories in sorted order).

Options:
  --format=FORMAT     output format for findings:
                        text  file:line:column, severity, message and code, then
                              the source line with the range underlined (default)
                        gcc   one line per finding:
                              file:line:column: error|warning|note: message [CODE]
  --color=WHEN        colour the text format: auto (default: when standard output
                      is a terminal and NO_COLOR is unset), always, never
  --preload FILE      analyse FILE first, so that the names it defines count as
                      defined (a scene fragment meant to be read after a material
                      or vertex library); repeatable, in order
  --stdin-filename P  name standard input P in messages, and resolve its
                      includes relative to P's directory
  --dump-model        print the resolved model of the single input as JSON
                      (names with every version and value, objects, includes,
                      transforms, statistics) instead of findings; the exit
                      status is as for a normal run (schema: lint/MODEL_DUMP.md)
  --list-rules[=FMT]  print the rule catalog (text table, or markdown with the
                      full documentation of every rule) and exit
  --explain CODE      print the documentation of one rule (by code such as MGF101
                      or by name such as unknown-entity) and exit
  --version           print the version and exit
  -h, --help          print this help and exit
  --                  treat every following argument as a path

Exit status:
  0  no errors (warnings and notes may have been printed)
  1  at least one error
  2  usage error, or a file could not be read (a message on standard error names it)
)";
}

}  // namespace mgf::lint
