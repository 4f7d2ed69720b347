// Rendering diagnostics for people and tools. Every renderer appends to a string, so results can
// be produced in parallel and printed in a deterministic order, and tests compare them exactly.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "grammar/diagnostic.hpp"

namespace mgf::lint {

// text and gcc render file by file (append_report); json and sarif describe the whole run
// (lint/machine_report.hpp); github is GitHub Actions' workflow-command annotations, line by line.
enum class OutputFormat { Text, Gcc, Json, Sarif, Github };

struct ReportStyle {
  OutputFormat format = OutputFormat::Text;
  bool color = false;  // ANSI colours (text format only)
};

// Appends the report of one file's diagnostics (already in source order) to `out`, in the text,
// gcc or github format. `text` is the file's content, used for the source excerpt of the text
// format. Lines and columns are printed 1-based; columns count bytes, as gcc and clang do.
void append_report(std::string& out, std::string_view path, std::string_view text,
                   std::span<const Diagnostic> diagnostics, const ReportStyle& style);

// The source line of `range.start` with a caret underline, as the text format shows it (no
// colour). Tabs are expanded, unprintable bytes shown as `?`, very long lines windowed.
std::string source_excerpt(std::string_view text, const Range& range, bool color = false);

// One GitHub Actions annotation (`::error file=...,line=...::message`), with the escaping the
// workflow-command syntax requires. Errors are `error`, warnings `warning`, the rest `notice`.
std::string github_annotation(std::string_view path, const Diagnostic& d);

}  // namespace mgf::lint
