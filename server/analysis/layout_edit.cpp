#include "server/analysis/layout_edit.hpp"

#include <algorithm>
#include <cstring>

#include "grammar/syntax/line_check.hpp"
#include "grammar/syntax/scanner.hpp"
#include "lint/text_rules.hpp"
#include "server/analysis/analysis.hpp"

namespace mgf::lsp::analysis {
namespace {

// Layout edits chained onto one model before a full analysis starts afresh: each one adds a map
// that every position query walks (a few nanoseconds each: the edit's own lines are looked up
// only for positions inside them). The forced full analysis, and the longer debounce it causes
// for the next three edits, then concern under 0.4% of edits, so it stays out of the 99th
// percentile of edit latency.
constexpr std::size_t kMaxLayoutChain = 1024;

// Length of the common prefix of a and b, compared in blocks (the texts can be 100 MB).
std::size_t common_prefix(std::string_view a, std::string_view b) {
  const std::size_t n = std::min(a.size(), b.size());
  constexpr std::size_t kBlock = 4096;
  std::size_t i = 0;
  while (i + kBlock <= n && std::memcmp(a.data() + i, b.data() + i, kBlock) == 0) i += kBlock;
  while (i < n && a[i] == b[i]) ++i;
  return i;
}

// Length of the common suffix of a and b, at most `limit`.
std::size_t common_suffix(std::string_view a, std::string_view b, std::size_t limit) {
  constexpr std::size_t kBlock = 4096;
  std::size_t s = 0;
  while (s + kBlock <= limit && std::memcmp(a.data() + a.size() - s - kBlock,
                                            b.data() + b.size() - s - kBlock, kBlock) == 0)
    s += kBlock;
  while (s < limit && a[a.size() - 1 - s] == b[b.size() - 1 - s]) ++s;
  return s;
}

std::uint32_t line_breaks(std::string_view text) {
  std::uint32_t n = static_cast<std::uint32_t>(std::count(text.begin(), text.end(), '\n'));
  for (std::size_t i = text.find('\r'); i != std::string_view::npos; i = text.find('\r', i + 1))
    if (i + 1 >= text.size() || text[i + 1] != '\n') ++n;
  return n;
}

// The end of the physical line that contains `from` (after its LF), or the end of the text.
std::size_t line_end_after(std::string_view text, std::size_t from) {
  const std::size_t nl = text.find('\n', from);
  return nl == std::string_view::npos ? text.size() : nl + 1;
}

// Regions where lines could join or split other than at LF: a CR anywhere, a backslash before
// a line end (a continuation).
bool plain_lines(std::string_view region) {
  if (region.find('\r') != std::string_view::npos) return false;
  return region.find("\\\n") == std::string_view::npos;
}

// One word-bearing line of a touched range, as the scanner reads it.
struct ScannedLine {
  std::uint32_t line = 0;    // physical line, relative to the range
  std::uint32_t start = 0;   // offset of the line start, relative to the range
  std::uint32_t length = 0;  // bytes before the line end
  std::vector<syntax::Token> tokens;
};

std::vector<ScannedLine> scan(std::string_view region) {
  std::vector<ScannedLine> out;
  syntax::Scanner scanner(region);
  syntax::LogicalLine line;
  while (scanner.next(line)) {
    if (line.blank()) continue;
    ScannedLine s;
    s.line = line.first_line;
    s.start = line.begin;
    s.length = (line.line_end == syntax::LineEnd::None ? line.next : line.next - 1) - line.begin;
    s.tokens.assign(line.tokens.begin(), line.tokens.end());
    out.push_back(std::move(s));
  }
  return out;
}

// The syntax layer's verdicts and findings on a touched range, in the file's positions.
struct SyntaxOfRegion {
  std::vector<std::pair<std::optional<syntax::Entity>, std::uint32_t>> verdicts;
  std::vector<Diagnostic> findings;
};

void shift(Range& r, std::uint32_t lines, std::uint32_t bytes) {
  r.start.line += lines;
  r.start.offset += bytes;
  r.end.line += lines;
  r.end.offset += bytes;
}

void shift(Diagnostic& d, std::uint32_t lines, std::uint32_t bytes) {
  shift(d.range, lines, bytes);
  for (TextEdit& e : d.fix) shift(e.range, lines, bytes);
  for (RelatedLocation& r : d.related)
    if (r.file.empty()) shift(r.range, lines, bytes);
}

SyntaxOfRegion syntax_of(std::string_view region, std::uint32_t first_line, std::uint32_t begin) {
  SyntaxOfRegion out;
  syntax::Scanner scanner(region);
  syntax::LogicalLine line;
  while (scanner.next(line)) {
    const syntax::SyntaxLine v = syntax::check_line(line, region, &out.findings);
    if (!line.blank()) out.verdicts.emplace_back(v.entity, v.errors);
  }
  for (Diagnostic& d : out.findings) shift(d, first_line, begin);
  return out;
}

bool same_findings(const std::vector<Diagnostic>& a, const std::vector<Diagnostic>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].rule != b[i].rule || a[i].message != b[i].message) return false;
  return true;
}

}  // namespace

