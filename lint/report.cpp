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

// The code point of the well-formed UTF-8 sequence of `n` bytes at s[i].
char32_t decode(std::string_view s, std::size_t i, std::size_t n) {
  const auto b = [&](std::size_t k) {
    return static_cast<char32_t>(static_cast<unsigned char>(s[i + k]));
  };
  if (n == 2) return (b(0) & 0x1f) << 6 | (b(1) & 0x3f);
  if (n == 3) return (b(0) & 0x0f) << 12 | (b(1) & 0x3f) << 6 | (b(2) & 0x3f);
  return (b(0) & 0x07) << 18 | (b(1) & 0x3f) << 12 | (b(2) & 0x3f) << 6 | (b(3) & 0x3f);
}

// Terminal columns of a code point: 2 for the wide and fullwidth characters of Unicode's East
// Asian Width property (CJK, Hangul, kana, fullwidth forms, emoji presentation), in the blocks
// where they are nearly all of it; 1 for the rest (combining marks are not given 0, so a mark on
// one is never lost). What terminals do, as the underlines of clang and rustc assume.
std::size_t display_width(char32_t c) {
  static constexpr std::pair<char32_t, char32_t> kWide[] = {
      {0x1100, 0x115f},   {0x231a, 0x231b},   {0x2329, 0x232a},   {0x23e9, 0x23ec},
      {0x23f0, 0x23f0},   {0x23f3, 0x23f3},   {0x25fd, 0x25fe},   {0x2614, 0x2615},
      {0x2648, 0x2653},   {0x267f, 0x267f},   {0x2693, 0x2693},   {0x26a1, 0x26a1},
      {0x26aa, 0x26ab},   {0x26bd, 0x26be},   {0x26c4, 0x26c5},   {0x26ce, 0x26ce},
      {0x26d4, 0x26d4},   {0x26ea, 0x26ea},   {0x26f2, 0x26f3},   {0x26f5, 0x26f5},
      {0x26fa, 0x26fa},   {0x26fd, 0x26fd},   {0x2705, 0x2705},   {0x270a, 0x270b},
      {0x2728, 0x2728},   {0x274c, 0x274c},   {0x274e, 0x274e},   {0x2753, 0x2755},
      {0x2757, 0x2757},   {0x2795, 0x2797},   {0x27b0, 0x27b0},   {0x27bf, 0x27bf},
      {0x2b1b, 0x2b1c},   {0x2b50, 0x2b50},   {0x2b55, 0x2b55},   {0x2e80, 0x303e},
      {0x3041, 0x3247},   {0x3250, 0x33ff},   {0x3400, 0x4dbf},   {0x4e00, 0x9fff},
      {0xa000, 0xa4cf},   {0xa960, 0xa97f},   {0xac00, 0xd7a3},   {0xf900, 0xfaff},
      {0xfe10, 0xfe19},   {0xfe30, 0xfe6f},   {0xff00, 0xff60},   {0xffe0, 0xffe6},
      {0x16fe0, 0x16fe4}, {0x16ff0, 0x16ff1}, {0x17000, 0x18cd5}, {0x18d00, 0x18d08},
      {0x1aff0, 0x1affe}, {0x1b000, 0x1b2ff}, {0x1f004, 0x1f004}, {0x1f0cf, 0x1f0cf},
      {0x1f18e, 0x1f18e}, {0x1f191, 0x1f19a}, {0x1f200, 0x1f251}, {0x1f260, 0x1f265},
      {0x1f300, 0x1f320}, {0x1f32d, 0x1f335}, {0x1f337, 0x1f37c}, {0x1f37e, 0x1f393},
      {0x1f3a0, 0x1f3ca}, {0x1f3cf, 0x1f3d3}, {0x1f3e0, 0x1f3f0}, {0x1f3f4, 0x1f3f4},
      {0x1f3f8, 0x1f43e}, {0x1f440, 0x1f440}, {0x1f442, 0x1f4fc}, {0x1f4ff, 0x1f53d},
      {0x1f54b, 0x1f54e}, {0x1f550, 0x1f567}, {0x1f57a, 0x1f57a}, {0x1f595, 0x1f596},
      {0x1f5a4, 0x1f5a4}, {0x1f5fb, 0x1f64f}, {0x1f680, 0x1f6c5}, {0x1f6cc, 0x1f6cc},
      {0x1f6d0, 0x1f6d2}, {0x1f6d5, 0x1f6d7}, {0x1f6dc, 0x1f6df}, {0x1f6eb, 0x1f6ec},
      {0x1f6f4, 0x1f6fc}, {0x1f7e0, 0x1f7eb}, {0x1f7f0, 0x1f7f0}, {0x1f90c, 0x1f93a},
      {0x1f93c, 0x1f945}, {0x1f947, 0x1f9ff}, {0x1fa70, 0x1faff}, {0x20000, 0x2fffd},
      {0x30000, 0x3fffd}};
  const auto* it = std::upper_bound(std::begin(kWide), std::end(kWide), c,
                                    [](char32_t x, const auto& r) { return x < r.first; });
  return it != std::begin(kWide) && c <= (it - 1)->second ? 2 : 1;
}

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
      width = display_width(decode(raw, i, u));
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
