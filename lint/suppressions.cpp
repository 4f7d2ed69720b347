#include "lint/suppressions.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>

#include "grammar/quoted.hpp"
#include "grammar/syntax/scanner.hpp"

namespace mgf::lint {
namespace {

using syntax::LogicalLine;
using syntax::Token;

constexpr std::string_view kPrefix = "mgflint:";

struct Word {
  std::string_view text;
  Range range;
};

// Splits a selector list word by commas, keeping each part's range ("MGF101,MGF102").
void split_commas(const Token& t, std::string_view text, std::vector<Word>& out) {
  const std::string_view w = t.text(text);
  std::size_t start = 0;
  while (start <= w.size()) {
    const std::size_t comma = std::min(w.find(',', start), w.size());
    if (comma > start) {
      const auto col = static_cast<std::uint32_t>(t.column + start);
      const auto off = static_cast<std::uint32_t>(t.offset + start);
      const auto len = static_cast<std::uint32_t>(comma - start);
      out.push_back(
          {w.substr(start, comma - start), {{t.line, col, off}, {t.line, col + len, off + len}}});
    }
    start = comma + 1;
  }
}

Diagnostic problem(Range r, std::string message) {
  return make_diagnostic(RuleId::InvalidSuppression, r, std::move(message));
}

std::string_view kind_word(DirectiveKind k) {
  switch (k) {
    case DirectiveKind::DisableNextLine:
      return "disable-next-line";
    case DirectiveKind::Disable:
      return "disable";
    case DirectiveKind::Enable:
      return "enable";
    case DirectiveKind::DisableFile:
      return "disable-file";
  }
  return "disable";
}

bool is_directive_line(const LogicalLine& l, std::string_view text) {
  return l.tokens.size() >= 2 && l.tokens[0].text(text) == "#" &&
         l.tokens[1].text(text).starts_with("mgflint");
}

}  // namespace

bool Suppressions::suppress(const Diagnostic& d) {
  bool hit = false;
  for (SuppressionEntry& e : entries)
    if (e.selector.rules.test(rule_index(d.rule)) && d.range.start.line >= e.first_line &&
        d.range.start.line <= e.last_line) {
      e.used = true;
      hit = true;
    }
  return hit;
}

Suppressions parse_suppressions(std::string_view text) {
  Suppressions s;
  if (text.find("mgflint") == std::string_view::npos) return s;
  syntax::Scanner scanner(text);
  LogicalLine line;
  // disable-next-line entries waiting for their line: indices into s.entries.
  std::vector<std::size_t> pending;
  // Open `disable` entries: indices into s.entries, closed by `enable`.
  std::vector<std::size_t> open;
  constexpr std::uint32_t kEnd = 0xffffffffu;
  while (scanner.next(line)) {
    if (line.blank()) continue;
    if (!is_directive_line(line, text)) {
      for (std::size_t i : pending) {
        s.entries[i].first_line = line.first_line;
        s.entries[i].last_line = line.last_line;
      }
      pending.clear();
      continue;
    }
    const Token& head = line.tokens[1];
    const std::string_view head_text = head.text(text);
    if (head_text != kPrefix) {
      // `# mgflint disable ...`, `# mgflint:disable ...`: meant as a directive, so say why it is
      // not one. Other comments that merely start with the word (`# mgflint is run by CI`) are
      // prose, not directives.
      const bool verb_follows = head_text == "mgflint" && line.tokens.size() >= 3 &&
                                (line.tokens[2].text(text).starts_with("disable") ||
                                 line.tokens[2].text(text).starts_with("enable"));
      if (head_text.starts_with(kPrefix) || verb_follows)
        s.problems.push_back(problem(head.range(),
                                     "a suppression comment is `# mgflint:` and a blank, then the "
                                     "directive (`# mgflint: disable MGF101`)"));
      continue;
    }
    if (line.tokens.size() < 3) {
      s.problems.push_back(problem(head.range(),
                                   "`mgflint:` must be followed by disable-next-line, disable, "
                                   "enable or disable-file and a list of rules"));
      continue;
    }
    const Token& verb = line.tokens[2];
    const std::string_view v = verb.text(text);
    DirectiveKind kind;
    if (v == "disable-next-line")
      kind = DirectiveKind::DisableNextLine;
    else if (v == "disable")
      kind = DirectiveKind::Disable;
    else if (v == "enable")
      kind = DirectiveKind::Enable;
    else if (v == "disable-file")
      kind = DirectiveKind::DisableFile;
    else {
      s.problems.push_back(problem(
          verb.range(), fmt::format("unknown directive {}; expected disable-next-line, disable, "
                                    "enable or disable-file",
                                    mgf::quoted(v))));
      continue;
    }
    std::vector<Word> words;
    for (std::size_t i = 3; i < line.tokens.size(); ++i) {
      if (line.tokens[i].text(text) == "--") break;  // the reason follows
      split_commas(line.tokens[i], text, words);
    }
    if (words.empty()) {
      s.problems.push_back(problem(
          verb.range(), fmt::format("`{}` needs the rules it applies to (codes such as MGF101, "
                                    "names, families, or all)",
                                    kind_word(kind))));
      continue;
    }
    for (const Word& w : words) {
      auto sel = parse_selector(w.text);
      if (!sel) {
        s.problems.push_back(problem(w.range, unknown_selector_message(w.text)));
        continue;
      }
      if (kind == DirectiveKind::Enable) {
        bool closed = false;
        for (auto it = open.begin(); it != open.end();) {
          if (s.entries[*it].selector.text == sel->text) {
            s.entries[*it].last_line = line.first_line;
            it = open.erase(it);
            closed = true;
          } else {
            ++it;
          }
        }
        if (!closed)
          s.problems.push_back(
              problem(w.range, fmt::format("`enable {}` has no matching `disable {}` before it",
                                           sel->text, sel->text)));
        continue;
      }
      SuppressionEntry e;
      e.selector = std::move(*sel);
      e.range = w.range;
      e.kind = kind;
      switch (kind) {
        case DirectiveKind::DisableNextLine:
          // No line yet: covers nothing unless a line follows.
          e.first_line = kEnd;
          e.last_line = 0;
          pending.push_back(s.entries.size());
          break;
        case DirectiveKind::Disable:
          e.first_line = line.first_line;
          e.last_line = kEnd;
          open.push_back(s.entries.size());
          break;
        case DirectiveKind::DisableFile:
          e.first_line = 0;
          e.last_line = kEnd;
          break;
        case DirectiveKind::Enable:
          break;
      }
      s.entries.push_back(std::move(e));
    }
  }
  return s;
}

Diagnostic unused_suppression(const SuppressionEntry& e, bool enabled) {
  if (e.kind == DirectiveKind::DisableNextLine && e.first_line > e.last_line)
    return make_diagnostic(
        RuleId::UnusedSuppression, e.range,
        fmt::format("this suppression of {} hides nothing: no line follows it", e.selector.text));
  std::string where;
  switch (e.kind) {
    case DirectiveKind::DisableNextLine:
      where = "on the next line";
      break;
    case DirectiveKind::Disable:
      where = "in its range";
      break;
    default:
      where = "in this file";
      break;
  }
  const bool single = e.selector.rules.count() == 1;
  // The findings about the file's line ends are one per file, at the first line end concerned:
  // a line's suppression reaches them only there, and the way to hide them is disable-file.
  const bool line_ends = single && e.kind != DirectiveKind::DisableFile &&
                         (e.selector.rules.test(rule_index(RuleId::CrLineEnd)) ||
                          e.selector.rules.test(rule_index(RuleId::LineEndStyle)));
  std::string message =
      enabled ? fmt::format("this suppression of {} hides nothing: no {} finding {}{}",
                            e.selector.text, single ? e.selector.text : "matching", where,
                            line_ends ? " (the line-end findings are one per file, at its first "
                                        "line end concerned: disable-file hides them)"
                                      : "")
              : fmt::format(
                    "this suppression of {} hides nothing: {} turned off by the "
                    "configuration here",
                    e.selector.text, single ? "the rule is" : "those rules are");
  return make_diagnostic(RuleId::UnusedSuppression, e.range, std::move(message));
}

}  // namespace mgf::lint
