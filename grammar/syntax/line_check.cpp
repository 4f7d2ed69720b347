#include "grammar/syntax/line_check.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <optional>
#include <string>

#include "grammar/quoted.hpp"
#include "grammar/syntax/argument_checks.hpp"
#include "grammar/syntax/transform_words.hpp"
#include "grammar/utf8.hpp"

namespace mgf::syntax {
namespace {

// Restricted Damerau-Levenshtein distance, capped: returns cap+1 as soon as it is exceeded.
std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t cap) {
  const std::size_t n = a.size(), m = b.size();
  if ((n > m ? n - m : m - n) > cap) return cap + 1;
  std::vector<std::size_t> prev2(m + 1), prev(m + 1), cur(m + 1);
  for (std::size_t j = 0; j <= m; ++j) prev[j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        cur[j] = std::min(cur[j], prev2[j - 2] + 1);
    }
    std::swap(prev2, prev);
    std::swap(prev, cur);
  }
  return prev[m];
}

std::string_view kind_noun(ArgType t) {
  switch (t) {
    case ArgType::VertexRef:
      return "vertex";
    case ArgType::ColorRef:
      return "colour";
    default:
      return "context";
  }
}

// A line with nothing for the line-level rules to say (no odd bytes, no continuation, within
// the length and word limits): what Checker::line_level() and clean_verdict() both skip.
bool plain_line(const LogicalLine& line) {
  return line.flags == 0 && line.continuations.empty() &&
         line.byte_length() <= kReferenceMaxLineBytes && line.tokens.size() <= kMaxWords;
}

// The line as Radiance's parser reads it around byte `at`: it ends lines at LF only (a lone CR is
// a blank to it) and joins them across `\` LF, so where lone CRs join our logical lines its line
// is longer than ours. [begin, end), `end` after its LF (or at the buffer's end); nullopt when it
// is longer than Radiance reads (it rejects such a line whole). `words` is counted only for a
// line long enough to hold kMaxWords of them (0 otherwise).
//
// Each call searches at most that far either way (memchr), and the line found is remembered per
// thread for the next call inside it: a file of lone CRs asks about one long line once per word.
// What is remembered is used again only where its bytes, and the line ends around them, are
// still there, so it cannot outlive its text.
struct RadianceLine {
  std::uint32_t begin = 0, end = 0;
  std::size_t words = 0;
  std::uint32_t bytes() const { return end - begin; }
};
std::optional<RadianceLine> radiance_line_around(std::string_view text, std::uint32_t at) {
  constexpr std::uint32_t kReach = kReferenceMaxLineBytes + 2;
  struct Remembered {
    std::string bytes;  // text[begin, begin + bytes.size())
    std::uint32_t begin = 0;
    bool whole = false;  // the line itself; else a stretch of a longer one, with no line end
    bool at_buffer_end = false;  // (whole) it ended at the end of its buffer, not at a LF
    RadianceLine line;
  };
  thread_local Remembered last;
  const auto size = static_cast<std::uint32_t>(text.size());
  const char* const data = text.data();
  const auto line_starts_at = [&](std::uint32_t b) {
    return b == 0 || (data[b - 1] == '\n' && !(b >= 2 && data[b - 2] == '\\'));
  };
  if (const auto n = static_cast<std::uint32_t>(last.bytes.size());
      n > 0 && at >= last.begin && at - last.begin < n && last.begin + n <= size &&
      std::memcmp(data + last.begin, last.bytes.data(), n) == 0) {
    if (!last.whole) return std::nullopt;
    if (line_starts_at(last.begin) && (!last.at_buffer_end || last.begin + n == size))
      return last.line;
  }
  const auto remember = [&](std::uint32_t b, std::uint32_t e, bool whole) {
    last.bytes.assign(data + b, e - b);
    last.begin = b;
    last.whole = whole;
    last.at_buffer_end = whole && e == size && (e == b || data[e - 1] != '\n');
  };
  // Back to the line's start, over continued LFs.
  const std::uint32_t floor = at > kReach ? at - kReach : 0;
  std::uint32_t b = at;
  for (;;) {
    const void* lf = b > floor ? memrchr(data + floor, '\n', b - floor) : nullptr;
    if (!lf) {
      if (floor == 0) {
        b = 0;
        break;
      }
      // Remembered without a leading LF: whether one is continued is told by the byte before
      // it, which must be part of what is compared.
      std::uint32_t from = floor + 1;
      while (from < at && data[from] == '\n') ++from;
      if (from < at) remember(from, at, false);
      return std::nullopt;
    }
    const auto k = static_cast<std::uint32_t>(static_cast<const char*>(lf) - data);
    if (k > 0 && data[k - 1] == '\\') {
      b = k;  // a continuation: on before it
      continue;
    }
    b = k + 1;
    break;
  }
  // On to its end, over continued LFs.
  const auto ceiling =
      static_cast<std::uint32_t>(std::min<std::uint64_t>(size, std::uint64_t{b} + kReach + 1));
  std::uint32_t e = at;
  for (;;) {
    const void* lf = e < ceiling ? std::memchr(data + e, '\n', ceiling - e) : nullptr;
    if (!lf) {
      if (ceiling == size) {
        e = size;
        break;
      }
      remember(b, ceiling, false);
      return std::nullopt;
    }
    const auto k = static_cast<std::uint32_t>(static_cast<const char*>(lf) - data);
    e = k + 1;
    if (!(k > 0 && data[k - 1] == '\\')) break;
  }
  RadianceLine r;
  r.begin = b;
  r.end = e;
  if (r.bytes() + 1 >= 2 * kMaxWords) {  // a shorter line cannot hold kMaxWords words
    bool in_word = false;
    for (std::uint32_t i = b; i < e; ++i) {
      const auto c = static_cast<unsigned char>(data[i]);
      const bool joins = c == '\\' && i + 1 < e && data[i + 1] == '\n';
      const bool space = is_blank(c) || c == '\r' || c == '\n' || joins;
      if (!space && !in_word) ++r.words;
      in_word = !space;
    }
  }
  remember(b, e, true);
  last.line = r;
  return r;
}

