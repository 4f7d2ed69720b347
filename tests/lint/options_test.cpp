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
      {{"--format=json", "x"}, "unknown --format 'json' (expected text or gcc)"},
      {{"--format"}, "option --format needs a value"},
      {{"--color=sometimes", "x"}, "unknown --color 'sometimes' (expected auto, always or never)"},
      {{"--bogus", "x"}, "unknown option '--bogus'"},
      {{"-q", "x"}, "unknown option '-q'"},
      {{"--explain"}, "option --explain needs a value"},
      {{"--list-rules=html"}, "unknown --list-rules format 'html' (expected text or markdown)"},
  };
  for (const Case& c : cases) EXPECT_EQ(parse(c.args).error, c.error);
}

TEST(Options, HelpMentionsEveryOption) {
  const std::string help = help_text();
  for (const char* o : {"--format", "--color", "--list-rules", "--explain", "--version", "--help",
                        "Exit status", "NO_COLOR"})
    EXPECT_NE(help.find(o), std::string::npos) << o;
}

}  // namespace
}  // namespace mgf::lint
