#include "server/analysis/word_edit.hpp"

#include <fmt/format.h>
#include <string.h>  // memmem, memrchr (GNU)

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/entities.hpp"
#include "grammar/model/huge_pages.hpp"
#include "grammar/rules.hpp"
#include "grammar/syntax/line_check.hpp"
#include "grammar/syntax/scanner.hpp"
#include "grammar/syntax/word_class.hpp"
#include "lint/engine.hpp"
#include "lint/text_rules.hpp"
#include "server/analysis/analysis.hpp"

namespace mgf::lsp::analysis {

// What the tier needs of a full analysis besides its model, computed on its first word edit.
struct WordIndex {
  bool usable = false;  // the analysis qualifies at all (see index_of)
  // The main file's `xf` blocks: the offset of the line that opens each and of its closing `xf`
  // (UINT32_MAX while open), in reading order.
  struct Block {
    std::uint32_t line_begin, closed;
  };
  std::vector<Block> transforms;
  // Whether vertices are only ever defined `v name =` and used by surfaces (no select, no
  // template): then a vertex's versions and use counts in the model say where it is defined and
  // how often it occurs, and the text is searched only as far as needed.
  bool simple_vertices = false;
  // Every symbol name as (case-folded hash, exact hash), sorted: a name has a case variant when
  // another entry has its folded hash (a collision only makes the tier decline).
  std::vector<std::pair<std::uint64_t, std::uint64_t>> folded;
};

// The lines a chain of word edits changed since the full analysis, in the current text's
// offsets and the full analysis's, sorted; and the vertex names those edits wrote or removed.
// Edits never add or remove line ends, so a line keeps its number.
struct WordChain {
  struct Line {
    std::uint32_t current_begin, current_next, base_begin, base_next;
  };
  std::vector<Line> lines;
  std::vector<std::string> names;
};

namespace {

using syntax::Entity;

constexpr std::size_t kMaxMentions = 4096;            // lines that mention one name
constexpr std::size_t kMaxRechecks = 1024;            // surfaces whose checks run again
constexpr std::size_t kMaxBlockLines = 256;           // lines read for one vertex's field lines
constexpr std::size_t kMaxBackwardBytes = 64u << 20;  // searched backwards for definitions
constexpr std::size_t kMaxTransforms = 4096;
constexpr std::size_t kMaxChain = 4096;  // lines changed before a full analysis starts afresh

using syntax::is_surface;

// Whether word `i` of a surface line with `count` words names a vertex.
bool vertex_slot(Entity e, std::size_t i, std::size_t count, std::string_view word) {
  switch (e) {
    case Entity::Face:
      return i >= 1;
    case Entity::FaceHoles:
      return i >= 1 && !word.starts_with('-');
    case Entity::Prism:
      return i >= 1 && i + 1 < count;
    case Entity::Sphere:
    case Entity::Ring:
    case Entity::Torus:
      return i == 1;
    case Entity::Cyl:
    case Entity::Cone:
      return i == 1 || i == 3;
    default:
      return false;
  }
}

bool naming_rule(RuleId r) {
  switch (r) {
    case RuleId::UndefinedVertex:
    case RuleId::UndefinedColor:
    case RuleId::UndefinedMaterial:
    case RuleId::SelfTemplate:
    case RuleId::UnusedDefinition:
    case RuleId::RedefinedBeforeUse:
    case RuleId::ReservedName:
    case RuleId::ParserTemporaryName:
      return true;
    default:
      return false;
  }
}

// The geometry rules, whose findings the model keeps at most Options::max_findings_per_rule of
// per file, and whose summaries this tier can keep current (some of them: countable_cap()).
bool capped_rule(RuleId r) {
  switch (r) {
    case RuleId::DegenerateFace:
    case RuleId::NonPlanarFace:
    case RuleId::FeatureCollapses:
    case RuleId::RepeatedVertex:
    case RuleId::CollinearFaceStart:
    case RuleId::InvalidHole:
    case RuleId::HoleSpliceCrosses:
    case RuleId::TransformOutOfRange:
      return true;
    default:
      return false;
  }
}

// The order the engine emits findings at one offset: the syntax layer's as a line is read, then
// what interpreting it finds (names as they are resolved, then the checks), the text rules last.
int category(RuleId r) {
  if (r == RuleId::TrailingWhitespace || r == RuleId::LineEndStyle) return 3;
  if (naming_rule(r)) return 1;
  return rule_info(r).family == RuleFamily::Syntax ? 0 : 2;
}

bool word_byte(char c) {
  return syntax::detail::kSeparator[static_cast<unsigned char>(c)] == syntax::detail::kWordByte;
}

// One logical line that is a single plain physical line.
struct Line {
  std::uint32_t begin = 0, next = 0;  // its first byte; the byte after its line end
  std::uint32_t number = 0;           // physical line
  std::optional<Entity> entity;       // nullopt: blank, comment or unknown keyword
  bool comment = false;
  bool usable = false;  // the model interprets it: a known entity without syntax errors
  bool clean = false;   // ... and the syntax layer reports nothing on it
  std::vector<std::string_view> words;
};

class Reader {
 public:
  explicit Reader(std::string_view text) : text_(text), scanner_(text) {}

  // The line that starts at `begin` (a logical line start) numbered `number`; nullopt when it
  // continues onto another physical line, ends with a CR, or there is no line there.
  std::optional<Line> at(std::uint32_t begin, std::uint32_t number) {
    if (begin >= text_.size()) return std::nullopt;
    scanner_.seek(begin, number);
    return read();
  }
  // The line after the last one read.
  std::optional<Line> next() { return read(); }

 private:
  std::optional<Line> read() {
    syntax::LogicalLine l;
    if (!scanner_.next(l)) return std::nullopt;
    if (l.first_line != l.last_line || !l.continuations.empty() ||
        l.line_end == syntax::LineEnd::Cr || l.line_end == syntax::LineEnd::CrLf)
      return std::nullopt;
    Line out;
    out.begin = l.begin;
    out.next = l.next;
    out.number = l.first_line;
    out.words.reserve(l.tokens.size());
    for (const syntax::Token& t : l.tokens) out.words.push_back(t.text(text_));
    if (!out.words.empty()) {
      out.comment = out.words[0].starts_with('#');
      if (!out.comment) out.entity = syntax::find_entity(out.words[0]);
    }
    findings_.clear();
    const syntax::SyntaxLine v = syntax::check_line(l, text_, &findings_);
    if (v.entity != out.entity) return std::nullopt;
    out.usable = v.usable();
    out.clean = out.usable && findings_.empty();
    return out;
  }