// Whether Radiance's line `r` is a comment to it: its first word begins with `#`.
bool radiance_comment(std::string_view text, const RadianceLine& r) {
  for (std::uint32_t i = r.begin; i < r.end; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (is_blank(c) || c == '\r' || c == '\n') continue;
    return c == '#';
  }
  return false;
}

// The slot of argument `i` (0-based, after the keyword) of a Variadic entity with `n` arguments:
// the prefix, the suffix at the end, the repeated group in between.
const ArgSlot& variadic_slot(const EntitySpec& spec, std::size_t i, std::size_t n) {
  const std::size_t pre = spec.prefix.size(), suf = spec.suffix.size();
  if (i < pre) return spec.prefix[i];
  if (n >= pre + suf && i >= n - suf) return spec.suffix[i - (n - suf)];
  return spec.repeat[(i - pre) % spec.repeat.size()];
}

class Checker {
 public:
  Checker(const LogicalLine& line, std::string_view text, DiagnosticSink& sink)
      : line_(line), text_(text), sink_(sink), tokens_(line.tokens) {}

  SyntaxLine run() {
    SyntaxLine result;
    if (!tokens_.empty()) {
      const std::string_view kw = word(tokens_[0]);
      result.entity = find_entity(kw);
      // A NUL byte ends the line where Radiance's parser reads it (MGF109, below): the words from
      // there on are not what it checks, so what they would say of the line is not said. What it
      // reads of the keyword is still checked: an unknown one is still unknown (`xyzzy\0`), the
      // part of a known one that it reads is not (`sph\0 a 1`: Radiance's `sph` is MGF109's).
      const bool nul = line_.flags & kLineHasNul;
      const bool nul_in_keyword =
          nul && (tokens_.size() == 1 || line_.first_nul.offset < tokens_[1].offset);
      const std::string_view read_of_keyword =
          nul_in_keyword ? kw.substr(0, line_.first_nul.offset - tokens_[0].offset) : kw;
      if (result.entity && !nul)
        check_entity(entity_spec(*result.entity));
      else if (!result.entity && !read_of_keyword.empty() &&
               (!nul_in_keyword || !find_entity(read_of_keyword)))
        unknown_entity();
    }
    line_level(result.entity);
    result.errors = static_cast<std::uint32_t>(sink_.errors());
    return result;
  }

 private:
  std::string_view word(const Token& t) const { return t.text(text_); }
  std::string_view word(std::size_t i) const { return word(tokens_[i]); }
  Range span(std::size_t first, std::size_t last) const {
    return {tokens_[first].start(), tokens_[last].end()};
  }
  Range whole() const { return span(0, tokens_.size() - 1); }
  std::size_t argc() const { return tokens_.size() - 1; }
  std::span<const Token> args() const { return tokens_.subspan(1); }

