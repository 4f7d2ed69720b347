#include "grammar/model/queries.hpp"

#include <algorithm>
#include <limits>
#include <span>
#include <tuple>

#include "grammar/syntax/line_check.hpp"
#include "grammar/syntax/scanner.hpp"
#include "grammar/syntax/word_class.hpp"

namespace mgf::model {

FileId file_of(const Model& m, std::string_view path) {
  for (FileId f = 0; f < m.files.size(); ++f)
    if (m.files[f].path == path) return f;
  return kNone;
}

bool rejected_surface_with_uses(const syntax::LogicalLine& line, syntax::Entity e) {
  return syntax::is_surface(e) && line.byte_length() <= syntax::kSpecMaxLineBytes;
}

void vertex_arguments(syntax::Entity e, std::span<const syntax::Token> t,
                      std::vector<std::size_t>& out) {
  // On a line the syntax layer accepted, the vertex slots are exactly the words of the name
  // class (radii and lengths are numbers, and `-` separates holes); on a rejected line, every
  // name is taken as a vertex, the half-typed `prism a b c` included.
  out.clear();
  if (!syntax::is_surface(e)) return;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i].cls == syntax::TokenClass::Name) out.push_back(i);
}

namespace {

// What resolving the main file's uses of one symbol needs: its versions in the order they were
// made (which is reading order, so their `bound_at` does not decrease) and its rebindings.
struct Bindings {
  std::vector<std::uint32_t> versions;
  std::vector<const Model::Rebinding*> rebindings;
};

Bindings bindings_of(const Model& m, std::uint32_t symbol) {
  Bindings b;
  for (std::uint32_t v = 0; v < m.versions.size(); ++v)
    if (m.versions[v].symbol == symbol) b.versions.push_back(v);
  for (const Model::Rebinding& r : m.rebindings)
    if (r.symbol == symbol) b.rebindings.push_back(&r);
  return b;
}

// The version a main-file use on the logical line starting at `line_begin` binds to: of the
// bindings made at or before that line, the last one made (a rebinding comes after every version
// that existed when it was made).
std::uint32_t main_binding(const Model& m, const Bindings& b, std::uint32_t line_begin) {
  const auto it = std::upper_bound(
      b.versions.begin(), b.versions.end(), line_begin,
      [&](std::uint32_t at, std::uint32_t v) { return at < m.versions[v].bound_at; });
  std::uint32_t best = it == b.versions.begin() ? kNone : *std::prev(it);
  for (const Model::Rebinding* r : b.rebindings)
    if (r->at <= line_begin && (best == kNone || r->versions_before > best)) best = r->version;
  return best;
}

// A forward-only walk over the main file's interpreted logical lines.
class MainLines {
 public:
  MainLines(const Model& m, std::uint32_t from)
      : m_(m), text_(m.files[m.main_file].text), scanner_(text_) {
    const auto& starts = m.main_lines;
    auto it =
        std::upper_bound(starts.begin(), starts.end(), from,
                         [](std::uint32_t o, const Model::LineStart& s) { return o < s.offset; });
    if (it != starts.begin()) {
      --it;
      scanner_.seek(it->offset, it->line);
    }
  }

  // The logical line that holds `offset`, if it was interpreted, or if it is a surface that the
  // syntax layer rejected: its names are still the user's uses of them (half-typed lines, which
  // references and rename must reach, and definition and hover explain), though the fold did not
  // count them. Offsets must not decrease from one call to the next.
  const syntax::LogicalLine* line_at(std::uint32_t offset) {
    // A line holds the offsets from its begin to its end, the end included (a cursor after the
    // last word, also at the end of a file without a final line end).
    while (!have_ || (offset > line_.end && line_.next <= offset)) {
      if (!scanner_.next(line_)) return nullptr;
      have_ = true;
      checked_ = false;
    }
    if (line_.begin > offset || line_.begin >= m_.main_interpreted_end) return nullptr;
    if (!checked_) {
      checked_ = true;
      const syntax::SyntaxLine verdict = syntax::check_line(line_, text_, nullptr);
      usable_ = verdict.usable();
      entity_ = verdict.entity.value_or(syntax::Entity::Comment);
    }
    return usable_ || rejected_surface_with_uses(line_, entity_) ? &line_ : nullptr;
  }
  syntax::Entity entity() const { return entity_; }
  std::string_view text() const { return text_; }

