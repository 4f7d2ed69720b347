// The one diagnostic type every layer produces: syntax, model, numerics and lint rules. A
// diagnostic names its rule (grammar/rules.hpp); message text is complete and self-contained, so
// front ends (mgflint, the server) only format, never rephrase.
#pragma once

#include <fmt/format.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "grammar/rules.hpp"
#include "grammar/source_range.hpp"

namespace mgf {

// A replacement of `range` by `text`; a fix is a list of non-overlapping edits.
struct TextEdit {
  Range range;
  std::string text;
  friend bool operator==(const TextEdit&, const TextEdit&) = default;
};

// A secondary location that explains the diagnostic (an earlier definition, the include line...).
// `file` is empty for "the same file as the diagnostic".
struct RelatedLocation {
  std::string file;
  Range range;
  std::string message;
  friend bool operator==(const RelatedLocation&, const RelatedLocation&) = default;
};

struct Diagnostic {
  RuleId rule{};
  Severity severity = Severity::Error;
  Range range;
  std::string message;
  std::vector<RelatedLocation> related;
  std::vector<TextEdit> fix;  // empty: no automatic fix
  // A rule past its per-file cap is summed up in one finding at the first it leaves out: the
  // findings of its rule that finding stands for besides its own (0 for every other finding).
  // Counts of findings (the summary line, --max-warnings, reports, statistics) include them.
  std::uint64_t unlisted = 0;
  friend bool operator==(const Diagnostic&, const Diagnostic&) = default;
};

// Builds a diagnostic with the rule's default severity.
inline Diagnostic make_diagnostic(RuleId rule, Range range, std::string message) {
  Diagnostic d;
  d.rule = rule;
  d.severity = rule_info(rule).default_severity;
  d.range = range;
  d.message = std::move(message);
  return d;
}

// Decides, before a finding is built, whether it is stored: the model lists at most so many
// findings of a rule per file and only counts the rest (model::Options::max_findings_per_rule).
// admit() returns false for a finding that is only to be counted, and counts it; it may then set
// `collect` to the finding that takes its fix edits instead (a summary that fixes what it
// counts).
class FindingGate {
 public:
  virtual bool admit(RuleId rule, Range range, Diagnostic*& collect) = 0;

 protected:
  ~FindingGate() = default;
};

// Collects diagnostics from one pass and counts errors. With a null target it only counts, and
// skips building messages: the syntax checker uses that for dry runs. With a gate, a finding the
// gate does not admit is counted as an error (if it is one) but neither formatted nor stored.
// report() returns the stored diagnostic, for the caller to add fix edits to (for a finding the
// gate only counted, the one it names to collect them), or nullptr.
class DiagnosticSink {
 public:
  explicit DiagnosticSink(std::vector<Diagnostic>* out, FindingGate* gate = nullptr)
      : out_(out), gate_(gate) {}

  template <typename... Args>
  Diagnostic* report(RuleId rule, Range range, fmt::format_string<Args...> format, Args&&... args) {
    if (rule_info(rule).default_severity == Severity::Error) ++errors_;
    if (!out_) return nullptr;
    if (Diagnostic* collect = nullptr; gate_ && !gate_->admit(rule, range, collect)) return collect;
    out_->push_back(make_diagnostic(rule, range, fmt::format(format, std::forward<Args>(args)...)));
    return &out_->back();
  }

  std::size_t errors() const { return errors_; }
  bool collecting() const { return out_ != nullptr; }

 private:
  std::vector<Diagnostic>* out_;
  FindingGate* gate_;
  std::size_t errors_ = 0;
};

}  // namespace mgf
