#include "lint/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "grammar/utf8.hpp"

namespace mgf::lint {
namespace {

constexpr std::string_view kReset = "\033[0m";
constexpr std::string_view kBold = "\033[1m";

std::string_view severity_color(Severity s) {
  switch (s) {
    case Severity::Error:
      return "\033[1;31m";
    case Severity::Warning:
      return "\033[1;35m";
    default:
      return "\033[1;36m";
  }
}

// gcc's vocabulary: error, warning, note.
std::string_view gcc_severity(Severity s) {
  switch (s) {
    case Severity::Error:
      return "error";
    case Severity::Warning:
      return "warning";
    default:
      return "note";
  }
}

constexpr std::size_t kTabWidth = 4;
constexpr std::size_t kWindowBefore = 60, kWindowAfter = 100;

}  // namespace

std::string source_excerpt(std::string_view text, const Range& range, bool color) {
  const std::size_t begin =
      std::min<std::size_t>(range.start.offset - range.start.column, text.size());
  std::size_t stop = begin;
  while (stop < text.size() && text[stop] != '\n' && text[stop] != '\r') ++stop;
  const std::string_view raw = text.substr(begin, stop - begin);

  std::size_t mark_begin = std::min<std::size_t>(range.start.column, raw.size());
  std::size_t mark_end = range.end.line == range.start.line ? range.end.column : raw.size();
  mark_end = std::min(mark_end, raw.size());
  const bool point = mark_end <= mark_begin;

  // Window very long lines around the start of the range.
  std::size_t from = 0, to = raw.size();
  if (raw.size() > kWindowBefore + kWindowAfter) {
    from = mark_begin > kWindowBefore ? mark_begin - kWindowBefore : 0;
    to = std::min(raw.size(), from + kWindowBefore + kWindowAfter);
  }

  std::string shown, marks;
  if (from > 0) {
    shown += "...";
    marks += "   ";
  }
  std::size_t col = 0;
  for (std::size_t i = from; i < to;) {
    const auto c = static_cast<unsigned char>(raw[i]);
    std::size_t len = 1;
    std::string glyph;
    std::size_t width = 1;
    if (c == '\t') {
      width = kTabWidth - col % kTabWidth;
      glyph.assign(width, ' ');
    } else if (c >= 0x20 && c < 0x7f) {
      glyph = static_cast<char>(c);
    } else if (std::size_t u = c >= 0x80 ? utf8::sequence_length(raw, i) : 0; u > 0) {
      glyph = raw.substr(i, u);
      len = u;
    } else {
      glyph = "?";
    }
    const bool marked = point ? i == mark_begin : i >= mark_begin && i < mark_end;
    const char mark = !marked ? ' ' : (i == mark_begin ? '^' : '~');
    marks.append(1, mark);
    if (width > 1) marks.append(width - 1, marked ? '~' : ' ');
    shown += glyph;
    col += width;
    i += len;
  }
  if (point && mark_begin >= to) marks += '^';  // a point at (or past) the end of the line
  if (to < raw.size()) shown += "...";
  while (!marks.empty() && marks.back() == ' ') marks.pop_back();

  const std::string number = fmt::format("{}", range.start.line + 1);
  const std::string gutter(number.size(), ' ');
  std::string out;
  if (color)
    out = fmt::format(" {}{} |{} {}\n {}{} |{} \033[1;32m{}{}\n", kBold, number, kReset, shown,
                      kBold, gutter, kReset, marks, kReset);
  else
    out = fmt::format(" {} | {}\n {} | {}\n", number, shown, gutter, marks);
  return out;
}

namespace {

// Workflow commands: data escapes %, CR and LF; property values also ':' and ','.
std::string escape_data(std::string_view s, bool property) {
  std::string r;
  r.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '%':
        r += "%25";
        break;
      case '\r':
        r += "%0D";
        break;
      case '\n':
        r += "%0A";
        break;
      case ':':
        r += property ? "%3A" : ":";
        break;
      case ',':
        r += property ? "%2C" : ",";
        break;
      default:
        r += c;
    }
  }
  return r;
}

}  // namespace

std::string github_annotation(std::string_view path, const Diagnostic& d) {
  const RuleInfo& rule = rule_info(d.rule);
  const std::string_view command = d.severity == Severity::Error     ? "error"
                                   : d.severity == Severity::Warning ? "warning"
                                                                     : "notice";
  // GitHub's columns are 1-based and the end column inclusive; columns may only be given for an
  // annotation on a single line.
  // GitHub resolves the path against the repository root: `./a.mgf` must be given as `a.mgf`.
  const std::string normal = std::filesystem::path(path).lexically_normal().generic_string();
  std::string out = fmt::format("::{} file={},line={}", command, escape_data(normal, true),
                                d.range.start.line + 1);
  if (d.range.end.line > d.range.start.line) {
    fmt::format_to(std::back_inserter(out), ",endLine={}", d.range.end.line + 1);
  } else {
    fmt::format_to(std::back_inserter(out), ",col={}", d.range.start.column + 1);
    if (d.range.end.column > d.range.start.column + 1)
      fmt::format_to(std::back_inserter(out), ",endColumn={}", d.range.end.column);
  }
  fmt::format_to(std::back_inserter(out), ",title={}::{} [{}]\n",
                 escape_data(fmt::format("{} {}", rule.code, rule.name), true),
                 escape_data(d.message, false), rule.code);
  return out;
}

void append_report(std::string& out, std::string_view path, std::string_view text,
                   std::span<const Diagnostic> diagnostics, const ReportStyle& style) {
  for (const Diagnostic& d : diagnostics) {
    if (style.format == OutputFormat::Github) {
      out += github_annotation(path, d);
      continue;
    }
    const RuleInfo& rule = rule_info(d.rule);
    const auto line = d.range.start.line + 1, column = d.range.start.column + 1;
    if (style.format == OutputFormat::Gcc) {
      fmt::format_to(std::back_inserter(out), "{}:{}:{}: {}: {} [{}]\n", path, line, column,
                     gcc_severity(d.severity), d.message, rule.code);
      continue;
    }
    if (style.color)
      fmt::format_to(std::back_inserter(out), "{}{}:{}:{}:{} {}{}:{} {} {}[{}]{}\n", kBold, path,
                     line, column, kReset, severity_color(d.severity), severity_name(d.severity),
                     kReset, d.message, kBold, rule.code, kReset);
    else
      fmt::format_to(std::back_inserter(out), "{}:{}:{}: {}: {} [{}]\n", path, line, column,
                     severity_name(d.severity), d.message, rule.code);
    out += source_excerpt(text, d.range, style.color);
    for (const RelatedLocation& r : d.related)
      fmt::format_to(std::back_inserter(out), "  {}:{}:{}: note: {}\n",
                     r.file.empty() ? path : std::string_view(r.file), r.range.start.line + 1,
                     r.range.start.column + 1, r.message);
  }
}

}  // namespace mgf::lint
