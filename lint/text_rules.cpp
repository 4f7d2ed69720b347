#include "lint/text_rules.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <string>

#include "grammar/model/model.hpp"
#include "grammar/syntax/lexical.hpp"
#include "grammar/syntax/line_check.hpp"

namespace mgf::lint {
namespace {

enum class End : std::uint8_t { None, Lf, CrLf, Cr };

struct PhysicalLine {
  std::uint32_t number;  // 0-based
  std::uint32_t begin;   // offset of the first byte
  std::uint32_t end;     // offset of the line end (or of the end of the text)
  End kind;
};

// Calls f(line) for every physical line, as the scanner splits them (LF, CR LF, lone CR).
template <typename F>
void for_each_line(std::string_view text, F&& f) {
  std::uint32_t number = 0, begin = 0;
  const auto size = static_cast<std::uint32_t>(text.size());
  std::uint32_t i = 0;
  while (i < size) {
    const char c = text[i];
    if (c != '\n' && c != '\r') {
      ++i;
      continue;
    }
    End kind = c == '\n' ? End::Lf : (i + 1 < size && text[i + 1] == '\n' ? End::CrLf : End::Cr);
    f(PhysicalLine{number, begin, i, kind});
    i += kind == End::CrLf ? 2 : 1;
    begin = i;
    ++number;
  }
  if (begin < size) f(PhysicalLine{number, begin, size, End::None});
}

Position at(const PhysicalLine& l, std::uint32_t offset) {
  return {l.number, offset - l.begin, offset};
}

std::string_view end_name(End e) {
  switch (e) {
    case End::Lf:
      return "LF";
    case End::CrLf:
      return "CR LF";
    case End::Cr:
      return "CR";
    case End::None:
      break;
  }
  return "none";
}

std::uint32_t end_length(End e) {
  return e == End::CrLf ? 2 : e == End::None ? 0 : 1;
}

// Whether a line end in place of a lone CR keeps what Radiance's parser reads. In a file that
// has LF line ends too, it reads a lone CR as a blank inside its line, which ends at an LF that
// no backslash continues. Where it rejects that line anyway (the line, read as it reads it, has a
// syntax error), a line end can only help. Where it accepts it, a line end keeps its reading
// only for a CR with words on at most one side within the line and no backslash before it (that
// would make it a continuation). In a file of lone CRs alone it reads one line, far too long: a
// line end anywhere helps. Asked about the lone CRs of a text in order; each of Radiance's lines
// is checked once.
class LoneCrJudge {
 public:
  explicit LoneCrJudge(std::string_view text)
      : text_(text), has_lf_(text.find('\n') != std::string_view::npos) {}

  // `l` ends in a lone CR.
  bool must_stay(const PhysicalLine& l) {
    if (!has_lf_) return false;
    if (l.end >= line_end_) read_line_around(l);
    const bool words_both_sides = first_word_ < l.end && last_word_ > l.end + 1;
    const bool backslash = l.end > l.begin && text_[l.end - 1] == '\\';
    return accepted_ && (words_both_sides || backslash);
  }

 private:
  // Radiance's blanks include CR.
  static bool blank(char c) { return syntax::is_blank(static_cast<unsigned char>(c)) || c == '\r'; }

  void read_line_around(const PhysicalLine& l) {
    const std::string_view text = text_;
    line_begin_ = l.begin;
    while (line_begin_ > 0 &&
           !(text[line_begin_ - 1] == '\n' && !(line_begin_ >= 2 && text[line_begin_ - 2] == '\\')))
      --line_begin_;
    line_end_ = l.end;
    while (line_end_ < text.size() &&
           !(text[line_end_] == '\n' && !(line_end_ > 0 && text[line_end_ - 1] == '\\')))
      ++line_end_;
    if (line_end_ < text.size()) ++line_end_;  // with its LF
    first_word_ = line_begin_;
    while (first_word_ < line_end_ && (blank(text[first_word_]) || text[first_word_] == '\n'))
      ++first_word_;
    last_word_ = line_end_;
    while (last_word_ > first_word_ &&
           (blank(text[last_word_ - 1]) || text[last_word_ - 1] == '\n'))
      --last_word_;
    // The line as Radiance's parser reads it: each lone CR a blank.
    std::string as_read(text.substr(line_begin_, line_end_ - line_begin_));
    for (std::size_t k = 0; k < as_read.size(); ++k)
      if (as_read[k] == '\r' && (k + 1 == as_read.size() || as_read[k + 1] != '\n'))
        as_read[k] = ' ';
    std::vector<Diagnostic> found;
    syntax::check_syntax(as_read, found);
    accepted_ = std::none_of(found.begin(), found.end(),
                             [](const Diagnostic& d) { return d.severity == Severity::Error; });
  }