std::optional<LayoutMap> LayoutMap::between(std::string_view base, std::string_view current,
                                            const std::optional<TextChange>& changed) {
  LayoutMap map;
  const auto growth =
      static_cast<std::int64_t>(current.size()) - static_cast<std::int64_t>(base.size());
  // Where the texts differ: [p, size - s) of each, from the record of the edits when it agrees
  // with the sizes, else by comparing them.
  std::size_t p, s;
  std::optional<std::uint32_t> known_line;
  // (A record that spans most of the text, as a full-text change does, is slower to scan than
  // the texts are to compare.)
  constexpr std::uint32_t kLongestRecord = 1u << 20;
  if (changed && changed->growth == growth && changed->begin <= changed->end &&
      changed->end - changed->begin <= kLongestRecord && changed->end <= current.size() &&
      static_cast<std::int64_t>(changed->end) - growth >= changed->begin) {
    p = changed->begin;
    s = current.size() - changed->end;
    known_line = changed->line;
  } else {
    p = common_prefix(base, current);
    s = p == base.size() && p == current.size()
            ? 0
            : common_suffix(base, current, std::min(base.size(), current.size()) - p);
  }
  if (p == base.size() && p == current.size()) {
    map.begin_ = map.base_end_ = map.current_end_ = static_cast<std::uint32_t>(base.size());
    return map;
  }
  std::size_t begin = p;
  while (begin > 0 && base[begin - 1] != '\n') --begin;
  // The line before must not continue into the touched lines.
  if (begin >= 2 && base[begin - 2] == '\\') return std::nullopt;
  const std::size_t base_end = line_end_after(base, base.size() - s);
  const std::size_t current_end = line_end_after(current, current.size() - s);
  const std::string_view rb = base.substr(begin, base_end - begin);
  const std::string_view rc = current.substr(begin, current_end - begin);
  if (!plain_lines(rb) || !plain_lines(rc)) return std::nullopt;

  const std::vector<ScannedLine> lb = scan(rb), lc = scan(rc);
  if (lb.size() != lc.size()) return std::nullopt;
  map.begin_ = static_cast<std::uint32_t>(begin);
  map.base_end_ = static_cast<std::uint32_t>(base_end);
  map.current_end_ = static_cast<std::uint32_t>(current_end);
  // Line numbers count LF, CR LF and lone CR line ends, as the scanner does.
  map.first_line_ = known_line ? *known_line : line_breaks(base.substr(0, begin));
  const auto newlines = [](std::string_view r) {
    return static_cast<std::uint32_t>(std::count(r.begin(), r.end(), '\n'));
  };
  map.line_delta_ = static_cast<std::int64_t>(newlines(rc)) - newlines(rb);
  map.at_eof_ = base_end == base.size() && (rb.empty() || rb.back() != '\n');
  map.lines_.reserve(lb.size());
  for (std::size_t i = 0; i < lb.size(); ++i) {
    const ScannedLine &a = lb[i], &b = lc[i];
    // A comment line (`#` and a blank) means nothing to the fold: its other words may change.
    const bool comment = a.tokens[0].text(rb) == "#" && b.tokens[0].text(rc) == "#";
    if (!comment && a.tokens.size() != b.tokens.size()) return std::nullopt;
    Line line{map.first_line_ + a.line,
              map.first_line_ + b.line,
              map.begin_ + a.start,
              map.begin_ + b.start,
              a.length,
              b.length,
              {}};
    line.words.reserve(a.tokens.size());
    for (std::size_t k = 0; k < (comment ? 1 : a.tokens.size()); ++k) {
      if (a.tokens[k].text(rb) != b.tokens[k].text(rc)) return std::nullopt;
      line.words.push_back({a.tokens[k].column, b.tokens[k].column, a.tokens[k].length});
    }
    map.lines_.push_back(std::move(line));
  }
  map.current_region_ = std::string(rc);
  return map;
}