  // ---- line level -------------------------------------------------------------------------------

  void line_level(std::optional<Entity> entity) {
    if (plain_line(line_)) return;  // the common case: nothing to report
    const std::uint32_t bytes = line_.byte_length();
    const Range line_range{line_.start(), line_.stop()};
    if (bytes > kSpecMaxLineBytes)
      sink_.report(RuleId::LineTooLong, line_range,
                   "logical line is {} bytes long; MGF allows at most {} (line ends and "
                   "continuation backslashes included)",
                   bytes, kSpecMaxLineBytes);
    else if (bytes > kReferenceMaxLineBytes)
      sink_.report(RuleId::ReferenceLineLimit, line_range,
                   "logical line is {} bytes long; Radiance's parser rejects lines over {} bytes "
                   "(the specification allows {})",
                   bytes, kReferenceMaxLineBytes, kSpecMaxLineBytes);
    if (tokens_.size() > kMaxWords)
      sink_.report(RuleId::TooManyWords, span(kMaxWords, tokens_.size() - 1),
                   "line has {} words; Radiance's parser reads at most {} per logical line "
                   "(keyword included)",
                   tokens_.size(), kMaxWords);
    if (line_.flags & kLineHasNul)
      sink_.report(RuleId::NulByte, byte_range(line_.first_nul),
                   "NUL byte in the line; Radiance's parser silently ends the line here");
    if (line_.flags & kLineInvalidUtf8)
      sink_.report(RuleId::InvalidUtf8, byte_range(line_.first_bad_utf8),
                   "byte 0x{:02X} is not valid UTF-8",
                   static_cast<unsigned char>(text_[line_.first_bad_utf8.offset]));
    else if ((line_.flags & kLineNonAscii) &&
             !(line_.first_non_ascii.offset == 0 && text_.starts_with(kUtf8Bom)) &&
             (!entity || entity == Entity::Comment || entity == Entity::Include ||
              entity == Entity::Ies))
      sink_.report(RuleId::NonAscii, character_range(line_.first_non_ascii),
                   "non-ASCII character; MGF is an ASCII format");
    // One finding per logical line, at its first CR LF continuation: the fix (LF line ends) is
    // the same for all of them.
    const auto crlf =
        std::count_if(line_.continuations.begin(), line_.continuations.end(),
                      [](const Continuation& c) { return c.line_end == LineEnd::CrLf; });
    if (crlf > 0) {
      const auto first =
          std::find_if(line_.continuations.begin(), line_.continuations.end(),
                       [](const Continuation& c) { return c.line_end == LineEnd::CrLf; });
      // A comment's continuation is the one case where joining the lines can lose an entity
      // (Radiance reads the next line, the specification makes it part of the comment), and
      // which was meant only the author knows: no fix, and the finding says so.
      // (A `#word` line is one too: MGF114's fix makes it a comment, and joined as it stands,
      // the next line would be part of an unknown entity that Radiance skips.)
      // (And so is a line that a lone CR joins to a comment before it, for Radiance: it reads
      // on to the LF, and the comment's `#` begins its line.)
      std::optional<RadianceLine> radiance;
      if (joined_by_lone_cr()) radiance = radiance_line_around(text_, first->backslash.offset);
      const bool comment =
          entity == Entity::Comment ||
          (!entity && !tokens_.empty() && word(tokens_[0]).starts_with('#')) ||
          (joined_by_lone_cr() && (!radiance || radiance_comment(text_, *radiance)));
      if (Diagnostic* d = sink_.report(
              RuleId::CrlfContinuation, byte_range(first->backslash),
              "backslash continuation before CR LF{}: Radiance's parser does not join these "
              "lines, because it only recognises LF line ends{}",
              crlf > 1 ? fmt::format(" ({} in this {})", crlf,
                                     entity == Entity::Comment ? "comment"
                                     : entity                  ? "entity"
                                                               : "line")
                       : std::string(),
              comment ? "; in a comment, that decides whether the next line is read (no fix: "
                        "remove the backslash, or the CR, as meant)"
                      : "");
          d && !comment) {
        // The fix deletes the CR after each such backslash: `\` LF is joined by every parser,
        // and the file's other line ends stay as they are.
        for (const Continuation& c : line_.continuations)
          if (c.line_end == LineEnd::CrLf) {
            const Position cr{c.backslash.line, c.backslash.column + 1, c.backslash.offset + 1};
            d->fix.push_back({byte_range(cr), ""});
          }
      }
    }
    if ((line_.flags & kLineStrayBackslash) && entity != Entity::Comment)
      sink_.report(RuleId::StrayBackslash, byte_range(line_.stray_backslash),
                   "this backslash does not continue the line: {}",
                   line_.stray_backslash.offset + 1 == text_.size()
                       ? "it is the last byte of the file"
                       : "blanks follow it before the line end");
  }

