#include "server/analysis/word_edit.hpp"

#include <string.h>  // memmem, memrchr (GNU)

#include <algorithm>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/entities.hpp"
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
  bool usable = false;  // the analysis qualifies at all (see below)
  // The main file's `xf` blocks: the offset of the line that opens each and of its closing `xf`
  // (UINT32_MAX while open), in reading order.
  struct Block {
    std::uint32_t line_begin, closed;
  };
  std::vector<Block> transforms;
};

namespace {

using syntax::Entity;

constexpr std::size_t kMaxMentions = 4096;            // lines that mention one name
constexpr std::size_t kMaxRechecks = 1024;            // surfaces whose checks run again
constexpr std::size_t kMaxBlockLines = 256;           // lines read for one vertex's field lines
constexpr std::size_t kMaxBackwardBytes = 64u << 20;  // searched backwards for definitions
constexpr std::size_t kMaxTransforms = 4096;

bool is_surface(Entity e) {
  switch (e) {
    case Entity::Face:
    case Entity::FaceHoles:
    case Entity::Sphere:
    case Entity::Cyl:
    case Entity::Cone:
    case Entity::Prism:
    case Entity::Ring:
    case Entity::Torus:
      return true;
    default:
      return false;
  }
}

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

// The rules the model keeps at most Options::max_geometry_findings of per file.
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
  std::vector<std::string_view> words;
};

class Reader {
 public:
  explicit Reader(std::string_view text) : text_(text), scanner_(text) {}

  // The line that starts at `begin` (a logical line start) numbered `number`; nullopt when it
  // continues onto another physical line, ends with a CR, or there is no line there. With
  // `clean`, also nullopt when the syntax layer finds anything on it.
  std::optional<Line> at(std::uint32_t begin, std::uint32_t number, bool clean = false) {
    if (begin >= text_.size()) return std::nullopt;
    scanner_.seek(begin, number);
    return read(clean);
  }
  // The line after the last one read.
  std::optional<Line> next(bool clean = false) { return read(clean); }

 private:
  std::optional<Line> read(bool clean) {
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
    if (clean && (!findings_.empty() || !out.usable)) return std::nullopt;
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
  // A line the model does not interpret (a syntax error) means nothing to any name.
  if (l.comment || l.words.empty() || (l.entity && !l.usable)) return std::optional<Role>();
  if (!l.entity) return std::nullopt;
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
  if (!used) return std::nullopt;  // the name is inside a word the scanner splits otherwise
  return Role::Use;
}

// The state of one word edit against its full analysis.
class WordEdit {
 public:
  WordEdit(const Snapshot& base, const AnalysisInput& input)
      : base_(base),
        input_(input),
        m_(*base.model),
        base_text_(*base.text),
        text_(input.text),
        reader_(input.text) {}

  // Finds the edited line from the record of the change since `previous`; false if it is not a
  // change inside one line.
  bool find_edit(const Snapshot& previous);
  std::optional<AnalysisResult> run(const std::shared_ptr<const Snapshot>& base_ptr);

 private:
  // Physical line of an offset of the current text.
  std::uint32_t line_of(std::uint32_t offset) const {
    if (offset >= edit_begin_ && offset < current_next_) return edit_line_;
    return base_line_of(offset < edit_begin_ ? offset
                                             : static_cast<std::uint32_t>(offset - delta_));
  }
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
  std::uint32_t to_base(std::uint32_t offset) const {
    return offset < current_next_ ? offset : static_cast<std::uint32_t>(offset - delta_);
  }
  std::uint32_t to_current(std::uint32_t base_offset) const {
    return base_offset <= edit_begin_ + first_diff_
               ? base_offset
               : static_cast<std::uint32_t>(base_offset + delta_);
  }
  Position to_current(const Position& p) const {
    if (p.offset <= edit_begin_ + first_diff_) return p;
    const bool on_line = p.offset < base_next_;
    return {p.line, static_cast<std::uint32_t>(on_line ? p.column + delta_ : p.column),
            static_cast<std::uint32_t>(p.offset + delta_)};
  }
  Range to_current(const Range& r) const { return {to_current(r.start), to_current(r.end)}; }