 private:
  const Model& m_;
  std::string_view text_;
  syntax::Scanner scanner_;
  syntax::LogicalLine line_;
  bool have_ = false, checked_ = false, usable_ = false;
  syntax::Entity entity_ = syntax::Entity::Comment;
};

// The use at token `i` of the current line, as the fold would have recorded it; `bindings` are
// those of the token's name (looked up when null).
std::optional<Reference> make_use(const Model& m, const MainLines& lines,
                                  const syntax::LogicalLine& line, std::size_t i,
                                  const Bindings* bindings) {
  const syntax::Token& t = line.tokens[i];
  Bindings own;
  if (!bindings) {
    const std::uint32_t symbol =
        m.find_symbol(NameKind::Vertex, lines.text().substr(t.offset, t.length));
    if (symbol == kNone) return std::nullopt;  // every interpreted use made a version
    own = bindings_of(m, symbol);
    bindings = &own;
  }
  // No version bound there: a rejected line's use of a name defined only later (an interpreted
  // use always binds, an undefined name to the unknown version its first use made).
  const std::uint32_t version = main_binding(m, *bindings, line.begin);
  if (version == kNone) return std::nullopt;
  return Reference::of(m.main_file, t, NameKind::Vertex, Role::Geometry, version);
}

bool is_word_byte(char c) {
  return syntax::detail::kSeparator[static_cast<unsigned char>(c)] == syntax::detail::kWordByte;
}

}  // namespace

std::optional<Reference> main_vertex_use_at(const Model& m, std::uint32_t offset) {
  if (m.main_geometry_recorded || m.files.empty() || m.main_file >= m.files.size())
    return std::nullopt;
  MainLines lines(m, offset);
  const syntax::LogicalLine* line = lines.line_at(offset);
  // A cursor just after the last word of a line is still on it (the line end is at `end`).
  if (!line) return std::nullopt;
  std::vector<std::size_t> args;
  vertex_arguments(lines.entity(), line->tokens, args);
  for (std::size_t i : args) {
    const syntax::Token& t = line->tokens[i];
    if (t.offset <= offset && offset < t.offset + t.length)
      return make_use(m, lines, *line, i, nullptr);
  }
  for (std::size_t i : args) {
    const syntax::Token& t = line->tokens[i];
    if (offset == t.offset + t.length) return make_use(m, lines, *line, i, nullptr);
  }
  return std::nullopt;
}

std::vector<Reference> main_vertex_uses(const Model& m, std::string_view name) {
  std::vector<Reference> out;
  if (m.main_geometry_recorded || name.empty() || m.files.empty() || m.main_file >= m.files.size())
    return out;
  const std::uint32_t symbol = m.find_symbol(NameKind::Vertex, name);
  if (symbol == kNone) return out;
  const Bindings bindings = bindings_of(m, symbol);
  const std::string_view text = m.files[m.main_file].text;
  std::optional<MainLines> lines;
  std::vector<std::size_t> args;
  for (std::size_t at = text.find(name); at != std::string_view::npos;
       at = text.find(name, at + 1)) {
    if ((at > 0 && is_word_byte(text[at - 1])) ||
        (at + name.size() < text.size() && is_word_byte(text[at + name.size()])))
      continue;
    const auto offset = static_cast<std::uint32_t>(at);
    if (!lines) lines.emplace(m, offset);
    const syntax::LogicalLine* line = lines->line_at(offset);
    if (!line) continue;
    vertex_arguments(lines->entity(), line->tokens, args);
    for (std::size_t i : args)
      if (line->tokens[i].offset == offset) {
        if (std::optional<Reference> r = make_use(m, *lines, *line, i, &bindings))
          out.push_back(*r);
        break;
      }
  }
  return out;
}

std::optional<Reference> reference_at(const Model& m, FileId file, std::uint32_t offset) {
  for (const Reference& r : m.references)
    if (r.file == file && r.offset <= offset && offset < r.offset + r.length) return r;
  if (file == m.main_file)
    if (std::optional<Reference> r = main_vertex_use_at(m, offset))
      if (r->offset <= offset && offset < r->offset + r->length) return r;
  // A cursor just after the word (as editors place it at the end of a name) counts too.
  for (const Reference& r : m.references)
    if (r.file == file && offset == r.offset + r.length) return r;
  if (file == m.main_file) return main_vertex_use_at(m, offset);
  return std::nullopt;
}

std::optional<Site> definition_of(const Model& m, const Reference& r) {
  if (r.version == kNone || m.versions[r.version].unknown) return std::nullopt;
  return m.versions[r.version].defined;
}

std::optional<Site> declaration_of(const Model& m, const Reference& r) {
  if (r.version == kNone) return std::nullopt;
  const Symbol& s = m.symbols[m.versions[r.version].symbol];
  std::optional<Site> first;
  for (std::uint32_t v = s.latest; v != kNone; v = m.versions[v].previous)
    if (!m.versions[v].unknown) first = m.versions[v].defined;
  return first;
}