  // Whether a lone CR ends this logical line or the one before it: Radiance's parser reads on
  // across it (radiance_line_around()), so its line differs from this one.
  bool joined_by_lone_cr() const {
    return line_.line_end == LineEnd::Cr || (line_.begin > 0 && text_[line_.begin - 1] == '\r');
  }

  static constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
  static Range byte_range(Position p) { return {p, {p.line, p.column + 1, p.offset + 1}}; }
  // The whole UTF-8 character that starts at `p` (the line is valid UTF-8 there), so that the
  // range never cuts one in two.
  Range character_range(Position p) const {
    const auto n = static_cast<std::uint32_t>(
        std::max<std::size_t>(1, utf8::sequence_length(text_, p.offset)));
    return {p, {p.line, p.column + n, p.offset + n}};
  }

  // ---- unknown keywords -----------------------------------------------------------------------

  void unknown_entity() {
    const Token& kw = tokens_[0];
    const std::string_view w = word(kw);
    if (kw.offset == 0 && w.starts_with(kUtf8Bom)) {
      // Invisible in an editor, so the plain message (`v` is unknown) would baffle. Radiance's
      // parser does read the line as an unknown entity and skips it: a finding, not a repair.
      const std::string_view rest = w.substr(kUtf8Bom.size());
      sink_.report(RuleId::UnknownEntity, kw.range(),
                   "the file begins with a UTF-8 byte-order mark, which Radiance's parser reads "
                   "as part of {}: the line is an unknown entity and is skipped (save the file "
                   "without a byte-order mark)",
                   rest.empty() ? std::string("the first word")
                                : fmt::format("the keyword {}", quoted(rest)));
      return;
    }
    if (w.size() > 1 && w[0] == '#') {
      // The fix adds a byte and a word: withheld where that would take the line past what
      // Radiance's parser reads, which would make a safe fix break the file. Its line is ours,
      // unless a lone CR joins ours to a neighbour.
      std::size_t bytes = line_.byte_length(), words = tokens_.size();
      if (joined_by_lone_cr()) {
        const std::optional<RadianceLine> r = radiance_line_around(text_, kw.offset);
        bytes = r ? r->bytes() : kReferenceMaxLineBytes + 1;
        words = r ? r->words : kMaxWords + 1;
      }
      const bool too_long = bytes + 1 > kReferenceMaxLineBytes;
      const bool too_many = words + 1 > kMaxWords;
      // `#mgflint:` with the blank is a suppression comment (the fix would switch findings off),
      // and `#mgflint:disable`, `#mgflint disable` would read as malformed ones; `#mgflint is
      // run by CI` would be prose (lint/suppressions.cpp draws the same lines).
      const std::string_view rest = w.substr(1);
      const bool directive = rest.starts_with("mgflint:") ||
                             (rest == "mgflint" && tokens_.size() >= 2 &&
                              (word(1).starts_with("disable") || word(1).starts_with("enable")));
      if (Diagnostic* d = sink_.report(
              RuleId::CommentNeedsSpace, kw.range(),
              "{} is not a comment: `#` must be followed by a blank{}", quoted(w),
              too_long    ? " (no fix: the blank would make the line longer than Radiance's "
                            "parser reads)"
              : too_many  ? " (no fix: the blank would make one word too many for Radiance's "
                            "parser)"
              : directive ? " (no fix: with it, this line would read as a suppression comment; "
                            "write `# mgflint: ` and the directive if one is meant)"
                          : "");
          d && !too_long && !too_many && !directive) {
        const Position at{kw.line, kw.column + 1, kw.offset + 1};
        d->fix.push_back({{at, at}, " "});
      }
      // Read as it stands or as the comment the fix makes it, a backslash at its end swallows
      // the next line.
      check_comment(fmt::format("the unknown entity {} above", quoted(w)));
      return;
    }
    if (kw.cls == TokenClass::Integer || kw.cls == TokenClass::Float) {
      const bool three_numbers =
          tokens_.size() == 3 && std::all_of(tokens_.begin(), tokens_.end(), [](const Token& t) {
            return t.cls == TokenClass::Integer || t.cls == TokenClass::Float;
          });
      if (three_numbers)
        sink_.report(RuleId::UnknownEntity, whole(),
                     "unknown entity {}: a line of three numbers is probably a point with its "
                     "keyword missing (`p {} {} {}`)",
                     quoted(w), word(0), word(1), word(2));
      else
        sink_.report(RuleId::UnknownEntity, kw.range(),
                     "unknown entity {}: a line must start with an entity keyword, not a number",
                     quoted(w));
      return;
    }
    if (auto e = suggest_entity(w)) {
      sink_.report(RuleId::UnknownEntity, kw.range(), "unknown entity {}; did you mean `{}`?",
                   quoted(w), entity_spec(*e).keyword);
      return;
    }
    if (w.find('/') != std::string_view::npos)
      sink_.report(RuleId::UnknownEntity, kw.range(),
                   "unknown entity {}: this looks like a file path (comments start with `# `, "
                   "includes with `i `)",
                   quoted(w));
    else
      sink_.report(RuleId::UnknownEntity, kw.range(), "unknown entity {}", quoted(w));
  }