  std::string_view text_;
  syntax::Scanner scanner_;
  std::vector<Diagnostic> findings_;
};

// Where one name occurs, as the tier understands it.
enum class Role { Define, Use };
struct Mention {
  std::uint32_t begin, next, number;
  Role role;
};

// The first byte of the physical line containing `offset`, or nullopt when the line before
// continues onto it.
std::optional<std::uint32_t> line_start(std::string_view text, std::uint32_t offset) {
  const void* nl = offset == 0 ? nullptr : memrchr(text.data(), '\n', offset);
  const std::uint32_t begin =
      nl ? static_cast<std::uint32_t>(static_cast<const char*>(nl) - text.data()) + 1 : 0;
  if (begin >= 2 && text[begin - 2] == '\\') return std::nullopt;
  return begin;
}

bool word_at(std::string_view text, std::size_t at, std::string_view name) {
  return (at == 0 || !word_byte(text[at - 1])) &&
         (at + name.size() >= text.size() || !word_byte(text[at + name.size()]));
}

// What a line does with `name`: nullopt when it does something the tier does not follow (a
// select, a template, a colour or material of that name, a number that spells it).
std::optional<std::optional<Role>> role_of(const Line& l, std::string_view name) {
  // A line where the name is only part of a word means nothing to it.
  if (l.comment || l.words.empty() ||
      std::find(l.words.begin() + 1, l.words.end(), name) == l.words.end())
    return std::optional<Role>();
  if (!l.entity) return std::nullopt;
  // A line the syntax layer rejects is not interpreted, but a surface's names still count as
  // mentioned there (its own error says what is wrong, so they are not also unused or
  // redefined before use): not followed here. Other rejected lines mean nothing to a vertex.
  if (!l.usable)
    return is_surface(*l.entity) ? std::nullopt
                                 : std::optional<std::optional<Role>>(std::optional<Role>());
  if (*l.entity == Entity::Vertex) {
    if (l.words.size() == 3 && l.words[1] == name && l.words[2] == "=") return Role::Define;
    return std::nullopt;
  }
  if (!is_surface(*l.entity)) return std::nullopt;
  bool used = false;
  for (std::size_t i = 1; i < l.words.size(); ++i)
    if (l.words[i] == name) {
      if (!vertex_slot(*l.entity, i, l.words.size(), l.words[i])) return std::nullopt;
      used = true;
    }
  if (!used) return std::nullopt;
  return Role::Use;
}

// Equal but for the case of ASCII letters (names are compared as the reference does: bytes).
std::uint64_t name_hash(std::string_view name, bool fold) {
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  for (char c : name) {
    if (fold && c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
  }
  return h ^ (h >> 31);
}

bool same_folded(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  const auto fold = [](char c) {
    return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
  };
  for (std::size_t i = 0; i < a.size(); ++i)
    if (fold(a[i]) != fold(b[i])) return false;
  return true;
}

// The count in a summary finding (model::cap_summary_message), or nullopt for any other.
std::optional<std::uint64_t> summary_count(const Diagnostic& d) {
  if (d.message.find(" more ") == std::string::npos ||
      d.message.find(fmt::format(" more {} finding", rule_info(d.rule).code)) == std::string::npos)
    return std::nullopt;
  std::uint64_t n = 0;
  std::size_t i = 0;
  for (; i < d.message.size() &&
         (std::isdigit(static_cast<unsigned char>(d.message[i])) || d.message[i] == ',');
       ++i)
    if (d.message[i] != ',') n = n * 10 + static_cast<std::uint64_t>(d.message[i] - '0');
  if (i == 0) return std::nullopt;
  return n;
}

// The capped rules whose findings past the cap the tier can count: those only report_once makes.
bool countable_cap(RuleId r) {
  return r == RuleId::DegenerateFace || r == RuleId::NonPlanarFace ||
         r == RuleId::FeatureCollapses || r == RuleId::CollinearFaceStart;
}

// One text of the chain, with what maps its offsets to the full analysis's.
struct View {
  std::string_view text;
  const WordChain* chain;  // null: the full analysis's own text
  Reader reader;
  View(std::string_view t, const WordChain* c) : text(t), chain(c), reader(t) {}

  // The full analysis's offset of an offset of this text (the line start, inside a changed
  // line: enough for line numbers).
  std::uint32_t to_base(std::uint32_t o) const {
    if (!chain || chain->lines.empty()) return o;
    const auto& ls = chain->lines;
    auto it = std::upper_bound(
        ls.begin(), ls.end(), o,
        [](std::uint32_t x, const WordChain::Line& l) { return x < l.current_begin; });
    if (it == ls.begin()) return o;
    const WordChain::Line& l = *(it - 1);
    if (o < l.current_next) return l.base_begin;
    return static_cast<std::uint32_t>(o -
                                      (static_cast<std::int64_t>(l.current_next) - l.base_next));
  }
  // This text's offset of a line start of the full analysis's text outside the changed lines.
  std::uint32_t from_base(std::uint32_t b) const {
    if (!chain || chain->lines.empty()) return b;
    const auto& ls = chain->lines;
    auto it = std::upper_bound(
        ls.begin(), ls.end(), b,
        [](std::uint32_t x, const WordChain::Line& l) { return x < l.base_begin; });
    if (it == ls.begin()) return b;
    const WordChain::Line& l = *(it - 1);
    return static_cast<std::uint32_t>(b +
                                      (static_cast<std::int64_t>(l.current_next) - l.base_next));
  }
};

// The state of one word edit: from the previous snapshot (the full analysis or the last word
// edit) to the current text.
class WordEdit {
 public:
  WordEdit(const Snapshot& base, const Snapshot& previous, const AnalysisInput& input)
      : base_(base),
        previous_(previous),
        input_(input),
        m_(*base.model),
        base_text_(*base.text),
        prev_(*previous.text, previous.word_chain.get()),
        cur_(input.text, &chain_) {
    if (previous.word_chain) chain_ = *previous.word_chain;
  }

  // Finds the edited line from the record of the change since the previous snapshot; false if
  // it is not a change inside one line.
  bool find_edit();
  std::optional<AnalysisResult> run(const std::shared_ptr<const Snapshot>& base_ptr);

 private:
  // Physical line of an offset of the full analysis's text, from the model's line index.
  std::uint32_t base_line_of(std::uint32_t b) const {
    const auto& starts = m_.main_lines;
    auto it = std::upper_bound(
        starts.begin(), starts.end(), b,
        [](std::uint32_t o, const model::Model::LineStart& s) { return o < s.offset; });
    std::uint32_t from = 0, line = 0;
    if (it != starts.begin()) {
      from = (it - 1)->offset;
      line = (it - 1)->line;
    }
    return line + static_cast<std::uint32_t>(
                      std::count(base_text_.begin() + from, base_text_.begin() + b, '\n'));
  }
  std::uint32_t line_of(const View& v, std::uint32_t offset) const {
    return base_line_of(v.to_base(offset));
  }
  // Previous-text positions as current ones.
  std::uint32_t to_current(std::uint32_t o) const {
    return o <= edit_begin_ + first_diff_ ? o : static_cast<std::uint32_t>(o + delta_);
  }
  // Positions on the edited line follow its words (the line keeps its word count: the n-th word
  // of the previous line is the n-th of the current one), whatever the change record spans.
  Position to_current(const Position& p) const {
    if (p.offset < edit_begin_) return p;
    if (p.offset >= prev_next_)
      return {p.line, p.column, static_cast<std::uint32_t>(p.offset + delta_)};
    const std::uint32_t o = p.offset;
    std::uint32_t mapped = edit_begin_;
    const std::size_t n = old_words_.size();
    if (n == 0) {
      mapped = std::min<std::uint32_t>(o, cur_next_ - 1);
    } else if (o < old_words_[0].first) {
      // In the blanks before the first word: the line start stays the line start.
      const std::uint32_t before = old_words_[0].first - o;
      mapped = o == edit_begin_
                   ? edit_begin_
                   : new_words_[0].first - std::min(before, new_words_[0].first - edit_begin_);
    } else {
      std::size_t i = n - 1;
      while (i > 0 && old_words_[i].first > o) --i;
      const std::uint32_t old_end = old_words_[i].first + old_words_[i].second;
      const std::uint32_t new_end = new_words_[i].first + new_words_[i].second;
      if (o <= old_end) {
        mapped = new_words_[i].first + std::min(o - old_words_[i].first, new_words_[i].second);
      } else {
        const std::uint32_t limit = i + 1 < n ? new_words_[i + 1].first : cur_next_ - 1;
        mapped = std::min(new_end + (o - old_end), limit);
      }
    }
    return {p.line, mapped - edit_begin_, mapped};
  }
  Range to_current(const Range& r) const { return {to_current(r.start), to_current(r.end)}; }
  std::uint32_t to_previous(std::uint32_t line_begin) const {
    return line_begin < cur_next_ ? line_begin : static_cast<std::uint32_t>(line_begin - delta_);
  }

  bool known(std::string_view name) const;
  // The model's vertex symbol of `name`, or kNone.
  std::uint32_t vertex_symbol(std::string_view name) const;
  bool in_chain(std::string_view name) const {
    return std::find(chain_.names.begin(), chain_.names.end(), name) != chain_.names.end();
  }
  // How many times `name` occurs in the current text as a definition or a surface's vertex, when
  // the model can say (simple vertices, a name no edit of the chain touched, no undefined use).
  // Also where the first of them is (an offset of the full analysis's text: no use precedes the
  // first definition, or it would have been undefined).
  std::optional<std::pair<std::size_t, std::uint32_t>> expected_occurrences(
      std::string_view name) const;
  bool variant(std::string_view name) const;
  // The lines of `v` from `from` on that mention `name`; with `expected`, the search stops once
  // that many occurrences are found.
  bool mentions(View& v, std::string_view name, std::uint32_t from, std::vector<Mention>& out,
                std::optional<std::size_t> expected = {});
  bool definition_block(View& v, std::string_view name, std::uint32_t before,
                        std::vector<Mention>& lines);
  bool field_lines(View& v, const Line& definition, std::uint32_t before,
                   std::vector<Mention>& lines);
  bool current_vertex(View& v, std::uint32_t line_begin, std::string& name,
                      std::uint32_t& defined_at);
  // The surfaces after `from` that use the vertex version current just before `line_begin`
  // (none for the unnamed vertex), appended to `rechecks`. False: give up.
  bool value_users(std::uint32_t line_begin, std::uint32_t from,
                   std::vector<std::uint32_t>& rechecks);

  // An extract of a text: lines copied whole, each remembered with its place.
  struct Extract {
    std::string text;
    std::vector<Mention> lines;  // in extract order; `begin`/`next` are offsets of the text
    std::vector<std::uint32_t> starts;
    void add(std::string_view doc, const Mention& m) {
      starts.push_back(static_cast<std::uint32_t>(text.size()));
      text.append(doc.substr(m.begin, m.next - m.begin));
      if (text.empty() || text.back() != '\n') text.push_back('\n');
      lines.push_back(m);
    }
    // A surface that mentions nothing of the story of `name`, last: the model reports unused
    // definitions only in files with geometry (a library's are offered), so an extract of a file
    // with geometry must have some too. Its own findings are about another name and are dropped
    // with the rest that do not concern `name`; nothing maps back into it.
    void add_surface(std::string_view name) { text.append("sph ").append(name).append("_ 1\n"); }
  };
  std::vector<Diagnostic> lint_extract(const Extract& x) const;
  Position from_extract(const Extract& x, const Position& p) const;
  void map_from_extract(const Extract& x, Diagnostic& d) const;
  bool recheck(View& v, std::uint32_t line_begin, std::vector<Diagnostic>& out);

  const Snapshot& base_;
  const Snapshot& previous_;
  const AnalysisInput& input_;
  const model::Model& m_;
  std::string_view base_text_;
  WordChain chain_;  // the current text's (previous chain plus this edit)
  View prev_, cur_;
  const WordIndex* index_ = nullptr;
  std::uint32_t edit_begin_ = 0, prev_next_ = 0, cur_next_ = 0, edit_line_ = 0;
  std::uint32_t first_diff_ = 0;  // bytes the two versions of the line have in common first
  // The edited line's words before and after: (offset, length) in the previous and current text.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> old_words_, new_words_;
  std::int64_t delta_ = 0;
  std::size_t backward_bytes_ = 0;
};

bool WordEdit::find_edit() {
  const std::optional<TextChange>& changed = input_.changed;
  const std::string_view before = prev_.text, text = cur_.text;
  const auto growth =
      static_cast<std::int64_t>(text.size()) - static_cast<std::int64_t>(before.size());
  if (!changed || changed->growth != growth || changed->begin > changed->end ||
      changed->end > text.size() ||
      static_cast<std::int64_t>(changed->end) - growth < changed->begin)
    return false;
  const auto removed_end = static_cast<std::uint32_t>(changed->end - growth);
  if (removed_end > before.size()) return false;
  const std::string_view inserted = text.substr(changed->begin, changed->end - changed->begin);
  const std::string_view removed = before.substr(changed->begin, removed_end - changed->begin);
  if (inserted.find_first_of("\r\n") != std::string_view::npos ||
      removed.find_first_of("\r\n") != std::string_view::npos)
    return false;
  const std::optional<std::uint32_t> begin = line_start(text, changed->begin);
  if (!begin) return false;
  edit_begin_ = *begin;
  const void* bn = memchr(before.data() + edit_begin_, '\n', before.size() - edit_begin_);
  const void* cn = memchr(text.data() + edit_begin_, '\n', text.size() - edit_begin_);
  if (!bn || !cn) return false;  // the last line without a line end
  prev_next_ = static_cast<std::uint32_t>(static_cast<const char*>(bn) - before.data()) + 1;
  cur_next_ = static_cast<std::uint32_t>(static_cast<const char*>(cn) - text.data()) + 1;
  delta_ = static_cast<std::int64_t>(cur_next_) - static_cast<std::int64_t>(prev_next_);
  if (delta_ != growth) return false;
  const std::string_view a = before.substr(edit_begin_, prev_next_ - edit_begin_);
  const std::string_view b = text.substr(edit_begin_, cur_next_ - edit_begin_);
  if (a.find('\r') != std::string_view::npos || b.find('\r') != std::string_view::npos)
    return false;
  if (a.ends_with("\\\n") || b.ends_with("\\\n")) return false;
  std::size_t common = 0;
  while (common < a.size() && common < b.size() && a[common] == b[common]) ++common;
  first_diff_ = static_cast<std::uint32_t>(common);
  edit_line_ = line_of(prev_, edit_begin_);
  // The chain of the current text: this line changed too, and the lines after it moved.
  auto& ls = chain_.lines;
  auto it = std::lower_bound(
      ls.begin(), ls.end(), edit_begin_,
      [](const WordChain::Line& l, std::uint32_t x) { return l.current_begin < x; });
  if (it != ls.end() && it->current_begin == edit_begin_) {
    it->current_next = cur_next_;
  } else {
    if (ls.size() >= kMaxChain) return false;
    const std::uint32_t base_begin = prev_.to_base(edit_begin_);
    const std::uint32_t base_next = prev_.to_base(prev_next_);
    it = ls.insert(it, {edit_begin_, cur_next_, base_begin, base_next});
  }
  for (++it; it != ls.end(); ++it) {
    it->current_begin = static_cast<std::uint32_t>(it->current_begin + delta_);
    it->current_next = static_cast<std::uint32_t>(it->current_next + delta_);
  }
  return true;
}

bool WordEdit::known(std::string_view name) const {
  for (int k = 0; k < model::kNameKinds; ++k)
    if (m_.find_symbol(static_cast<model::NameKind>(k), name) != model::kNone) return true;
  return in_chain(name);
}

// Whether a name that differs only in case exists (an undefined-name finding would suggest it),
// among the model's symbols and the names the chain's edits wrote.
bool WordEdit::variant(std::string_view name) const {
  const std::uint64_t f = name_hash(name, true), e = name_hash(name, false);
  const auto& all = index_->folded;
  for (auto it = std::lower_bound(all.begin(), all.end(), std::make_pair(f, std::uint64_t{0}));
       it != all.end() && it->first == f; ++it)
    if (it->second != e) return true;
  for (const std::string& c : chain_.names)
    if (c != name && same_folded(c, name)) return true;
  return false;
}

bool WordEdit::mentions(View& v, std::string_view name, std::uint32_t from,
                        std::vector<Mention>& out, std::optional<std::size_t> expected) {
  const std::string_view text = v.text;
  std::uint32_t last_line = UINT32_MAX;
  std::size_t found = 0;
  for (const char* at = text.data() + from; at < text.data() + text.size();) {
    if (expected && found >= *expected) break;
    const void* hit = memmem(at, text.data() + text.size() - at, name.data(), name.size());
    if (!hit) break;
    const auto offset = static_cast<std::uint32_t>(static_cast<const char*>(hit) - text.data());
    at = static_cast<const char*>(hit) + 1;
    if (!word_at(text, offset, name)) continue;
    const std::optional<std::uint32_t> begin = line_start(text, offset);
    if (!begin) return false;
    if (*begin == last_line) continue;
    last_line = *begin;
    const std::optional<Line> l = v.reader.at(*begin, line_of(v, *begin));
    if (!l) return false;
    const auto role = role_of(*l, name);
    if (!role) return false;
    if (!*role) continue;
    if (out.size() >= kMaxMentions) return false;
    out.push_back({l->begin, l->next, l->number, **role});
    found += static_cast<std::size_t>(std::count(l->words.begin() + 1, l->words.end(), name));
  }
  return true;
}

std::uint32_t WordEdit::vertex_symbol(std::string_view name) const {
  return m_.find_symbol(model::NameKind::Vertex, name);
}

std::optional<std::pair<std::size_t, std::uint32_t>> WordEdit::expected_occurrences(
    std::string_view name) const {
  if (!index_->simple_vertices || in_chain(name)) return std::nullopt;
  const std::uint32_t s = vertex_symbol(name);
  if (s == model::kNone) return std::nullopt;
  std::size_t n = 0;
  std::uint32_t first = UINT32_MAX;
  for (std::uint32_t v = m_.symbols[s].latest; v != model::kNone; v = m_.versions[v].previous) {
    const model::Version& ver = m_.versions[v];
    if (ver.unknown || !ver.defined.valid() || ver.defined.file != 0) return std::nullopt;
    n += 1 + ver.uses;
    first = std::min(first, ver.defined.offset);
  }
  const std::optional<std::uint32_t> line = line_start(base_text_, first);
  if (!line) return std::nullopt;
  return std::make_pair(n, *line);
}

bool WordEdit::definition_block(View& v, std::string_view name, std::uint32_t before,
                                std::vector<Mention>& lines) {
  const std::string_view text = v.text;
  if (index_->simple_vertices) {
    // The last definition before the use: one of the model's versions on a line no edit
    // changed, or a changed line that defines the name now.
    std::optional<std::uint32_t> best;
    const auto changed = [&](std::uint32_t base_begin) {
      if (!v.chain) return false;
      const auto& ls = v.chain->lines;
      auto it = std::lower_bound(
          ls.begin(), ls.end(), base_begin,
          [](const WordChain::Line& l, std::uint32_t x) { return l.base_begin < x; });
      return it != ls.end() && it->base_begin == base_begin;
    };
    if (const std::uint32_t s = vertex_symbol(name); s != model::kNone)
      for (std::uint32_t k = m_.symbols[s].latest; k != model::kNone; k = m_.versions[k].previous) {
        const model::Version& ver = m_.versions[k];
        if (ver.unknown || !ver.defined.valid() || ver.defined.file != 0) continue;
        const std::optional<std::uint32_t> b = line_start(base_text_, ver.defined.offset);
        if (!b) return false;
        if (changed(*b)) continue;
        const std::uint32_t at = v.from_base(*b);
        if (at < before && (!best || at > *best)) best = at;
      }
    if (v.chain)
      for (const WordChain::Line& cl : v.chain->lines) {
        if (cl.current_begin >= before) break;
        const std::string_view lt =
            text.substr(cl.current_begin, cl.current_next - cl.current_begin);
        if (lt.find(name) == std::string_view::npos) continue;
        const std::optional<Line> l = v.reader.at(cl.current_begin, line_of(v, cl.current_begin));
        if (!l) return false;
        const auto role = role_of(*l, name);
        if (!role) return false;
        if (*role && **role == Role::Define && (!best || cl.current_begin > *best))
          best = cl.current_begin;
      }
    if (!best) return true;  // undefined here
    const std::optional<Line> l = v.reader.at(*best, line_of(v, *best));
    if (!l) return false;
    const auto role = role_of(*l, name);
    if (!role || !*role || **role != Role::Define) return false;
    return field_lines(v, *l, before, lines);
  }
  std::uint32_t end = before;
  while (end > 0) {
    // The last occurrence of `name` as a word before `end`.
    std::uint32_t found = UINT32_MAX;
    std::uint32_t scan = end;
    while (scan >= name.size()) {
      const void* hit = memrchr(text.data(), name.back(), scan);
      if (!hit) break;
      const auto last = static_cast<std::uint32_t>(static_cast<const char*>(hit) - text.data());
      backward_bytes_ += scan - last;
      if (backward_bytes_ > kMaxBackwardBytes) return false;
      scan = last;
      if (last + 1 < name.size()) break;
      const std::uint32_t at = last + 1 - static_cast<std::uint32_t>(name.size());
      if (text.compare(at, name.size(), name) == 0 && word_at(text, at, name)) {
        found = at;
        break;
      }
    }
    if (found == UINT32_MAX) return true;  // undefined here
    const std::optional<std::uint32_t> begin = line_start(text, found);
    if (!begin) return false;
    const std::optional<Line> l = v.reader.at(*begin, line_of(v, *begin));
    if (!l) return false;
    const auto role = role_of(*l, name);
    if (!role) return false;
    end = *begin;
    if (!*role || **role == Role::Use) continue;
    return field_lines(v, *l, before, lines);
  }
  return true;
}

// A vertex definition and the field lines that set the vertex before `before`.
bool WordEdit::field_lines(View& v, const Line& definition, std::uint32_t before,
                           std::vector<Mention>& lines) {
  lines.push_back({definition.begin, definition.next, definition.number, Role::Define});
  std::optional<Line> f = v.reader.at(definition.next, definition.number + 1);
  for (std::size_t n = 0; f && f->begin < before; ++n, f = v.reader.next()) {
    if (n >= kMaxBlockLines) return false;
    if (!f->entity || !f->usable) continue;
    if (*f->entity == Entity::Vertex) return true;
    if (*f->entity == Entity::Include || *f->entity == Entity::Ies) return false;
    if (*f->entity == Entity::Point || *f->entity == Entity::Normal)
      lines.push_back({f->begin, f->next, f->number, Role::Define});
  }
  // Stopped by a line the reader cannot follow (continued, CR) before the use: give up.
  return f.has_value();
}

// The vertex that a `p`/`n` line at `line_begin` sets: "" for the unnamed one. False: give up.
bool WordEdit::current_vertex(View& v, std::uint32_t line_begin, std::string& name,
                              std::uint32_t& defined_at) {
  std::uint32_t at = line_begin;
  for (std::size_t n = 0; n < kMaxBlockLines; ++n) {
    if (at == 0) {
      name.clear();
      return true;
    }
    const std::optional<std::uint32_t> begin = line_start(v.text, at - 1);
    if (!begin) return false;
    const std::optional<Line> l = v.reader.at(*begin, line_of(v, *begin));
    if (!l) return false;
    at = *begin;
    if (!l->entity || !l->usable) continue;
    if (*l->entity == Entity::Include || *l->entity == Entity::Ies) return false;
    if (*l->entity != Entity::Vertex) continue;
    if (l->words.size() == 1) {
      name.clear();
      return true;
    }
    if (l->words.size() != 3 || l->words[2] != "=") return false;
    name = std::string(l->words[1]);
    defined_at = l->begin;
    return true;
  }
  return false;
}

std::vector<Diagnostic> WordEdit::lint_extract(const Extract& x) const {
  model::MemoryFileSource none;
  lint::LintOptions options;
  options.config = base_.config.get();
  options.command_line = input_.client_settings;
  options.main_key = "mgf-extract:";
  lint::LintResult r = lint::lint_text(base_.main_path, x.text, none, options);
  if (r.files.empty()) return {};
  return std::move(r.files[0].diagnostics);
}

Position WordEdit::from_extract(const Extract& x, const Position& p) const {
  auto it = std::upper_bound(x.starts.begin(), x.starts.end(), p.offset);
  const std::size_t i =
      it == x.starts.begin() ? 0 : static_cast<std::size_t>(it - x.starts.begin()) - 1;
  const Mention& m = x.lines[i];
  return {m.number, p.column, m.begin + (p.offset - x.starts[i])};
}

void WordEdit::map_from_extract(const Extract& x, Diagnostic& d) const {
  d.range = {from_extract(x, d.range.start), from_extract(x, d.range.end)};
  for (TextEdit& e : d.fix)
    e.range = {from_extract(x, e.range.start), from_extract(x, e.range.end)};
  for (RelatedLocation& r : d.related)
    if (r.file.empty() || r.file == base_.main_path)
      r.range = {from_extract(x, r.range.start), from_extract(x, r.range.end)};
}

// The findings of the surface on the line at `line_begin` of `v` other than those about names, as
// the engine reports them with the vertices and transforms in force there.
bool WordEdit::recheck(View& v, std::uint32_t line_begin, std::vector<Diagnostic>& out) {
  const std::optional<Line> l = v.reader.at(line_begin, line_of(v, line_begin));
  if (!l || !l->entity || !is_surface(*l->entity)) return false;
  Extract x;
  std::vector<std::string_view> seen;
  for (std::size_t i = 1; i < l->words.size(); ++i) {
    const std::string_view w = l->words[i];
    if (!vertex_slot(*l->entity, i, l->words.size(), w)) continue;
    if (std::find(seen.begin(), seen.end(), w) != seen.end()) continue;
    seen.push_back(w);
    std::vector<Mention> lines;
    if (!definition_block(v, w, l->begin, lines)) return false;
    for (const Mention& m : lines) x.add(v.text, m);
  }
  const std::uint32_t base_begin = v.to_base(l->begin);
  for (const WordIndex::Block& b : index_->transforms) {
    if (b.line_begin >= base_begin) break;
    if (b.closed != UINT32_MAX && b.closed < base_begin) continue;
    const std::uint32_t at = v.from_base(b.line_begin);
    const void* nl = memchr(v.text.data() + at, '\n', v.text.size() - at);
    if (!nl) return false;
    const auto next = static_cast<std::uint32_t>(static_cast<const char*>(nl) - v.text.data()) + 1;
    x.add(v.text, {at, next, line_of(v, at), Role::Use});
  }
  x.add(v.text, {l->begin, l->next, l->number, Role::Use});
  const std::uint32_t last = x.starts.back();
  for (Diagnostic& d : lint_extract(x)) {
    if (d.rule == RuleId::TransformOutOfRange) return false;
    if (d.range.start.offset < last || naming_rule(d.rule)) continue;
    map_from_extract(x, d);
    out.push_back(std::move(d));
  }
  return true;
}

bool WordEdit::value_users(std::uint32_t line_begin, std::uint32_t from,
                           std::vector<std::uint32_t>& rechecks) {
  std::string vertex;
  std::uint32_t defined_at = 0;
  if (!current_vertex(cur_, line_begin, vertex, defined_at)) return false;
  if (vertex.empty() || !known(vertex)) return true;
  // When the model says how often the version is used, the search ends at its last use.
  std::optional<std::size_t> expected;
  if (index_->simple_vertices && !in_chain(vertex))
    if (const std::uint32_t s = vertex_symbol(vertex); s != model::kNone)
      for (std::uint32_t k = m_.symbols[s].latest; k != model::kNone; k = m_.versions[k].previous) {
        const model::Version& ver = m_.versions[k];
        if (ver.defined.valid() && ver.defined.file == 0 &&
            line_start(base_text_, ver.defined.offset) == cur_.to_base(defined_at))
          expected = 1 + ver.uses;
      }
  std::vector<Mention> uses;
  if (!mentions(cur_, vertex, defined_at, uses, expected)) return false;
  for (const Mention& u : uses) {
    if (u.begin < from) {
      if (u.role == Role::Define && u.begin != defined_at) return false;
      continue;
    }
    if (u.role == Role::Define) break;
    rechecks.push_back(u.begin);
  }
  return true;
}

std::optional<AnalysisResult> WordEdit::run(const std::shared_ptr<const Snapshot>& base_ptr) {
  index_ = base_.word_index.get();
  // The edited line, before and after: the same entity, the same number of words, and nothing
  // the syntax layer objects to.
  const std::optional<Line> before = prev_.reader.at(edit_begin_, edit_line_);
  const std::optional<Line> after = cur_.reader.at(edit_begin_, edit_line_);
  if (!before || !after || !before->entity || !after->entity || *before->entity != *after->entity ||
      before->words.size() != after->words.size())
    return std::nullopt;
  const Entity entity = *after->entity;
  for (const std::string_view w : before->words)
    old_words_.emplace_back(static_cast<std::uint32_t>(w.data() - prev_.text.data()),
                            static_cast<std::uint32_t>(w.size()));
  for (const std::string_view w : after->words)
    new_words_.emplace_back(static_cast<std::uint32_t>(w.data() - cur_.text.data()),
                            static_cast<std::uint32_t>(w.size()));
  std::vector<std::string> names;       // vertex names whose story changes
  std::vector<std::uint32_t> rechecks;  // surfaces (current line begins) checked again
  const auto add_name = [&](std::string_view n) {
    if (std::find(names.begin(), names.end(), n) == names.end()) names.emplace_back(n);
  };
  // A `v` line that the syntax layer objects to before or after: the model does not interpret
  // it, so the field lines after it set the vertex current before it instead of its own.
  std::vector<Diagnostic> own;  // the edited line's findings, when computed whole
  bool own_computed = false;
  std::vector<Mention> moved;  // field lines that change vertex
  bool moved_flag = false;     // whether those field lines follow a surface now
  if (entity == Entity::Vertex && !(before->clean && after->clean)) {
    for (const Line* l : {&*before, &*after}) {
      if (!l->usable) continue;
      if (!l->clean || l->words.size() != 3 || l->words[2] != "=") return std::nullopt;
      add_name(l->words[1]);
    }
    if (before->usable != after->usable) {
      if (!value_users(edit_begin_, edit_begin_, rechecks)) return std::nullopt;
      // The field lines up to the next vertex or surface, and the surface flag they see.
      std::optional<Line> f = cur_.reader.at(after->next, after->number + 1);
      for (std::size_t n = 0; f; ++n, f = cur_.reader.next()) {
        if (n >= kMaxBlockLines) return std::nullopt;
        if (!f->entity || !f->usable) continue;
        if (*f->entity == Entity::Include || *f->entity == Entity::Ies) return std::nullopt;
        if (*f->entity == Entity::Vertex || is_surface(*f->entity)) break;
        if (*f->entity == Entity::Point || *f->entity == Entity::Normal)
          moved.push_back({f->begin, f->next, f->number, Role::Define});
      }
      if (!f && !moved.empty() && moved.back().next < cur_.text.size()) return std::nullopt;
      std::uint32_t at = edit_begin_;
      for (std::size_t n = 0;; ++n) {
        if (n >= kMaxBlockLines) return std::nullopt;
        if (at == 0) break;
        const std::optional<std::uint32_t> b = line_start(cur_.text, at - 1);
        if (!b) return std::nullopt;
        const std::optional<Line> l = cur_.reader.at(*b, line_of(cur_, *b));
        if (!l) return std::nullopt;
        at = *b;
        if (!l->entity || !l->usable) continue;
        if (*l->entity == Entity::Include || *l->entity == Entity::Ies) return std::nullopt;
        if (*l->entity == Entity::Vertex) break;
        if (is_surface(*l->entity)) {
          moved_flag = true;
          break;
        }
      }
    }
    // The line's own findings (syntax, trailing blanks) from the line alone.
    Extract x;
    x.add(cur_.text, {after->begin, after->next, after->number, Role::Use});
    for (Diagnostic& d : lint_extract(x))
      if (!naming_rule(d.rule)) {
        map_from_extract(x, d);
        own.push_back(std::move(d));
      }
    own_computed = true;
  } else if (entity == Entity::Object) {
    // An object renamed: names of objects appear only in findings about open or overlapping
    // blocks; without any, the edit changes only the line's own findings.
    if (!before->clean || !after->clean || before->words.size() != 2) return std::nullopt;
    for (const Diagnostic& d : previous_.findings[0].diagnostics)
      if (d.rule == RuleId::UnclosedContext || d.rule == RuleId::OverlappingContexts ||
          d.rule == RuleId::UnmatchedClose)
        return std::nullopt;
    Extract x;
    x.add(cur_.text, {after->begin, after->next, after->number, Role::Use});
    for (Diagnostic& d : lint_extract(x))
      if (!naming_rule(d.rule) && d.rule != RuleId::UnclosedContext) {
        map_from_extract(x, d);
        own.push_back(std::move(d));
      }
    own_computed = true;
  } else if (!before->clean || !after->clean) {
    return std::nullopt;
  } else if (entity == Entity::Point || entity == Entity::Normal) {
    if (!value_users(edit_begin_, cur_next_, rechecks)) return std::nullopt;
  } else if (entity == Entity::Vertex) {
    if (after->words.size() != 3 || after->words[2] != "=" || before->words[2] != "=")
      return std::nullopt;
    add_name(before->words[1]);
    add_name(after->words[1]);
  } else if (is_surface(entity)) {
    for (std::size_t i = 1; i < after->words.size(); ++i) {
      if (before->words[i] == after->words[i]) continue;
      const bool a = vertex_slot(entity, i, before->words.size(), before->words[i]);
      const bool b = vertex_slot(entity, i, after->words.size(), after->words[i]);
      if (a != b) return std::nullopt;
      if (a) {
        add_name(before->words[i]);
        add_name(after->words[i]);
      }
    }
    rechecks.push_back(edit_begin_);
  } else {
    return std::nullopt;
  }

  // The story of every name involved, told by the engine from the lines that mention it.
  std::vector<Diagnostic> added;
  for (const std::string& n : names) {
    // A name that is also a colour or material, or that has a case variant ("did you mean" in any
    // undefined-name finding can name it, or stop naming it): its findings reach beyond its story.
    if (m_.find_symbol(model::NameKind::Color, n) != model::kNone ||
        m_.find_symbol(model::NameKind::Material, n) != model::kNone || variant(n))
      return std::nullopt;
    std::vector<Mention> lines;
    // A surface the syntax layer rejected still mentions its names (MGF205 and MGF206 look at
    // that), and the model keeps no symbol or count of such mentions: in a file with one, every
    // line with the name is read, and mentions() refuses a rejected surface.
    if (m_.stats.rejected_surfaces > 0) {
      if (!mentions(cur_, n, 0, lines)) return std::nullopt;
    } else if (known(n)) {
      std::optional<std::size_t> expected;
      std::uint32_t from = 0;
      if (const auto known_count = expected_occurrences(n)) {
        // This edit moved occurrences of the name onto or off its line.
        const auto on = [&](const Line& l) {
          return l.usable
                     ? static_cast<std::int64_t>(std::count(l.words.begin() + 1, l.words.end(), n))
                     : 0;
        };
        const std::int64_t e =
            static_cast<std::int64_t>(known_count->first) - on(*before) + on(*after);
        if (e < 0) return std::nullopt;
        expected = static_cast<std::size_t>(e);
        from = cur_.from_base(known_count->second);
        if (on(*after) > 0) from = std::min(from, edit_begin_);
      }
      if (!mentions(cur_, n, from, lines, expected)) return std::nullopt;
    } else if (const auto role = role_of(*after, n)) {
      // A name no other line has: its story is this line.
      if (*role) lines.push_back({after->begin, after->next, after->number, **role});
    } else {
      return std::nullopt;
    }
    if (lines.empty()) continue;
    Extract x;
    for (const Mention& l : lines) {
      x.add(cur_.text, l);
      // A binding that changes changes what the surfaces after the edit see.
      if (entity == Entity::Vertex && l.role == Role::Use && l.begin >= cur_next_)
        rechecks.push_back(l.begin);
    }
    if (m_.files[m_.main_file].has_geometry) x.add_surface(n);
    for (Diagnostic& d : lint_extract(x)) {
      if (!naming_rule(d.rule)) continue;
      const std::uint32_t s = d.range.start.offset, e = d.range.end.offset;
      if (e < s || e > x.text.size() || std::string_view(x.text).substr(s, e - s) != n) continue;
      map_from_extract(x, d);
      added.push_back(std::move(d));
    }
  }
  std::sort(rechecks.begin(), rechecks.end());
  rechecks.erase(std::unique(rechecks.begin(), rechecks.end()), rechecks.end());
  if (rechecks.size() > kMaxRechecks) return std::nullopt;

  // Rules past their per-file cap: the model lists the first `cap` findings in reading order and
  // puts one summary at the first it leaves out, counting the rest.
  const std::vector<Diagnostic>& was = previous_.findings[0].diagnostics;
  const std::uint32_t cap = base_.model_options.max_findings_per_rule;
  struct Cap {
    RuleId rule;
    std::size_t summary;        // index in `was`
    std::uint64_t more;         // what the summary counts, before this edit
    std::int64_t before = 0;    // change in the findings before the summary's line
    std::int64_t total = 0;     // change in all of them
    bool summary_line = false;  // the summary's own line was checked again
  };
  std::vector<Cap> caps;
  for (std::size_t i = 0; i < was.size(); ++i)
    if (capped_rule(was[i].rule))
      if (const std::optional<std::uint64_t> n = summary_count(was[i])) {
        if (!countable_cap(was[i].rule) || cap == 0) return std::nullopt;
        caps.push_back({was[i].rule, i, *n});
      }
  const auto cap_of = [&](RuleId r) -> Cap* {
    for (Cap& c : caps)
      if (c.rule == r) return &c;
    return nullptr;
  };
  const auto count_rule = [](const std::vector<Diagnostic>& ds, RuleId r) {
    return static_cast<std::int64_t>(
        std::count_if(ds.begin(), ds.end(), [&](const Diagnostic& d) { return d.rule == r; }));
  };

  // Previous-text line extents of the lines whose other findings are replaced, and each such
  // line's findings now (current line begin -> findings, before the capped ones are set aside).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> replaced;
  std::vector<std::pair<std::uint32_t, std::vector<Diagnostic>>> checked;
  for (std::uint32_t r : rechecks) {
    std::vector<Diagnostic> found;
    if (!recheck(cur_, r, found)) return std::nullopt;
    if (!caps.empty()) checked.emplace_back(r, found);
    const std::uint32_t p = to_previous(r);
    const void* nl = memchr(prev_.text.data() + p, '\n', prev_.text.size() - p);
    const std::uint32_t next =
        nl ? static_cast<std::uint32_t>(static_cast<const char*>(nl) - prev_.text.data()) + 1
           : static_cast<std::uint32_t>(prev_.text.size());
    replaced.emplace_back(p, next);
    std::optional<std::vector<Diagnostic>> old;  // the line's findings before, when needed
    for (Cap& c : caps) {
      const std::uint32_t s = was[c.summary].range.start.offset;
      if (next > s) {
        // At or after the first left out: only counted.
        if (!old) {
          old.emplace();
          if (!recheck(prev_, p, *old)) return std::nullopt;
        }
        c.total += count_rule(found, c.rule) - count_rule(*old, c.rule);
        if (p <= s) c.summary_line = true;
        std::erase_if(found, [&](const Diagnostic& d) { return d.rule == c.rule; });
      } else {
        // (Findings are in source order: only those on the line are looked at.)
        const auto first = std::lower_bound(
            was.begin(), was.end(), p,
            [](const Diagnostic& d, std::uint32_t o) { return d.range.start.offset < o; });
        std::int64_t listed = 0;
        for (auto it = first; it != was.end() && it->range.start.offset < next; ++it)
          listed += it->rule == c.rule;
        c.before += count_rule(found, c.rule) - listed;
        c.total += count_rule(found, c.rule) - listed;
      }
    }
    for (Diagnostic& d : found) added.push_back(std::move(d));
  }
  // Where each summary goes now. Fewer findings before it: the first ones it left out are listed
  // now, and it moves on to the next (found by checking the surfaces after it); more: the last
  // listed ones are left out, and it moves back to the first of them (below, once sorted).
  struct Summary {
    std::optional<Range> at;  // current positions; nullopt: decided after sorting
    std::uint64_t more;
  };
  std::vector<Summary> summaries;
  for (Cap& c : caps) {
    const std::int64_t total =
        static_cast<std::int64_t>(cap) + static_cast<std::int64_t>(c.more) + c.total;
    if (total <= static_cast<std::int64_t>(cap)) return std::nullopt;
    Summary sum{std::nullopt, static_cast<std::uint64_t>(total - cap)};
    const std::int64_t listed_before = static_cast<std::int64_t>(cap) + c.before;
    if (listed_before == static_cast<std::int64_t>(cap) && !c.summary_line) {
      sum.at = to_current(was[c.summary].range);
    } else if (listed_before <= static_cast<std::int64_t>(cap)) {
      // The surfaces from the summary's line on, in the current text, until enough findings.
      std::size_t need = static_cast<std::size_t>(cap - listed_before) + 1;
      const std::optional<std::uint32_t> sl =
          line_start(prev_.text, was[c.summary].range.start.offset);
      if (!sl) return std::nullopt;
      const std::uint32_t from = *sl == edit_begin_ ? *sl : to_current(*sl);
      std::optional<Line> l = cur_.reader.at(from, line_of(cur_, from));
      std::vector<std::uint32_t> surfaces;
      for (std::size_t n = 0; l && surfaces.size() < kMaxRechecks; ++n, l = cur_.reader.next()) {
        if (n >= 64 * kMaxBlockLines) return std::nullopt;
        if (l->entity && l->usable && is_surface(*l->entity)) surfaces.push_back(l->begin);
        if (surfaces.size() >= 4 * need + 64) break;
      }
      bool placed = false;
      for (std::uint32_t sb : surfaces) {
        std::vector<Diagnostic> found;
        const auto hit = std::find_if(checked.begin(), checked.end(),
                                      [&](const auto& e) { return e.first == sb; });
        if (hit != checked.end())
          found = hit->second;
        else if (!recheck(cur_, sb, found))
          return std::nullopt;
        for (Diagnostic& d : found) {
          if (d.rule != c.rule) continue;
          if (--need == 0) {
            sum.at = d.range;
            placed = true;
            break;
          }
          added.push_back(std::move(d));  // listed now
        }
        if (placed) break;
      }
      if (!placed) return std::nullopt;
    }
    summaries.push_back(sum);
  }
  const auto on_replaced = [&](std::uint32_t offset) {
    auto it =
        std::upper_bound(replaced.begin(), replaced.end(), offset,
                         [](std::uint32_t o, const std::pair<std::uint32_t, std::uint32_t>& r) {
                           return o < r.first;
                         });
    return it != replaced.begin() && offset < (it - 1)->second;
  };
  // The edited line's trailing blanks when it is not a surface (a surface's came with it), or
  // all its findings when they were computed whole.
  const bool surface = is_surface(entity);
  if (own_computed) {
    for (Diagnostic& d : own) added.push_back(std::move(d));
  } else if (!surface && base_.document_rules.on(RuleId::TrailingWhitespace)) {
    std::vector<Diagnostic> found;
    lint::check_text(cur_.text.substr(edit_begin_, cur_next_ - edit_begin_), lint::LineEnds::Any,
                     found);
    for (Diagnostic& d : found) {
      if (d.rule != RuleId::TrailingWhitespace) continue;
      const auto shift = [&](Range& r) {
        r.start.line += edit_line_;
        r.end.line += edit_line_;
        r.start.offset += edit_begin_;
        r.end.offset += edit_begin_;
      };
      shift(d.range);
      for (TextEdit& e : d.fix) shift(e.range);
      d.severity = base_.document_rules.level(d.rule);
      added.push_back(std::move(d));
    }
  }

  // Field lines that follow a surface now, or no longer: "p after a surface" appears or goes.
  const bool warned_before = !before->usable && moved_flag,
             warned_now = !after->usable && moved_flag;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> unwarned;  // previous-text line extents
  if (warned_before != warned_now)
    for (const Mention& f : moved) {
      const std::uint32_t p = to_previous(f.begin);
      unwarned.emplace_back(p, p + (f.next - f.begin));
      if (!warned_now) continue;
      Extract x;
      x.add("f a b c\n", {0, 8, 0, Role::Use});
      x.add(cur_.text, f);
      for (Diagnostic& d : lint_extract(x))
        if (d.rule == RuleId::PointAfterGeometry && d.range.start.offset >= x.starts.back()) {
          map_from_extract(x, d);
          added.push_back(std::move(d));
        }
    }
  const auto on_unwarned = [&](std::uint32_t offset) {
    for (const auto& [b, e] : unwarned)
      if (offset >= b && offset < e) return true;
    return false;
  };

  struct Entry {
    std::uint32_t offset;
    int category;
    std::size_t order;
    Diagnostic d;
  };
  std::vector<Entry> out;
  out.reserve(was.size() + added.size());
  for (std::size_t i = 0; i < was.size(); ++i) {
    const Diagnostic& d = was[i];
    const std::uint32_t s = d.range.start.offset;
    if (std::any_of(caps.begin(), caps.end(), [&](const Cap& c) { return c.summary == i; }))
      continue;  // placed again below
    if (naming_rule(d.rule) && d.rule != RuleId::UndefinedColor &&
        d.rule != RuleId::UndefinedMaterial) {
      const std::uint32_t e = d.range.end.offset;
      if (e >= s && e <= prev_.text.size()) {
        const std::string_view word = prev_.text.substr(s, e - s);
        if (std::find(names.begin(), names.end(), word) != names.end()) continue;
      }
    } else if (on_replaced(s) ||
               (!surface && (own_computed || d.rule == RuleId::TrailingWhitespace) &&
                s >= edit_begin_ && s < prev_next_) ||
               (d.rule == RuleId::PointAfterGeometry && on_unwarned(s))) {
      continue;
    }
    Diagnostic k = d;
    k.range = to_current(k.range);
    for (TextEdit& e : k.fix) e.range = to_current(e.range);
    for (RelatedLocation& r : k.related)
      if (r.file.empty() || r.file == base_.main_path) r.range = to_current(r.range);
    out.push_back({k.range.start.offset, category(k.rule), i, std::move(k)});
  }
  for (std::size_t i = 0; i < added.size(); ++i)
    out.push_back({added[i].range.start.offset, category(added[i].rule), was.size() + i,
                   std::move(added[i])});
  std::sort(out.begin(), out.end(), [](const Entry& a, const Entry& b) {
    if (a.offset != b.offset) return a.offset < b.offset;
    if (a.category != b.category) return a.category < b.category;
    return a.order < b.order;
  });
  for (std::size_t k = 0; k < caps.size(); ++k) {
    const Cap& c = caps[k];
    Summary& sum = summaries[k];
    if (!sum.at) {
      // More findings before the summary than the cap: the last listed ones are left out.
      std::size_t seen = 0;
      for (auto it = out.begin(); it != out.end();) {
        if (it->d.rule != c.rule || ++seen <= cap) {
          ++it;
          continue;
        }
        if (!sum.at) sum.at = it->d.range;
        it = out.erase(it);
      }
      if (!sum.at) return std::nullopt;
    }
    Diagnostic d = was[c.summary];
    d.range = *sum.at;
    d.related.clear();
    d.fix.clear();
    d.message = model::cap_summary_message(c.rule, sum.more, cap);
    d.unlisted = sum.more - 1;
    Entry e{d.range.start.offset, category(d.rule), was.size() + added.size() + k, std::move(d)};
    out.insert(std::upper_bound(out.begin(), out.end(), e,
                                [](const Entry& a, const Entry& b) {
                                  if (a.offset != b.offset) return a.offset < b.offset;
                                  if (a.category != b.category) return a.category < b.category;
                                  return a.order < b.order;
                                }),
               std::move(e));
  }
  // No other geometry rule may come near its cap (the model would list only the first ones).
  if (cap != 0) {
    std::size_t counts[512] = {};
    for (const Entry& e : out)
      if (capped_rule(e.d.rule) && !cap_of(e.d.rule) &&
          ++counts[static_cast<std::size_t>(e.d.rule) % 512] + 1 >= cap)
        return std::nullopt;
  }
  // Nor may any other rule (every one has the model's cap, and trailing blanks have
  // lint::check_text's) be past its cap, before the edit or after it: which of its findings are
  // listed then depends on every other one in the file, and a finding the edit removes would let
  // the first one left out into the list. Past the cap, the summary makes the count one more
  // than the cap; a summary is also recognised by its message, for when suppressions hid some of
  // the listed findings.
  {
    const auto limit = [&](RuleId r) -> std::size_t {
      if (r == RuleId::TrailingWhitespace) return lint::kMaxTrailingFindings;
      return cap == 0 ? SIZE_MAX : cap;
    };
    std::size_t before_edit[512] = {}, after_edit[512] = {};
    for (const Diagnostic& d : was)
      if (!capped_rule(d.rule) &&
          (++before_edit[static_cast<std::size_t>(d.rule) % 512] > limit(d.rule) ||
           summary_count(d)))
        return std::nullopt;
    for (const Entry& e : out)
      if (!capped_rule(e.d.rule) &&
          ++after_edit[static_cast<std::size_t>(e.d.rule) % 512] > limit(e.d.rule))
        return std::nullopt;
  }

  AnalysisResult result;
  result.files.emplace_back();
  result.files[0].uri = std::string(input_.uri);
  result.files[0].diagnostics.reserve(out.size());
  for (Entry& e : out) result.files[0].diagnostics.push_back(std::move(e.d));

  for (const std::string& n : names)
    if (std::find(chain_.names.begin(), chain_.names.end(), n) == chain_.names.end())
      chain_.names.push_back(n);
  auto snapshot = std::make_shared<Snapshot>();
  snapshot->version = input_.version;
  snapshot->text = keep_text(input_);
  snapshot->files = base_.files;
  snapshot->model = base_.model;
  snapshot->path = base_.path;
  snapshot->config_path = base_.config_path;
  snapshot->config = base_.config;
  snapshot->model_options = base_.model_options;
  snapshot->document_file = base_.document_file;
  snapshot->includer = base_.includer;
  snapshot->main_path = base_.main_path;
  snapshot->main_text = base_.main_text;
  snapshot->open_uris = base_.open_uris;
  snapshot->word_base = base_ptr;
  snapshot->model_behind = true;
  snapshot->word_chain = std::make_shared<const WordChain>(std::move(chain_));
  snapshot->findings = result.files;
  snapshot->document_rules = base_.document_rules;
  snapshot->document_suppressions = base_.document_suppressions;
  snapshot->document_line_ends = base_.document_line_ends;
  snapshot->disk_inputs = base_.disk_inputs;
  result.snapshot = std::move(snapshot);
  return result;
}

// Whether a full analysis qualifies, and what the tier keeps of it.
std::shared_ptr<const WordIndex> index_of(const Snapshot& s) {
  auto index = std::make_shared<WordIndex>();
  const model::Model& m = *s.model;
  const std::string_view text = *s.text;
  index->usable = m.files.size() == 1 && m.main_file == 0 && s.document_file == 0 &&
                  s.includer.empty() && !m.stopped && m.rebindings.empty() && m.includes.empty() &&
                  m.ies_files.empty() && m.problems.empty() && !s.document_suppressions &&
                  s.document_line_ends == lint::LineEnds::Any && s.findings.size() == 1 &&
                  m.files[0].text.data() == text.data() && m.transforms.size() <= kMaxTransforms &&
                  s.model_options.record_references && (text.empty() || text.back() == '\n') &&
                  text.find('\r') == std::string_view::npos;
  if (index->usable)
    for (const Diagnostic& d : s.findings[0].diagnostics)
      if (d.rule == RuleId::TransformOutOfRange) index->usable = false;
  if (!index->usable) return index;
  for (const model::TransformRecord& t : m.transforms) {
    // An array's body is read again for each instance, which carries names from one instance
    // into the next (interpreter.cpp, close_reread()): not followed here.
    if (t.instances > 1) {
      index->usable = false;
      return index;
    }
    if (t.at.file != 0 || text.substr(t.at.offset, 2) != "xf") continue;
    const std::optional<std::uint32_t> begin = line_start(text, t.at.offset);
    const std::size_t end = text.find('\n', t.at.offset);
    // A transform line is copied into extracts whole: it must not continue onto the next line.
    if (!begin || end == std::string_view::npos || (end > 0 && text[end - 1] == '\\')) {
      index->usable = false;
      return index;
    }
    index->transforms.push_back({*begin, t.closed.valid() ? t.closed.offset : UINT32_MAX});
  }
  index->folded.reserve(m.symbols.size());
  model::advise_huge_pages(index->folded);  // 16 bytes a name: 14 MB for the 100 MB mesh
  for (const model::Symbol& sym : m.symbols)
    index->folded.emplace_back(name_hash(sym.name, true), name_hash(sym.name, false));
  std::sort(index->folded.begin(), index->folded.end());
  index->simple_vertices = true;
  for (const model::Reference& r : m.references)
    if (r.kind == model::NameKind::Vertex &&
        (r.role == model::Role::Select || r.role == model::Role::Template)) {
      index->simple_vertices = false;
      break;
    }
  return index;
}

}  // namespace

void prepare_word_edits(const Snapshot& full) {
  if (full.model && full.text && !full.reused() && !full.model_behind && !full.word_index)
    full.word_index = index_of(full);
}

std::optional<AnalysisResult> reanalyze_words(const std::shared_ptr<const Snapshot>& previous,
                                              const AnalysisInput& input) {
  if (!previous || !previous->model || !previous->text || previous->findings.empty())
    return std::nullopt;
  const std::shared_ptr<const Snapshot> base = previous->word_base ? previous->word_base : previous;
  if (base->reused() || base->model_behind || !base->config || !base->model || !base->text ||
      base->findings.empty() || input.text.size() >= (1u << 31))
    return std::nullopt;
  if (base->disk_inputs_changed()) return std::nullopt;
  if (!base->word_index) base->word_index = index_of(*base);
  if (!base->word_index->usable) return std::nullopt;
  WordEdit edit(*base, *previous, input);
  if (!edit.find_edit()) return std::nullopt;
  return edit.run(base);
}

}  // namespace mgf::lsp::analysis