Position LayoutMap::map(const Position& p, bool forward) const {
  const std::uint32_t end = forward ? base_end_ : current_end_;
  const bool after = p.offset > end || (p.offset == end && !at_eof_);
  if (p.offset < begin_) return p;
  if (after) {
    const std::int64_t lines = forward ? line_delta_ : -line_delta_;
    const std::int64_t bytes = forward ? byte_delta() : -byte_delta();
    return {static_cast<std::uint32_t>(p.line + lines), p.column,
            static_cast<std::uint32_t>(p.offset + bytes)};
  }
  const auto from_start = [forward](const Line& l) {
    return forward ? l.base_start : l.current_start;
  };
  // The word-bearing line the position is on (blank lines have no counterpart: their positions
  // go to the start of the touched lines; no model position lies on them).
  auto it = std::upper_bound(lines_.begin(), lines_.end(), p.offset,
                             [&](std::uint32_t off, const Line& l) { return off < from_start(l); });
  if (it == lines_.begin()) return {first_line_, 0, begin_};
  const Line& l = *(it - 1);
  const std::uint32_t from_length = forward ? l.base_length : l.current_length;
  const std::uint32_t to_length = forward ? l.current_length : l.base_length;
  const std::uint32_t column = p.offset - from_start(l);
  if (column > from_length + 1) return {first_line_, 0, begin_};
  const auto from_col = [forward](const Word& w) {
    return forward ? w.base_column : w.current_column;
  };
  const auto to_col = [forward](const Word& w) {
    return forward ? w.current_column : w.base_column;
  };
  auto w = std::upper_bound(l.words.begin(), l.words.end(), column,
                            [&](std::uint32_t c, const Word& x) { return c < from_col(x); });
  std::uint32_t mapped;
  if (w == l.words.begin()) {
    // In the blanks before the first word: the line start stays the line start, other
    // positions keep their distance before the word (at least column 0).
    const std::uint32_t before = from_col(*w) - column;
    mapped = column == 0 ? 0 : to_col(*w) - std::min(before, to_col(*w));
  } else {
    const Word& x = *(w - 1);
    if (column <= from_col(x) + x.length) {
      mapped = to_col(x) + (column - from_col(x));
    } else if (column >= from_length) {
      mapped = to_length + (column - from_length);  // the line end (or its LF)
    } else {
      const std::uint32_t limit = w == l.words.end() ? to_length : to_col(*w);
      mapped = std::min(to_col(x) + x.length + (column - from_col(x) - x.length), limit);
    }
  }
  const std::uint32_t line = forward ? l.current_line : l.base_line;
  const std::uint32_t start = forward ? l.current_start : l.base_start;
  return {line, mapped, start + mapped};
}

Position LayoutMap::to_current(const Position& p) const {
  return map(p, true);
}

Range LayoutMap::to_current(const Range& r) const {
  return {map(r.start, true), map(r.end, true)};
}

std::uint32_t LayoutMap::to_base_offset(std::uint32_t current_offset) const {
  return map({0, 0, current_offset}, false).offset;
}