  std::string_view text_;
  bool has_lf_;
  std::size_t line_begin_ = 0, line_end_ = 0;   // Radiance's line around the current CR
  std::size_t first_word_ = 0, last_word_ = 0;  // bounds of its words
  bool accepted_ = false;                       // Radiance's parser reads that line without error
};

}  // namespace

void check_text(std::string_view text, LineEnds style, std::vector<Diagnostic>& out,
                std::uint32_t max_trailing) {
  Diagnostic style_finding;
  std::uint32_t wrong[4] = {0, 0, 0, 0};
  std::uint64_t trailing = 0;
  std::size_t summary = 0;  // index in `out` of the finding past the cap
  // Whether the logical line that the physical line belongs to is a comment (a backslash before
  // the previous line end joined them), for its continuations below.
  // (A `#word` line counts as a comment: MGF114's fix makes it one.)
  bool joined = false, comment = false, word_comment = false;
  std::uint32_t logical_begin = 0;  // where that logical line begins
  std::uint32_t too_long = 0;       // wrong line ends left alone: CR LF would make lines too long
  std::uint32_t radiance_reads_on = 0;  // lone CRs left alone: Radiance reads a blank there
  LoneCrJudge judge(text);
  for_each_line(text, [&](const PhysicalLine& l) {
    if (!joined) {
      std::uint32_t k = l.begin;
      while (k < l.end && syntax::is_blank(static_cast<unsigned char>(text[k]))) ++k;
      comment = k < l.end && text[k] == '#';
      // A `#word` line: MGF114's fix will add a blank to it, which counts here too.
      word_comment =
          comment && k + 1 < l.end && !syntax::is_blank(static_cast<unsigned char>(text[k + 1]));
      logical_begin = l.begin;
    }
    joined = l.kind != End::None && l.end > l.begin && text[l.end - 1] == '\\';
    std::uint32_t j = l.end;
    while (j > l.begin && syntax::is_blank(static_cast<unsigned char>(text[j - 1]))) --j;
    // Blanks after a backslash make it a stray backslash (MGF115); deleting them would turn it
    // into a continuation and change what the file means.
    if (j < l.end && !(j > l.begin && text[j - 1] == '\\')) {
      const Range r{at(l, j), at(l, l.end)};
      // A line of blanks between a lone CR and a LF: deleting them would make the two line ends
      // one CR LF, one line fewer, which can join the lines around it. (Before a CR LF they
      // leave CR CR LF, still two line ends.)
      const bool merges_line_ends =
          j == l.begin && l.begin > 0 && text[l.begin - 1] == '\r' && l.kind == End::Lf;
      if (max_trailing != 0 && trailing > max_trailing) {
        if (!merges_line_ends) out[summary].fix.push_back({r, ""});
      } else {
        Diagnostic d = make_diagnostic(
            RuleId::TrailingWhitespace, r,
            fmt::format("{} trailing blank{} at the end of the line{}", l.end - j,
                        l.end - j == 1 ? "" : "s",
                        merges_line_ends ? " (no fix: this line of blanks keeps the CR before it "
                                           "and the line end after it apart)"
                                         : ""));
        if (!merges_line_ends) d.fix.push_back({r, ""});
        if (max_trailing != 0 && trailing == max_trailing) summary = out.size();
        out.push_back(std::move(d));
      }
      ++trailing;
    }
    if (style == LineEnds::Any || l.kind == End::None) return;
    const bool continued = l.end > l.begin && text[l.end - 1] == '\\';
    // What this line end should be. With CR LF, a continuation keeps LF: Radiance's parser joins
    // lines only across `\` LF (MGF502 crlf-continuation), so a `\` CR LF is left to that rule.
    End want = style == LineEnds::Lf ? End::Lf : End::CrLf;
    if (style == LineEnds::CrLf && continued) {
      if (l.kind == End::CrLf) return;
      want = End::Lf;
    }
    // A comment's `\` CR LF is left alone too: making it LF would have Radiance's parser join
    // the next line to the comment, which it reads now (MGF502 says so, with no fix).
    if (continued && comment && l.kind == End::CrLf) return;
    if (l.kind == want) return;
    const Range r{at(l, l.end), at(l, l.end + end_length(l.kind))};
    // A lone CR that Radiance's parser reads as a blank inside a line it accepts stays, as
    // MGF501's fix leaves it: a line end there would split that line.
    if (l.kind == End::Cr && judge.must_stay(l)) {
      if (wrong[0] + wrong[1] + wrong[2] + wrong[3] == 0)
        style_finding = make_diagnostic(RuleId::LineEndStyle, r, "");
      ++wrong[static_cast<int>(l.kind)];
      ++radiance_reads_on;
      return;
    }
    if (wrong[0] + wrong[1] + wrong[2] + wrong[3] == 0)
      style_finding = make_diagnostic(RuleId::LineEndStyle, r, "");
    ++wrong[static_cast<int>(l.kind)];
    // A longer line end must not take the logical line past what Radiance's parser reads (its
    // length counts the line end): the fix leaves that one, and the finding says so.
    // MGF114's blank comes first (it is withheld itself where it alone would not fit).
    const std::uint32_t grows = end_length(want) - std::min(end_length(want), end_length(l.kind));
    const std::uint32_t now = l.end + end_length(l.kind) - logical_begin;
    const std::uint32_t blank = word_comment && now + 1 <= syntax::kReferenceMaxLineBytes ? 1 : 0;
    if (grows > 0 && now + blank + grows > syntax::kReferenceMaxLineBytes) {
      ++too_long;
      return;
    }
    style_finding.fix.push_back({r, want == End::Lf ? "\n" : "\r\n"});
  });
  if (max_trailing != 0 && trailing > max_trailing) {
    const std::uint64_t more = trailing - max_trailing;
    out[summary].unlisted = more - 1;
    out[summary].message = trailing_summary_message(more, max_trailing);
  }
  const std::uint32_t total = wrong[1] + wrong[2] + wrong[3];
  if (total == 0) return;
  std::string kinds;
  for (End e : {End::Lf, End::CrLf, End::Cr}) {
    const std::uint32_t n = wrong[static_cast<int>(e)];
    if (n == 0) continue;
    if (!kinds.empty()) kinds += ", ";
    kinds += fmt::format("{} {}", n, end_name(e));
  }
  style_finding.message = fmt::format(
      "{} line end{} do{} not match the configured style {} ({}){}{}{}", total,
      total == 1 ? "" : "s", total == 1 ? "es" : "", style == LineEnds::Lf ? "LF" : "CR LF", kinds,
      style == LineEnds::CrLf ? "; continuation lines keep LF" : "",
      too_long == 0 ? std::string()
                    : fmt::format("; the fix leaves {} of them, whose line{} CR LF would make "
                                  "longer than Radiance's parser reads",
                                  too_long, too_long == 1 ? "" : "s"),
      radiance_reads_on == 0
          ? std::string()
          : fmt::format("; the fix leaves {} lone CR{}, where a line end would split what "
                        "Radiance's parser reads as one line",
                        radiance_reads_on, radiance_reads_on == 1 ? "" : "s"));
  out.push_back(std::move(style_finding));
}

std::string trailing_summary_message(std::uint64_t more, std::uint32_t kept) {
  return fmt::format("{}; this one's fix removes the trailing blanks of {}",
                     model::cap_summary_message(RuleId::TrailingWhitespace, more, kept),
                     more == 1 ? "its line" : "all of them");
}

void add_text_fixes(std::string_view text, std::vector<Diagnostic>& diagnostics) {
  Diagnostic* cr = nullptr;
  for (Diagnostic& d : diagnostics)
    if (d.rule == RuleId::CrLineEnd && d.fix.empty()) cr = &d;
  if (!cr) return;
  LoneCrJudge judge(text);
  std::uint32_t left = 0;
  for_each_line(text, [&](const PhysicalLine& l) {
    if (l.kind != End::Cr) return;
    if (judge.must_stay(l)) {
      ++left;
      return;
    }
    cr->fix.push_back({{at(l, l.end), at(l, l.end + 1)}, "\n"});
  });
  if (left > 0)
    cr->message += fmt::format(
        "; the fix leaves {} of them, where LF would split what Radiance's parser reads as one "
        "line",
        left);
}

}  // namespace mgf::lint