  // ---- entities ---------------------------------------------------------------------------------

  void check_entity(const EntitySpec& spec) {
    switch (spec.shape) {
      case ShapeKind::Comment:
        check_comment();
        return;
      case ShapeKind::Fixed:
        check_positional(spec);
        return;
      case ShapeKind::Variadic:
        check_positional(spec);
        return;
      case ShapeKind::ContextControl:
        check_context(spec);
        return;
      case ShapeKind::Object:
        check_object(spec);
        return;
      case ShapeKind::Transform:
        if (argc() > 0) parse_transform_words(args(), text_, false, nullptr, sink_);
        return;
      case ShapeKind::Include:
        check_include(spec, false);
        return;
      case ShapeKind::Ies:
        check_include(spec, true);
        return;
      case ShapeKind::FaceHoles:
        check_face_holes(spec);
        return;
    }
  }

  // A continued comment swallows the next physical line; warn when that line reads as a valid
  // entity, which is what the author most likely meant.
  void check_comment(std::string_view above = "the comment above") {
    // Continuations and words are both in line order: one pass over the words for all of them
    // (a search from the first word each time made a comment continued 200,000 times take
    // minutes).
    auto from = tokens_.begin();
    for (const Continuation& c : line_.continuations) {
      const auto first = std::find_if(from, tokens_.end(),
                                      [&](const Token& t) { return t.line > c.backslash.line; });
      from = first;
      if (first == tokens_.end() || first->line != c.backslash.line + 1) continue;
      const auto e = find_entity(word(*first));
      if (!e || *e == Entity::Comment) continue;
      const auto last =
          std::find_if(first, tokens_.end(), [&](const Token& t) { return t.line != first->line; });
      LogicalLine sub;
      sub.begin = first->offset;
      sub.next = sub.end = (last - 1)->offset + (last - 1)->length;
      sub.tokens = std::span<const Token>(&*first, static_cast<std::size_t>(last - first));
      DiagnosticSink dry(nullptr);
      Checker probe(sub, text_, dry);
      if (probe.run().errors == 0)
        sink_.report(RuleId::CommentSwallowsEntity, {first->start(), (last - 1)->end()},
                     "this line is part of {}, which ends with a backslash; the `{}` entity "
                     "here is ignored",
                     above, entity_spec(*e).keyword);
    }
  }

