// Helpers for the lint library's tests: lint in-memory scenes under a configuration written as
// JSON text, and state the expected findings as data ("CODE@LINE:COLUMN", or
// "PATH|CODE@LINE:COLUMN" for included files), as the model tests do.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "grammar/model/file_source.hpp"
#include "lint/config.hpp"
#include "lint/engine.hpp"

namespace mgf::lint::test {

// A configuration parsed from `json` as if it were /project/.mgflint.json; fails the test if it
// does not parse.
inline Config config_from(const std::string& json,
                          const std::string& path = "/project/.mgflint.json") {
  ConfigResult r = parse_config(json, path);
  EXPECT_TRUE(r.config) << r.error.to_string();
  return r.config ? std::move(*r.config) : default_config("/project");
}

struct Linted {
  LintResult result;
  std::vector<std::string> findings;  // after finish_suppressions, every file in order
};

inline Linted lint(model::MemoryFileSource& files, const std::string& path, const std::string& text,
                   const Config& config, const CommandLineSettings* cli = nullptr) {
  LintOptions o;
  o.config = &config;
  o.command_line = cli;
  o.main_key = path;
  Linted l{lint_text(path, text, files, o), {}};
  for (FileFindings& f : l.result.files) {
    finish_suppressions(f);
    for (const Diagnostic& d : f.diagnostics)
      l.findings.push_back(
          (f.is_input ? std::string() : f.path + "|") + std::string(rule_info(d.rule).code) + "@" +
          std::to_string(d.range.start.line + 1) + ":" + std::to_string(d.range.start.column + 1));
  }
  return l;
}

inline std::vector<std::string> findings(const std::string& text, const Config& config,
                                         const CommandLineSettings* cli = nullptr) {
  model::MemoryFileSource files;
  return lint(files, "/project/main.mgf", text, config, cli).findings;
}

inline std::vector<std::string> findings(const std::string& text) {
  return findings(text, default_config("/project"));
}

using Findings = std::vector<std::string>;

}  // namespace mgf::lint::test