std::vector<Reference> references_to(const Model& m, const Reference& r, bool with_definitions) {
  // Each match with its place in reading order, counted in main-file offsets: a main-file
  // reference at its own offset, one read in an include at the main-file line that included it,
  // one read in a preload before everything.
  std::vector<std::pair<std::uint64_t, Reference>> found;
  const std::string_view name = m.files[r.file].text.substr(r.offset, r.length);
  const auto& anchors = m.reference_anchors;
  for (std::uint32_t i = 0; i < m.references.size(); ++i) {
    const Reference& x = m.references[i];
    if (x.kind != r.kind || (!with_definitions && x.role == Role::Define)) continue;
    if (m.files[x.file].text.substr(x.offset, x.length) != name) continue;
    std::uint64_t key = 0;
    if (x.file == m.main_file) {
      key = std::uint64_t{x.offset} + 1;
    } else {
      auto a =
          std::upper_bound(anchors.begin(), anchors.end(), i,
                           [](std::uint32_t n, const Model::Anchor& e) { return n < e.first; });
      if (a != anchors.begin()) key = std::uint64_t{std::prev(a)->at} + 1;
    }
    found.emplace_back(key, x);
  }
  if (r.kind == NameKind::Vertex && !m.main_geometry_recorded)
    for (const Reference& x : main_vertex_uses(m, name))
      found.emplace_back(std::uint64_t{x.offset} + 1, x);
  std::stable_sort(found.begin(), found.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Reference> out;
  out.reserve(found.size());
  for (const auto& [key, x] : found) out.push_back(x);
  return out;
}

Model analyze_until(const std::string& path, std::string_view text, FileSource& files,
                    Options options, const std::string& stop_path, std::uint32_t stop_offset) {
  options.stop_file = stop_path;
  options.stop_offset = stop_offset;
  return analyze(path, text, files, options);
}

std::vector<VisibleName> visible_names(const Model& stopped, NameKind kind) {
  std::vector<VisibleName> out;
  for (const Symbol& s : stopped.symbols)
    if (s.latest != kNone && stopped.kind_of(s) == kind && !stopped.versions[s.latest].unknown)
      out.push_back({s.name, s.latest});
  std::sort(out.begin(), out.end(),
            [](const VisibleName& a, const VisibleName& b) { return a.name < b.name; });
  return out;
}

std::vector<VisibleName> visible_in_main(const Model& m, NameKind kind, std::uint32_t line_begin) {
  // As main_binding(), for every symbol at once; strictly before the line, since a use there
  // sees nothing the line itself makes (the stopped model ends before it). Preloads come before
  // the main file: their versions, and what they rebound while read (at 0), are always visible;
  // a preloaded version rebound later by a main-file line only from that line on.
  std::vector<std::uint32_t> best(m.symbols.size(), kNone);
  for (std::uint32_t v = 0; v < m.versions.size(); ++v) {
    const Version& x = m.versions[v];
    if (x.kind == kind && x.symbol < best.size() && (x.preloaded || x.bound_at < line_begin))
      best[x.symbol] = v;
  }
  for (const Model::Rebinding& r : m.rebindings)
    if (r.symbol < best.size() &&
        (r.at < line_begin || (r.at == 0 && m.versions[r.version].preloaded)) &&
        m.kind_of(m.symbols[r.symbol]) == kind &&
        (best[r.symbol] == kNone || r.versions_before > best[r.symbol]))
      best[r.symbol] = r.version;
  std::vector<VisibleName> out;
  for (std::uint32_t s = 0; s < best.size(); ++s)
    if (best[s] != kNone && !m.versions[best[s]].unknown)
      out.push_back({m.symbols[s].name, best[s]});
  std::sort(out.begin(), out.end(),
            [](const VisibleName& a, const VisibleName& b) { return a.name < b.name; });
  return out;
}

std::uint32_t binding_of(const Model& stopped, NameKind kind, std::string_view name) {
  const std::uint32_t s = stopped.find_symbol(kind, name);
  return s == kNone ? kNone : stopped.symbols[s].latest;
}

std::uint64_t saturating_multiply(std::uint64_t a, std::uint64_t b, bool& saturated) {
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a) {
    saturated = true;
    return std::numeric_limits<std::uint64_t>::max();
  }
  return a * b;
}

std::uint64_t instances_in_force(const Model& m, std::uint32_t transform, bool& saturated) {
  std::uint64_t total = 1;
  for (std::uint32_t r = transform; r != kNone; r = m.transforms[r].parent) {
    saturated |= m.transforms[r].saturated;
    total = saturating_multiply(total, m.transforms[r].instances, saturated);
  }
  return total;
}

}  // namespace mgf::model