  bool check_slot(const EntitySpec& spec, const ArgSlot& slot, const Token& t) {
    const std::string_view w = word(t);
    switch (slot.type) {
      case ArgType::Float:
      case ArgType::Integer: {
        const bool sole = spec.shape == ShapeKind::Fixed && spec.prefix.size() == 1;
        const ArgumentName what{spec.keyword, sole ? std::string_view() : slot.name};
        return check_number_word(t, text_, slot.type == ArgType::Integer, what, sink_);
      }
      case ArgType::NewName:
        if (t.cls == TokenClass::Name) return true;
        sink_.report(RuleId::IllegalName, t.range(), "{} is not a legal name: {}", quoted(w),
                     name_problem(w));
        return false;
      case ArgType::VertexRef:
      case ArgType::ColorRef:
      case ArgType::ContextRef: {
        if (t.cls == TokenClass::Name) return true;
        const std::string_view noun =
            slot.type == ArgType::ContextRef ? context_noun(spec) : kind_noun(slot.type);
        if (t.cls == TokenClass::Integer || t.cls == TokenClass::Float)
          sink_.report(RuleId::WrongArgumentType, t.range(),
                       "`{}` argument {} must be a {} name; {} is a number (are the arguments in "
                       "the right order?)",
                       spec.keyword, slot.name, noun, quoted(w));
        else
          sink_.report(RuleId::WrongArgumentType, t.range(),
                       "`{}` argument {} must be a {} name; {} can never be one ({})", spec.keyword,
                       slot.name, noun, quoted(w), name_problem(w));
        return false;
      }
      case ArgType::Equals:
        if (w == "=") return true;
        if (w.size() > 1 && w[0] == '=')
          sink_.report(RuleId::WrongArgumentType, t.range(),
                       "second argument of `{}` must be `=`; found {} (put a blank after `=`)",
                       spec.keyword, quoted(w));
        else
          sink_.report(RuleId::WrongArgumentType, t.range(),
                       "second argument of `{}` must be `=`; found {}", spec.keyword, quoted(w));
        return false;
      case ArgType::Path:
      case ArgType::TransformWords:
      case ArgType::Separator:
      case ArgType::Text:
        return true;
    }
    return true;
  }

  static std::string_view context_noun(const EntitySpec& spec) {
    switch (spec.entity) {
      case Entity::Color:
        return "colour";
      case Entity::Material:
        return "material";
      default:
        return "vertex";
    }
  }

  void count_error(const EntitySpec& spec, std::string_view requirement) {
    const std::size_t n = argc();
    sink_.report(RuleId::WrongArgumentCount, whole(), "`{}` {} (usage: {}); found {}", spec.keyword,
                 requirement, spec.signature, n);
  }

  void too_many(const EntitySpec& spec, std::size_t allowed, std::string_view requirement) {
    const std::size_t first = allowed + 1;  // token index of the first surplus argument
    const bool comment = word(first).starts_with('#');
    sink_.report(
        RuleId::WrongArgumentCount, span(first, tokens_.size() - 1),
        "`{}` {} (usage: {}); found {}{}", spec.keyword, requirement, spec.signature, argc(),
        comment ? "; MGF has no trailing comments, put the comment on a line of its own" : "");
  }

  // Fixed and Variadic shapes: prefix slots, repeated group, suffix slots.
  void check_positional(const EntitySpec& spec) {
    const std::size_t n = argc();
    const std::size_t pre = spec.prefix.size(), suf = spec.suffix.size(), rep = spec.repeat.size();
    if (spec.shape == ShapeKind::Fixed) {
      if (n > pre)
        too_many(spec, pre, fmt::format("takes {} argument{}", pre, pre == 1 ? "" : "s"));
      else if (n < pre)
        count_error(spec, fmt::format("takes {} argument{}", pre, pre == 1 ? "" : "s"));
      for (std::size_t i = 0; i < std::min(n, pre); ++i)
        check(spec, spec.prefix[i], tokens_[i + 1]);
      return;
    }
    const std::size_t min = pre + suf + rep * spec.min_repeat;
    if (n < min)
      count_error(spec, fmt::format("needs at least {} arguments", min));
    else if ((n - pre - suf) % rep != 0)
      count_error(spec, pre == 0 ? fmt::format("takes its arguments in groups of {}", rep)
                                 : fmt::format("takes its arguments in groups of {} after the "
                                               "first {}",
                                               rep, pre));
    // Type-check by position.
    for (std::size_t i = 0; i < n; ++i) check(spec, variadic_slot(spec, i, n), tokens_[i + 1]);
  }

  // check_slot() with the overwhelmingly common cases decided inline: an ordinary number in a
  // float slot, a name in a name or reference slot.
  void check(const EntitySpec& spec, const ArgSlot& slot, const Token& t) {
    if (t.flags == 0) {
      if (slot.type == ArgType::Float &&
          (t.cls == TokenClass::Float || t.cls == TokenClass::Integer))
        return;
      if (t.cls == TokenClass::Name &&
          (slot.type == ArgType::VertexRef || slot.type == ArgType::ColorRef ||
           slot.type == ArgType::NewName || slot.type == ArgType::ContextRef))
        return;
    }
    check_slot(spec, slot, t);
  }