  bool mentions(std::string_view name, std::vector<Mention>& out);
  bool no_case_variant(std::string_view name) const;
  // The definition block of vertex `name` as a use on the line at `before` sees it: its `v name =`
  // line and the field lines after it, appended to `lines`. False: give up. Nothing appended:
  // the name is undefined there.
  bool definition_block(std::string_view name, std::uint32_t before, std::vector<Mention>& lines);
  bool current_vertex(std::string& name);

  // An extract of the document: lines copied whole, each remembered with its place.
  struct Extract {
    std::string text;
    std::vector<Mention> lines;  // in extract order; `begin`/`next` are current-text offsets
    std::vector<std::uint32_t> starts;
    void add(std::string_view doc, const Mention& m) {
      starts.push_back(static_cast<std::uint32_t>(text.size()));
      text.append(doc.substr(m.begin, m.next - m.begin));
      if (text.empty() || text.back() != '\n') text.push_back('\n');
      lines.push_back(m);
    }
  };
  std::vector<Diagnostic> lint_extract(const Extract& x) const;
  Position from_extract(const Extract& x, const Position& p) const;
  void map_from_extract(const Extract& x, Diagnostic& d) const;
  bool recheck(std::uint32_t line_begin, std::vector<Diagnostic>& out);

  const Snapshot& base_;
  const AnalysisInput& input_;
  const model::Model& m_;
  std::string_view base_text_, text_;
  Reader reader_;
  const WordIndex* index_ = nullptr;
  std::uint32_t edit_begin_ = 0, base_next_ = 0, current_next_ = 0, edit_line_ = 0;
  std::uint32_t first_diff_ = 0;  // bytes the two versions of the line have in common first
  std::int64_t delta_ = 0;
  std::size_t backward_bytes_ = 0;
};

bool WordEdit::find_edit(const Snapshot& previous) {
  // Where the texts differ, from the record of the edits since the previous analysis: inside one
  // line of the full analysis's text when the previous analysis is that one, or inside the line
  // the previous word edit changed (a later keystroke on the same line). Either way nothing is
  // compared outside that line.
  const std::optional<TextChange>& changed = input_.changed;
  const std::string_view before = *previous.text;
  const auto growth =
      static_cast<std::int64_t>(text_.size()) - static_cast<std::int64_t>(before.size());
  if (!changed || changed->growth != growth || changed->begin > changed->end ||
      changed->end > text_.size() ||
      static_cast<std::int64_t>(changed->end) - growth < changed->begin)
    return false;
  const std::uint32_t removed_end = static_cast<std::uint32_t>(changed->end - growth);
  const std::string_view inserted = text_.substr(changed->begin, changed->end - changed->begin);
  const std::string_view removed = before.substr(changed->begin, removed_end - changed->begin);
  if (inserted.find_first_of("\r\n") != std::string_view::npos ||
      removed.find_first_of("\r\n") != std::string_view::npos)
    return false;
  const std::optional<std::uint32_t> begin = line_start(text_, changed->begin);
  if (!begin) return false;
  edit_begin_ = *begin;
  if (&previous != &base_ && edit_begin_ != previous.word_line_begin) return false;
  const void* bn = memchr(base_text_.data() + edit_begin_, '\n', base_text_.size() - edit_begin_);
  const void* cn = memchr(text_.data() + edit_begin_, '\n', text_.size() - edit_begin_);
  if (!bn || !cn) return false;  // the last line without a line end
  base_next_ = static_cast<std::uint32_t>(static_cast<const char*>(bn) - base_text_.data()) + 1;
  current_next_ = static_cast<std::uint32_t>(static_cast<const char*>(cn) - text_.data()) + 1;
  delta_ = static_cast<std::int64_t>(current_next_) - static_cast<std::int64_t>(base_next_);
  if (static_cast<std::int64_t>(text_.size()) - static_cast<std::int64_t>(base_text_.size()) !=
      delta_)
    return false;
  const std::string_view a = base_text_.substr(edit_begin_, base_next_ - edit_begin_);
  const std::string_view b = text_.substr(edit_begin_, current_next_ - edit_begin_);
  if (a.find('\r') != std::string_view::npos || b.find('\r') != std::string_view::npos)
    return false;
  if (a.ends_with("\\\n") || b.ends_with("\\\n")) return false;
  std::size_t common = 0;
  while (common < a.size() && common < b.size() && a[common] == b[common]) ++common;
  first_diff_ = static_cast<std::uint32_t>(common);
  edit_line_ = base_line_of(edit_begin_);
  return true;
}

bool WordEdit::mentions(std::string_view name, std::vector<Mention>& out) {
  std::uint32_t last_line = UINT32_MAX;
  for (const char* at = text_.data(); at < text_.data() + text_.size();) {
    const void* hit = memmem(at, text_.data() + text_.size() - at, name.data(), name.size());
    if (!hit) break;
    const auto offset = static_cast<std::uint32_t>(static_cast<const char*>(hit) - text_.data());
    at = static_cast<const char*>(hit) + 1;
    if (!word_at(text_, offset, name)) continue;
    const std::optional<std::uint32_t> begin = line_start(text_, offset);
    if (!begin) return false;
    if (*begin == last_line) continue;
    last_line = *begin;
    const std::optional<Line> l = reader_.at(*begin, line_of(*begin));
    if (!l) return false;
    const auto role = role_of(*l, name);
    if (!role) return false;
    if (!*role) continue;
    if (out.size() >= kMaxMentions) return false;
    out.push_back({l->begin, l->next, l->number, **role});
  }
  return true;
}

bool WordEdit::no_case_variant(std::string_view name) const {
  const auto same = [](std::string_view a, std::string_view b) {
    for (std::size_t i = 0; i < a.size(); ++i)
      if (std::tolower(static_cast<unsigned char>(a[i])) !=
          std::tolower(static_cast<unsigned char>(b[i])))
        return false;
    return true;
  };
  for (const model::Symbol& s : m_.symbols)
    if (s.name.size() == name.size() && s.name != name && same(s.name, name)) return false;
  return true;
}

bool WordEdit::definition_block(std::string_view name, std::uint32_t before,
                                std::vector<Mention>& lines) {
  std::uint32_t end = before;
  while (end > 0) {
    // The last occurrence of `name` as a word before `end`.
    std::uint32_t found = UINT32_MAX;
    std::uint32_t scan = end;
    while (scan >= name.size()) {
      const char* base = text_.data();
      const void* hit = memrchr(base, name.back(), scan);
      if (!hit) break;
      const auto last = static_cast<std::uint32_t>(static_cast<const char*>(hit) - base);
      backward_bytes_ += scan - last;
      if (backward_bytes_ > kMaxBackwardBytes) return false;
      scan = last;
      if (last + 1 < name.size()) break;
      const std::uint32_t at = last + 1 - static_cast<std::uint32_t>(name.size());
      if (text_.compare(at, name.size(), name) == 0 && word_at(text_, at, name)) {
        found = at;
        break;
      }
    }
    if (found == UINT32_MAX) return true;  // undefined here
    const std::optional<std::uint32_t> begin = line_start(text_, found);
    if (!begin) return false;
    const std::optional<Line> l = reader_.at(*begin, line_of(*begin));
    if (!l) return false;
    const auto role = role_of(*l, name);
    if (!role) return false;
    end = *begin;
    if (!*role || **role == Role::Use) continue;
    // The definition: it and the field lines that set the vertex before the use.
    lines.push_back({l->begin, l->next, l->number, Role::Define});
    std::optional<Line> f = reader_.at(l->next, l->number + 1);
    for (std::size_t n = 0; f && f->begin < before; ++n, f = reader_.next()) {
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
  return true;
}

// The vertex that a `p`/`n` line at the edit sets: "" for the unnamed one. False: give up.
bool WordEdit::current_vertex(std::string& name) {
  std::uint32_t at = edit_begin_;
  for (std::size_t n = 0; n < kMaxBlockLines; ++n) {
    if (at == 0) {
      name.clear();
      return true;
    }
    const std::optional<std::uint32_t> begin = line_start(text_, at - 1);
    if (!begin) return false;
    const std::optional<Line> l = reader_.at(*begin, line_of(*begin));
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

// The findings of the surface on the line at `line_begin` (current text) other than those about
// names, as the engine reports them with the vertices and transforms in force there.
bool WordEdit::recheck(std::uint32_t line_begin, std::vector<Diagnostic>& out) {
  const std::optional<Line> l = reader_.at(line_begin, line_of(line_begin));
  if (!l || !l->entity || !is_surface(*l->entity)) return false;
  Extract x;
  std::vector<std::string_view> seen;
  for (std::size_t i = 1; i < l->words.size(); ++i) {
    const std::string_view w = l->words[i];
    if (!vertex_slot(*l->entity, i, l->words.size(), w)) continue;
    if (std::find(seen.begin(), seen.end(), w) != seen.end()) continue;
    seen.push_back(w);
    std::vector<Mention> lines;
    if (!definition_block(w, l->begin, lines)) return false;
    for (const Mention& m : lines) x.add(text_, m);
  }
  const std::uint32_t base_begin = to_base(l->begin);
  for (const WordIndex::Block& b : index_->transforms) {
    if (b.line_begin >= base_begin) break;
    if (b.closed != UINT32_MAX && b.closed < base_begin) continue;
    const std::uint32_t at = to_current(b.line_begin);
    const void* nl = memchr(text_.data() + at, '\n', text_.size() - at);
    if (!nl) return false;
    const auto next = static_cast<std::uint32_t>(static_cast<const char*>(nl) - text_.data()) + 1;
    x.add(text_, {at, next, line_of(at), Role::Use});
  }
  x.add(text_, {l->begin, l->next, l->number, Role::Use});
  const std::uint32_t last = x.starts.back();
  for (Diagnostic& d : lint_extract(x)) {
    if (d.rule == RuleId::TransformOutOfRange) return false;
    if (d.range.start.offset < last || naming_rule(d.rule)) continue;
    map_from_extract(x, d);
    out.push_back(std::move(d));
  }
  return true;
}

std::optional<AnalysisResult> WordEdit::run(const std::shared_ptr<const Snapshot>& base_ptr) {
  index_ = base_.word_index.get();
  // The edited line, before and after: the same entity, the same number of words, and nothing
  // the syntax layer objects to.
  const std::optional<Line> before = Reader(base_text_).at(edit_begin_, edit_line_, true);
  const std::optional<Line> after = reader_.at(edit_begin_, edit_line_, true);
  if (!before || !after || !before->entity || !after->entity || *before->entity != *after->entity ||
      before->words.size() != after->words.size())
    return std::nullopt;
  const Entity entity = *after->entity;
  std::vector<std::string> names;       // vertex names whose story changes
  std::vector<std::uint32_t> rechecks;  // surfaces (current line begins) checked again
  const auto add_name = [&](std::string_view n) {
    if (std::find(names.begin(), names.end(), n) == names.end()) names.emplace_back(n);
  };
  if (entity == Entity::Point || entity == Entity::Normal) {
    std::string vertex;
    if (!current_vertex(vertex)) return std::nullopt;
    if (!vertex.empty()) {
      // The surfaces that use this version of the vertex from here on see the new numbers.
      std::vector<Mention> uses;
      if (!mentions(vertex, uses)) return std::nullopt;
      for (const Mention& u : uses) {
        if (u.begin < current_next_) continue;
        if (u.role == Role::Define) break;
        rechecks.push_back(u.begin);
      }
    }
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
    if (!no_case_variant(n)) return std::nullopt;
    std::vector<Mention> lines;
    if (!mentions(n, lines)) return std::nullopt;
    if (lines.empty()) continue;
    Extract x;
    for (const Mention& l : lines) {
      x.add(text_, l);
      // A binding that changes changes what the surfaces after the edit see.
      if (entity == Entity::Vertex && l.role == Role::Use && l.begin >= current_next_)
        rechecks.push_back(l.begin);
    }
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
  for (std::uint32_t r : rechecks)
    if (!recheck(r, added)) return std::nullopt;
  // Base offsets of the lines whose other findings were replaced.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> replaced;
  for (std::uint32_t r : rechecks) {
    const std::uint32_t b = to_base(r);
    const void* nl = memchr(base_text_.data() + b, '\n', base_text_.size() - b);
    const std::uint32_t next =
        nl ? static_cast<std::uint32_t>(static_cast<const char*>(nl) - base_text_.data()) + 1
           : static_cast<std::uint32_t>(base_text_.size());
    replaced.emplace_back(b, next);
  }
  const auto on_replaced = [&](std::uint32_t offset) {
    auto it =
        std::upper_bound(replaced.begin(), replaced.end(), offset,
                         [](std::uint32_t o, const std::pair<std::uint32_t, std::uint32_t>& r) {
                           return o < r.first;
                         });
    return it != replaced.begin() && offset < (it - 1)->second;
  };
  // The edited line's trailing blanks when it is not a surface (a surface's came with it).
  const bool surface = is_surface(entity);
  if (!surface && base_.document_rules.on(RuleId::TrailingWhitespace)) {
    std::vector<Diagnostic> found;
    lint::check_text(text_.substr(edit_begin_, current_next_ - edit_begin_), lint::LineEnds::Any,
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

  struct Entry {
    std::uint32_t offset;
    int category;
    std::size_t order;
    Diagnostic d;
  };
  std::vector<Entry> out;
  const std::vector<Diagnostic>& was = base_.findings[0].diagnostics;
  out.reserve(was.size() + added.size());
  for (std::size_t i = 0; i < was.size(); ++i) {
    const Diagnostic& d = was[i];
    const std::uint32_t s = d.range.start.offset;
    if (naming_rule(d.rule)) {
      const std::uint32_t e = d.range.end.offset;
      if (e >= s && e <= base_text_.size()) {
        const std::string_view word = base_text_.substr(s, e - s);
        if (std::find(names.begin(), names.end(), word) != names.end()) continue;
      }
    } else if (on_replaced(s) || (!surface && d.rule == RuleId::TrailingWhitespace &&
                                  s >= edit_begin_ && s < base_next_)) {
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
  // No geometry rule may come near its cap (the model then lists only the first ones).
  const std::uint32_t cap = base_.model_options.max_geometry_findings;
  if (cap != 0) {
    std::size_t counts[512] = {};
    for (const Entry& e : out)
      if (capped_rule(e.d.rule) && ++counts[static_cast<std::size_t>(e.d.rule) % 512] + 1 >= cap)
        return std::nullopt;
  }

  AnalysisResult result;
  result.files.emplace_back();
  result.files[0].uri = std::string(input_.uri);
  result.files[0].diagnostics.reserve(out.size());
  for (Entry& e : out) result.files[0].diagnostics.push_back(std::move(e.d));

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
  snapshot->word_line_begin = edit_begin_;
  snapshot->word_line_next = current_next_;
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
                  (text.empty() || text.back() == '\n') &&
                  text.find('\r') == std::string_view::npos;
  if (index->usable)
    for (const Diagnostic& d : s.findings[0].diagnostics)
      if (d.rule == RuleId::TransformOutOfRange) index->usable = false;
  if (!index->usable) return index;
  for (const model::TransformRecord& t : m.transforms) {
    if (t.at.file != 0 || text.substr(t.at.offset, 2) != "xf") continue;
    const std::optional<std::uint32_t> begin = line_start(text, t.at.offset);
    if (!begin) {
      index->usable = false;
      break;
    }
    index->transforms.push_back({*begin, t.closed.valid() ? t.closed.offset : UINT32_MAX});
  }
  return index;
}

}  // namespace

std::optional<AnalysisResult> reanalyze_words(const std::shared_ptr<const Snapshot>& previous,
                                              const AnalysisInput& input) {
  if (!previous || !previous->model || !previous->text) return std::nullopt;
  const std::shared_ptr<const Snapshot> base = previous->word_base ? previous->word_base : previous;
  if (base->reused() || base->model_behind || !base->config || !base->model || !base->text ||
      base->findings.empty() || input.text.size() >= (1u << 31))
    return std::nullopt;
  for (const Snapshot::DiskStamp& was : base->disk_inputs)
    if (Snapshot::stamp(was.path) != was) return std::nullopt;
  if (!base->word_index) base->word_index = index_of(*base);
  if (!base->word_index->usable) return std::nullopt;
  WordEdit edit(*base, input);
  if (!edit.find_edit(*previous)) return std::nullopt;
  return edit.run(base);
}

}  // namespace mgf::lsp::analysis