std::optional<AnalysisResult> reanalyze_layout(const std::shared_ptr<const Snapshot>& previous,
                                               const AnalysisInput& input) {
  if (!previous || !previous->model || !previous->text || previous->model_behind ||
      previous->findings.empty() || previous->document_suppressions ||
      previous->document_line_ends == lint::LineEnds::CrLf ||
      previous->layouts.size() >= kMaxLayoutChain)
    return std::nullopt;
  const model::Model& m = *previous->model;
  if (previous->document_file >= m.files.size()) return std::nullopt;
  // Nothing the analysis read from disk may have changed (a client may not report it).
  if (previous->disk_inputs_changed()) return std::nullopt;
  const model::FileInfo& file = m.files[previous->document_file];
  const std::string_view before_text = *previous->text;
  std::optional<LayoutMap> map = LayoutMap::between(before_text, input.text, input.changed);
  if (!map) return std::nullopt;
  const std::vector<FileDiagnostics>& before = previous->findings;
  // A suppression comment typed (or edited) changes what is reported.
  if (before_text.substr(map->begin(), map->base_end() - map->begin()).find("mgflint") !=
          std::string_view::npos ||
      map->current_region().find("mgflint") != std::string_view::npos)
    return std::nullopt;
  // The one message that quotes line numbers (an overlap names where both blocks opened).
  if (map->line_delta() != 0)
    for (const FileDiagnostics& f : before)
      for (const Diagnostic& d : f.diagnostics)
        if (d.rule == RuleId::OverlappingContexts) return std::nullopt;

  // The touched lines must read the same to the syntax layer (same entities, same errors, the
  // same findings but for their positions): then the fold takes the same steps on them.
  const std::uint32_t begin = map->begin(), first = map->first_line();
  const SyntaxOfRegion old_syntax =
      syntax_of(before_text.substr(begin, map->base_end() - begin), first, begin);
  const SyntaxOfRegion new_syntax = syntax_of(map->current_region(), first, begin);
  if (old_syntax.verdicts != new_syntax.verdicts ||
      !same_findings(old_syntax.findings, new_syntax.findings))
    return std::nullopt;

  AnalysisResult result;
  result.files.reserve(before.size());
  std::vector<bool> paired(old_syntax.findings.size());
  for (std::size_t k = 0; k < before.size(); ++k) {
    const bool is_document = k == 0;
    FileDiagnostics to{before[k].uri, {}, before[k].text};
    to.diagnostics.reserve(before[k].diagnostics.size());
    for (const Diagnostic& was : before[k].diagnostics) {
      const bool touched = is_document && map->in_base_region(was.range.start.offset);
      if (touched && was.rule == RuleId::TrailingWhitespace) continue;  // found again below
      Diagnostic d = was;
      bool replaced = false;
      if (touched)
        for (std::size_t j = 0; j < old_syntax.findings.size() && !replaced; ++j) {
          const Diagnostic& o = old_syntax.findings[j];
          if (paired[j] || o.rule != d.rule || o.range.start.offset != d.range.start.offset ||
              o.range.end.offset != d.range.end.offset || o.message != d.message)
            continue;
          paired[j] = true;
          d.range = new_syntax.findings[j].range;
          d.fix = new_syntax.findings[j].fix;
          replaced = true;
        }
      if (is_document && !replaced) {
        d.range = map->to_current(d.range);
        for (TextEdit& e : d.fix) e.range = map->to_current(e.range);
      }
      for (RelatedLocation& r : d.related)
        if ((r.file.empty() && is_document) || r.file == file.path)
          r.range = map->to_current(r.range);
      to.diagnostics.push_back(std::move(d));
    }
    result.files.push_back(std::move(to));
  }
  // Trailing blanks on the touched lines, placed as the engine's stable sort by start offset
  // places text findings: after the model's at the same offset.
  if (previous->document_rules.on(RuleId::TrailingWhitespace)) {
    std::vector<Diagnostic> found;
    lint::check_text(map->current_region(), lint::LineEnds::Any, found, 0);
    std::erase_if(found, [](const Diagnostic& d) { return d.rule != RuleId::TrailingWhitespace; });
    std::vector<Diagnostic>& out = result.files[0].diagnostics;
    const auto trailing = [](const std::vector<Diagnostic>& ds) {
      return static_cast<std::size_t>(std::count_if(ds.begin(), ds.end(), [](const Diagnostic& d) {
        return d.rule == RuleId::TrailingWhitespace;
      }));
    };
    if (trailing(before[0].diagnostics) > lint::kMaxTrailingFindings ||
        trailing(out) + found.size() > lint::kMaxTrailingFindings) {
      // Past the cap, which lines are listed and what the summary counts depend on the whole
      // text: the rule runs on all of it again (a pass over the bytes, still far less than an
      // analysis), and its findings are merged in.
      found.clear();
      lint::check_text(input.text, lint::LineEnds::Any, found);
      std::erase_if(found,
                    [](const Diagnostic& d) { return d.rule != RuleId::TrailingWhitespace; });
      std::vector<Diagnostic> model_findings;
      model_findings.reserve(out.size());
      for (Diagnostic& d : out)
        if (d.rule != RuleId::TrailingWhitespace) model_findings.push_back(std::move(d));
      out.clear();
      std::size_t k = 0;
      for (Diagnostic& d : found) {
        while (k < model_findings.size() &&
               model_findings[k].range.start.offset <= d.range.start.offset)
          out.push_back(std::move(model_findings[k++]));
        d.severity = previous->document_rules.level(d.rule);
        out.push_back(std::move(d));
      }
      for (; k < model_findings.size(); ++k) out.push_back(std::move(model_findings[k]));
    } else {
      for (Diagnostic& d : found) {
        shift(d, first, begin);
        d.severity = previous->document_rules.level(d.rule);
        const auto at = std::upper_bound(
            out.begin(), out.end(), d.range.start.offset,
            [](std::uint32_t off, const Diagnostic& x) { return off < x.range.start.offset; });
        out.insert(at, std::move(d));
      }
    }
  }

  auto snapshot = std::make_shared<Snapshot>();
  snapshot->version = input.version;
  snapshot->text = keep_text(input);
  snapshot->files = previous->files;
  snapshot->model = previous->model;
  snapshot->path = previous->path;
  snapshot->config_path = previous->config_path;
  snapshot->config = previous->config;
  snapshot->model_options = previous->model_options;
  snapshot->document_file = previous->document_file;
  snapshot->includer = previous->includer;
  snapshot->main_path = previous->main_path;
  snapshot->main_text = previous->main_text;
  snapshot->open_uris = previous->open_uris;
  snapshot->base = previous->base ? previous->base : previous;
  snapshot->layouts = previous->layouts;
  snapshot->layouts.push_back(std::make_shared<const LayoutMap>(std::move(*map)));
  snapshot->findings = result.files;
  snapshot->document_rules = previous->document_rules;
  snapshot->document_suppressions = previous->document_suppressions;
  snapshot->document_line_ends = previous->document_line_ends;
  snapshot->disk_inputs = previous->disk_inputs;
  result.snapshot = std::move(snapshot);
  return result;
}

}  // namespace mgf::lsp::analysis