  void check_context(const EntitySpec& spec) {
    const std::size_t n = argc();
    if (n > 3) too_many(spec, 3, "takes at most 3 arguments");
    for (std::size_t i = 0; i < std::min<std::size_t>(n, 3); ++i)
      check_slot(spec, spec.prefix[i], tokens_[i + 1]);
  }

  void check_object(const EntitySpec& spec) {
    if (argc() > 1) too_many(spec, 1, "takes at most 1 argument");
    if (argc() >= 1) check_slot(spec, spec.prefix[0], tokens_[1]);
  }

  void check_include(const EntitySpec& spec, bool ies) {
    if (argc() == 0) {
      count_error(spec, "needs a file path");
      return;
    }
    if (argc() > 1) parse_transform_words(args().subspan(1), text_, ies, nullptr, sink_);
  }

  void check_face_holes(const EntitySpec& spec) {
    const bool has_holes = std::any_of(tokens_.begin() + 1, tokens_.end(),
                                       [&](const Token& t) { return word(t).starts_with('-'); });
    if (!has_holes && argc() < 3) count_error(spec, "needs at least 3 vertices");
    // Contours are runs of vertices between separators; the reference treats every argument
    // that starts with `-` as a separator.
    std::size_t contour_start = 1;               // token index
    std::size_t contour = 0;                     // 0: the outer contour
    auto close_contour = [&](std::size_t end) {  // [contour_start, end) are vertices
      const std::size_t count = end - contour_start;
      if (contour == 0) {
        if (count < 3)
          sink_.report(RuleId::MalformedHole, span(1, end),
                       "the outer contour of `fh` needs at least 3 vertices before the first `-`; "
                       "found {}",
                       count);
      } else if (count == 0) {
        const Token& sep = tokens_[contour_start - 1];
        sink_.report(RuleId::EmptyHole, sep.range(), "{}",
                     end == tokens_.size() ? "trailing `-` with no hole after it"
                                           : "`-` followed by another `-`: an empty hole");
      } else if (count < 3) {
        sink_.report(RuleId::MalformedHole, span(contour_start - 1, end - 1),
                     "hole {} of `fh` needs at least 3 vertices; found {}", contour, count);
      }
    };
    for (std::size_t i = 1; i < tokens_.size(); ++i) {
      const Token& t = tokens_[i];
      const std::string_view w = word(t);
      if (!w.empty() && w[0] == '-') {
        if (w != "-")
          sink_.report(RuleId::WrongArgumentType, t.range(),
                       "{} is read as a hole separator because it starts with `-`; write `-` "
                       "alone (vertex names cannot start with `-`)",
                       quoted(w));
        close_contour(i);
        contour_start = i + 1;
        ++contour;
        continue;
      }
      check_slot(spec, spec.prefix[contour == 0 ? 0 : 2], t);
    }
    if (contour > 0) close_contour(tokens_.size());
  }

  const LogicalLine& line_;
  std::string_view text_;
  DiagnosticSink& sink_;
  std::span<const Token> tokens_;
};

}  // namespace

std::optional<Entity> suggest_entity(std::string_view w) {
  if (w.empty() || w.size() > 64) return std::nullopt;
  std::string lower(w);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (auto e = find_entity(lower)) return e;
  // The English words that the one-letter keywords stand for (and their usual short forms),
  // which neither a prefix nor an edit distance of one reaches.
  static constexpr std::pair<std::string_view, std::string_view> kWords[] = {
      {"vertex", "v"},     {"vert", "v"},      {"point", "p"},    {"normal", "n"}, {"norm", "n"},
      {"color", "c"},      {"colour", "c"},    {"material", "m"}, {"mat", "m"},    {"include", "i"},
      {"face", "f"},       {"polygon", "f"},   {"poly", "f"},     {"object", "o"}, {"obj", "o"},
      {"transform", "xf"}, {"cylinder", "cyl"}};
  for (const auto& [english, keyword] : kWords)
    if (lower == english) return find_entity(keyword);
  // A keyword that starts the word: `sphere` -> `sph`, `xform` -> `xf`. Longest wins.
  const EntitySpec* best = nullptr;
  for (const EntitySpec& s : entity_table())
    if (s.keyword.size() >= 2 && lower.starts_with(s.keyword) &&
        (!best || s.keyword.size() > best->keyword.size()))
      best = &s;
  if (best) return best->entity;
  if (w.size() < 2) return std::nullopt;
  for (const EntitySpec& s : entity_table()) {
    if (s.keyword == "#") continue;
    if (s.keyword.size() == 1 && w.size() < 3 && lower.size() != 2) continue;
    if (edit_distance(lower, s.keyword, 1) <= 1) return s.entity;
  }
  return std::nullopt;
}

