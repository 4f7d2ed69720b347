// The formats that describe a whole run for programs: mgflint's own JSON (a versioned schema,
// documented in the README and checked against lint/mgflint-report.schema.json by a test) and
// SARIF 2.1.0 (for GitHub code scanning and other SARIF consumers, checked against the official
// schema). Also the per-rule statistics of --statistics. JSON is produced here, at the edge, and
// nowhere in the engine (ARCHITECTURE invariant 3).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "lint/run.hpp"

namespace mgf::lint {

// Version of the JSON report schema: incremented only for incompatible changes. Within a version
// fields are never removed or retyped; new ones may appear.
inline constexpr int kJsonReportVersion = 1;

struct RuleCount {
  RuleId rule;
  std::size_t count = 0;
  std::size_t fixable = 0;  // findings that carry a fix
};

// Findings per rule over `files`, most frequent first (then by code).
std::vector<RuleCount> rule_statistics(const std::vector<ReportedFile>& files);

// The --statistics table: count, code, name, severity, and how many are fixable.
std::string statistics_table(const std::vector<RuleCount>& counts);

struct MachineReportInput {
  const std::vector<ReportedFile>* files = nullptr;   // findings to report
  const std::vector<std::string>* checked = nullptr;  // every input read
  const std::vector<std::string>* errors = nullptr;   // I/O and preload problems
  bool statistics = false;                            // add the per-rule counts
  std::string working_directory;                      // absolute: the base of SARIF URIs
  // With --quiet: every finding, listed or not, so that the JSON summary can count what --quiet
  // left out (which --max-warnings still counts). Null otherwise.
  const std::vector<ReportedFile>* unfiltered = nullptr;
};

// The JSON report (one object, pretty-printed, ending in a newline).
std::string render_json(const MachineReportInput& in);

// A SARIF 2.1.0 log with one run: the tool with every rule of the catalog, one result per
// finding (with related locations and fixes), and the invocation's notifications for errors.
std::string render_sarif(const MachineReportInput& in);

// `path` as a SARIF artifact URI: relative paths percent-encoded as a URI reference (resolved
// against %SRCROOT%, the working directory), other paths as file:// URIs. Sets `relative`.
std::string artifact_uri(const std::string& path, const std::string& working_directory,
                         bool& relative);

}  // namespace mgf::lint
