// Command-line parsing of mgflint, including every usage error.
#include "lint/cli/options.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace mgf::lint {
namespace {

ParsedOptions parse(std::vector<std::string_view> args) {
  return parse_options(args);
}

TEST(Options, FilesAndDefaults) {
  const auto p = parse({"a.mgf", "-", "dir"});
  ASSERT_TRUE(p.error.empty());
  EXPECT_EQ(p.options.action, Action::Lint);
  EXPECT_EQ(p.options.inputs, (std::vector<std::string>{"a.mgf", "-", "dir"}));
  EXPECT_EQ(p.options.format, OutputFormat::Text);
  EXPECT_EQ(p.options.color, ColorChoice::Auto);
}

TEST(Options, FormatBothSpellings) {
  EXPECT_EQ(parse({"--format=gcc", "x"}).options.format, OutputFormat::Gcc);
  EXPECT_EQ(parse({"--format", "gcc", "x"}).options.format, OutputFormat::Gcc);
  EXPECT_EQ(parse({"--color=never", "x"}).options.color, ColorChoice::Never);
  EXPECT_EQ(parse({"--color", "always", "x"}).options.color, ColorChoice::Always);
}

TEST(Options, DoubleDashEndsOptions) {
  const auto p = parse({"--", "--format=gcc", "-x"});
  ASSERT_TRUE(p.error.empty());
  EXPECT_EQ(p.options.inputs, (std::vector<std::string>{"--format=gcc", "-x"}));
}

TEST(Options, Actions) {
  EXPECT_EQ(parse({"--help"}).options.action, Action::Help);
  EXPECT_EQ(parse({"-h"}).options.action, Action::Help);
  EXPECT_EQ(parse({"--version"}).options.action, Action::Version);
  EXPECT_EQ(parse({"--list-rules"}).options.action, Action::ListRules);
  EXPECT_EQ(parse({"--list-rules=markdown"}).options.catalog_format, CatalogFormat::Markdown);
  const auto e = parse({"--explain", "MGF101"});
  EXPECT_EQ(e.options.action, Action::Explain);
  EXPECT_EQ(e.options.explain, "MGF101");
}

TEST(Options, UsageErrors) {
  struct Case {
    std::vector<std::string_view> args;
    const char* error;
  };
  const Case cases[] = {
      {{}, "no input files (use - for standard input)"},
      {{"--format=xml", "x"}, "unknown --format 'xml' (expected text, gcc, json, sarif or github)"},
      {{"--format"}, "option --format needs a value"},
      {{"--color=sometimes", "x"}, "unknown --color 'sometimes' (expected auto, always or never)"},
      {{"--bogus", "x"}, "unknown option '--bogus'"},
      {{"-x", "x"}, "unknown option '-x'"},
      {{"--max-warnings=many", "x"}, "--max-warnings needs a non-negative integer, not 'many'"},
      {{"--jobs", "-1", "x"}, "--jobs needs a non-negative integer, not '-1'"},
      {{"--jobs=5000", "x"}, "--jobs 5000 is more than the limit of 1024"},
      {{"--select", "MGF999", "x"}, "--select: unknown rule 'MGF999'; did you mean 'MGF109'?"},
      {{"--ignore=,", "x"}, "--ignore needs a list of rules"},
      {{"--rule", "MGF101", "x"},
       "--rule needs RULE=SEVERITY with SEVERITY off, hint, info, warning or error, not 'MGF101'"},
      {{"--rule", "MGF101=loud", "x"},
       "--rule needs RULE=SEVERITY with SEVERITY off, hint, info, warning or error, not "
       "'MGF101=loud'"},
      {{"--rule", "unknown-entitiy=off", "x"},
       "--rule: unknown rule 'unknown-entitiy'; did you mean 'unknown-entity'?"},
      {{"--line-ends=mac", "x"}, "unknown --line-ends 'mac' (expected lf, crlf or any)"},
      {{"--fix", "--diff", "x"},
       "--fix and --diff cannot be combined (--diff shows what --fix "
       "would write)"},
      {{"--config", "c.json", "--no-config", "x"}, "--config and --no-config cannot be combined"},
      {{"--dump-model", "a", "b"}, "--dump-model takes exactly one input"},
      {{"--diff", "--format=json", "x"},
       "--format does not apply to --diff, which prints a unified diff"},
      {{"--format", "sarif", "--dump-model", "x"},
       "--format does not apply to --dump-model, which prints JSON"},
      {{"-", "x", "-"}, "standard input (-) can be read only once"},
      {{"-o", "", "x"}, "--output-file needs a file name"},
      {{"--explain"}, "option --explain needs a value"},
      {{"--list-rules=html"}, "unknown --list-rules format 'html' (expected text or markdown)"},
      {{"--list-rules", "markdown"},
       "--list-rules takes no input files, but 'markdown' was given (for the format, "
       "--list-rules=markdown)"},
      {{"--explain", "MGF101", "x.mgf"}, "--explain takes no input files, but 'x.mgf' was given"},
      // On/off options take no value: "--fix=no" must not fix.
      {{"--fix=no", "x"}, "option --fix takes no value (found '--fix=no')"},
      {{"--diff=false", "x"}, "option --diff takes no value (found '--diff=false')"},
      {{"--statistics=no", "x"}, "option --statistics takes no value (found '--statistics=no')"},
      {{"--quiet=yes", "x"}, "option --quiet takes no value (found '--quiet=yes')"},
      {{"--dump-model=1", "x"}, "option --dump-model takes no value (found '--dump-model=1')"},
      {{"--no-config=1", "x"}, "option --no-config takes no value (found '--no-config=1')"},
      {{"--force-exclude=0", "x"},
       "option --force-exclude takes no value (found '--force-exclude=0')"},
      {{"--help=x"}, "option --help takes no value (found '--help=x')"},
      {{"x.mgf", ""}, "an input is an empty path ('')"},
      {{"--", ""}, "an input is an empty path ('')"},
      {{"--version=2"}, "option --version takes no value (found '--version=2')"},
      {{"--stdin-filename", "a.mgf", "x"},
       "--stdin-filename names standard input, but - is not among the inputs"},
  };
  for (const Case& c : cases) EXPECT_EQ(parse(c.args).error, c.error);
}

TEST(Options, EveryFormat) {
  EXPECT_EQ(parse({"--format=json", "x"}).options.format, OutputFormat::Json);
  EXPECT_EQ(parse({"--format=sarif", "x"}).options.format, OutputFormat::Sarif);
  EXPECT_EQ(parse({"--format=github", "x"}).options.format, OutputFormat::Github);
}

TEST(Options, OutputAndExitControls) {
  const auto p =
      parse({"-o", "r.txt", "--statistics", "-q", "--max-warnings", "3", "-j", "2", "x"});
  ASSERT_TRUE(p.error.empty()) << p.error;
  EXPECT_EQ(p.options.output_file, "r.txt");
  EXPECT_TRUE(p.options.statistics);
  EXPECT_TRUE(p.options.quiet);
  EXPECT_EQ(p.options.max_warnings, 3u);
  EXPECT_EQ(p.options.jobs, 2u);
  EXPECT_EQ(parse({"x"}).options.jobs, 0u);                    // default: one per hardware thread
  EXPECT_EQ(parse({"-o", "-", "x"}).options.output_file, "");  // "-": standard output
  EXPECT_FALSE(parse({"x"}).options.max_warnings);
}

TEST(Options, ShortOptionsTakeAnAttachedValue) {
  // As compilers and getopt do: -j2, -Ilib, -oreport.txt.
  const auto p = parse({"-j2", "-Ilib", "-I", "more", "-oreport.txt", "x"});
  ASSERT_TRUE(p.error.empty()) << p.error;
  EXPECT_EQ(p.options.jobs, 2u);
  EXPECT_EQ(*p.options.settings.paths.include_path, (std::vector<std::string>{"lib", "more"}));
  EXPECT_EQ(p.options.output_file, "report.txt");
  EXPECT_EQ(p.options.inputs, (std::vector<std::string>{"x"}));
  EXPECT_EQ(parse({"-jx", "x"}).error, "--jobs needs a non-negative integer, not 'x'");
  EXPECT_EQ(parse({"-qx", "x"}).error, "unknown option '-qx'") << "flags take no value";
}

TEST(Options, RuleSettingsBecomeTheCommandLineLayer) {
  const auto p =
      parse({"--select", "syntax,MGF205", "--select=style", "--extend-select", "MGF5", "--ignore",
             "unknown-entity", "--rule", "MGF205=error", "--rule", "portability=off", "x"});
  ASSERT_TRUE(p.error.empty()) << p.error;
  const RuleLayer& l = p.options.settings.rules;
  ASSERT_TRUE(l.select);
  ASSERT_EQ(l.select->size(), 3u);  // repeated --select options add up
  EXPECT_EQ((*l.select)[0].text, "syntax");
  EXPECT_EQ((*l.select)[1].text, "MGF205");
  EXPECT_EQ((*l.select)[2].text, "style");
  ASSERT_EQ(l.extend_select.size(), 1u);
  EXPECT_EQ(l.extend_select[0].text, "MGF5");
  ASSERT_EQ(l.ignore.size(), 1u);
  EXPECT_EQ(l.ignore[0].text, "MGF101");
  ASSERT_EQ(l.rules.size(), 2u);
  EXPECT_EQ(l.rules[0].second, Severity::Error);
  EXPECT_FALSE(l.rules[1].second);  // off
}

TEST(Options, PathSettings) {
  const auto p = parse({"--preload", "a.mgf", "--preload=b.mgf", "-I", "lib", "--include-path",
                        "/usr/share/mgf", "--glob", "*.inc", "--exclude", "build/**",
                        "--line-ends=crlf", "--force-exclude", "--config", "c.json", "x"});
  ASSERT_TRUE(p.error.empty()) << p.error;
  const CommandLineSettings& s = p.options.settings;
  EXPECT_EQ(*s.paths.preload, (std::vector<std::string>{"a.mgf", "b.mgf"}));
  EXPECT_EQ(*s.paths.include_path, (std::vector<std::string>{"lib", "/usr/share/mgf"}));
  EXPECT_EQ(*s.files, (std::vector<std::string>{"*.inc"}));
  EXPECT_EQ(*s.exclude, (std::vector<std::string>{"build/**"}));
  EXPECT_EQ(s.paths.line_ends, LineEnds::CrLf);
  EXPECT_TRUE(p.options.force_exclude);
  EXPECT_EQ(p.options.config_file, "c.json");
  EXPECT_TRUE(parse({"--no-config", "x"}).options.no_config);
}

TEST(Options, HelpFitsAnEightyColumnTerminal) {
  const std::string help = help_text();
  std::size_t start = 0;
  while (start < help.size()) {
    const std::size_t end = help.find('\n', start);
    EXPECT_LE(end - start, 80u) << help.substr(start, end - start);
    start = end + 1;
  }
}

TEST(Options, Fixes) {
  EXPECT_TRUE(parse({"--fix", "x"}).options.fix);
  EXPECT_TRUE(parse({"--diff", "x"}).options.diff);
}

TEST(Options, HelpMentionsEveryOption) {
  const std::string help = help_text();
  for (const char* o : {"--format",
                        "--color",
                        "--list-rules",
                        "--explain",
                        "--version",
                        "--help",
                        "--output-file",
                        "--statistics",
                        "--quiet",
                        "--max-warnings",
                        "--select",
                        "--extend-select",
                        "--ignore",
                        "--rule",
                        "--config",
                        "--no-config",
                        "--preload",
                        "--include-path",
                        "--glob",
                        "--exclude",
                        "--force-exclude",
                        "--stdin-filename",
                        "--jobs",
                        "--fix",
                        "--diff",
                        "--line-ends",
                        "--dump-model",
                        "json",
                        "sarif",
                        "github",
                        "disable-next-line",
                        "disable-file",
                        "Exit status",
                        "NO_COLOR"})
    EXPECT_NE(help.find(o), std::string::npos) << o;
}

}  // namespace
}  // namespace mgf::lint