std::optional<Entity> detail::clean_verdict(const LogicalLine& line, std::string_view text) {
  const std::span<const Token> t = line.tokens;
  if (t.empty() || !plain_line(line)) return std::nullopt;
  const std::optional<Entity> e = find_entity(t[0].text(text));
  if (!e) return std::nullopt;
  const EntitySpec& spec = entity_spec(*e);
  // What the checker accepts without a word: an ordinary number in a float slot, a name in a
  // name slot, `=` where it belongs. Integer slots and everything else take the full check.
  const auto fits = [&](const ArgSlot& slot, const Token& w) {
    if (w.flags != 0) return false;
    switch (slot.type) {
      case ArgType::Float:
        return w.cls == TokenClass::Float || w.cls == TokenClass::Integer;
      case ArgType::NewName:
      case ArgType::VertexRef:
      case ArgType::ColorRef:
      case ArgType::ContextRef:
        return w.cls == TokenClass::Name;
      case ArgType::Equals:
        return w.length == 1 && text[w.offset] == '=';
      default:
        return false;
    }
  };
  const std::size_t n = t.size() - 1;
  const std::size_t pre = spec.prefix.size();
  switch (spec.shape) {
    case ShapeKind::Fixed:
      if (n != pre) return std::nullopt;
      for (std::size_t i = 0; i < n; ++i)
        if (!fits(spec.prefix[i], t[i + 1])) return std::nullopt;
      break;
    case ShapeKind::Variadic: {
      const std::size_t suf = spec.suffix.size(), rep = spec.repeat.size();
      if (n < pre + suf + rep * spec.min_repeat || (n - pre - suf) % rep != 0) return std::nullopt;
      for (std::size_t i = 0; i < n; ++i)
        if (!fits(variadic_slot(spec, i, n), t[i + 1])) return std::nullopt;
      break;
    }
    case ShapeKind::ContextControl:
      if (n > 3) return std::nullopt;
      for (std::size_t i = 0; i < n; ++i)
        if (!fits(spec.prefix[i], t[i + 1])) return std::nullopt;
      break;
    default:
      return std::nullopt;
  }
  return e;
}

SyntaxLine detail::check_line_in_full(const LogicalLine& line, std::string_view text,
                                      std::vector<Diagnostic>* out, FindingGate* gate) {
  DiagnosticSink sink(out, gate);
  return Checker(line, text, sink).run();
}

SyntaxLine check_line(const LogicalLine& line, std::string_view text, std::vector<Diagnostic>* out,
                      FindingGate* gate) {
  if (const std::optional<Entity> e = detail::clean_verdict(line, text)) return {e, 0};
  return detail::check_line_in_full(line, text, out, gate);
}

void check_line_ends(const LineEndCounts& ends, std::vector<Diagnostic>& out) {
  if (ends.cr == 0) return;
  const Position at = ends.first_cr;
  // Among LF line ends, Radiance's parser reads a lone CR as a blank: the lines around it join.
  const bool mixed = ends.lf + ends.crlf > 0;
  out.push_back(make_diagnostic(
      RuleId::CrLineEnd, {at, {at.line, at.column + 1, at.offset + 1}},
      mixed ? fmt::format("{} line{} end{} with CR alone in a file with LF line ends too: the MGF "
                          "specification and these tools end a line there, but Radiance's parser "
                          "reads a lone "
                          "CR as a blank and joins the line with the next",
                          ends.cr, ends.cr == 1 ? "" : "s", ends.cr == 1 ? "s" : "")
            : fmt::format("the file ends {} line{} with CR alone; Radiance's parser only "
                          "recognises LF and reads such a file as one line",
                          ends.cr, ends.cr == 1 ? "" : "s")));
}

void check_syntax(std::string_view text, std::vector<Diagnostic>& out) {
  const std::size_t first = out.size();
  Scanner scanner(text);
  LogicalLine line;
  while (scanner.next(line)) check_line(line, text, &out);
  check_line_ends(scanner.line_ends(), out);
  std::stable_sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
                   [](const Diagnostic& a, const Diagnostic& b) {
                     return a.range.start.offset < b.range.start.offset;
                   });
}

}  // namespace mgf::syntax
