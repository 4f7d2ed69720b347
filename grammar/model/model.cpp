#include "grammar/model/model.hpp"

#include "grammar/syntax/lexical.hpp"
#include "grammar/syntax/scanner.hpp"

namespace mgf::model {

std::string_view kind_noun(NameKind k) {
  switch (k) {
    case NameKind::Color:
      return "colour";
    case NameKind::Material:
      return "material";
    case NameKind::Vertex:
      return "vertex";
  }
  return "name";
}

const Color& default_color() {
  static const Color grey = [] {
    auto c = std::make_shared<ColorDef>();
    c->numeric = color::Color::make(color::DefaultColor{});
    return Color(std::move(c));
  }();
  return grey;
}

std::uint32_t Model::find_symbol(NameKind kind, std::string_view name) const {
  const NameTable& table = name_tables[static_cast<int>(kind)];
  if (table.size() > 0) {
    const std::uint32_t s =
        table.find(name, hash_name(name), [this](std::uint32_t i) { return symbols[i].name; });
    return s == NameTable::kAbsent ? kNone : s;
  }
  for (std::size_t i = 0; i < symbols.size(); ++i)
    if (symbols[i].name == name && kind_of(symbols[i]) == kind)
      return static_cast<std::uint32_t>(i);
  return kNone;
}

namespace {

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}

// The usual case, read straight from the text: one physical line `p x y z` (the interpreter
// stored only lines the syntax layer accepted, so the three words are numbers). Anything else,
// such as a continuation, returns false and the caller takes the general path.
bool three_numbers_fast(std::string_view text, std::size_t i, std::array<double, 3>& v) {
  while (i < text.size() && is_blank(text[i])) ++i;
  if (i + 1 >= text.size() || (text[i] != 'p' && text[i] != 'n') || !is_blank(text[i + 1]))
    return false;
  ++i;
  for (int k = 0; k < 3; ++k) {
    while (i < text.size() && is_blank(text[i])) ++i;
    const std::size_t start = i;
    while (i < text.size() && !is_blank(text[i]) && text[i] != '\n' && text[i] != '\r' &&
           text[i] != '\\')
      ++i;
    if (i == start || (i < text.size() && text[i] == '\\')) return false;
    v[static_cast<std::size_t>(k)] = syntax::parse_float(text.substr(start, i - start));
  }
  while (i < text.size() && is_blank(text[i])) ++i;
  return i == text.size() || text[i] == '\n' || text[i] == '\r';
}

// Reads the three numbers of the `p` or `n` line that starts at `ref`.
std::optional<std::array<double, 3>> three_numbers(const Model& m, TextRef ref) {
  if (!ref.valid() || ref.file >= m.files.size()) return std::nullopt;
  return read_three_numbers(m.files[ref.file].text, ref.offset);
}

}  // namespace

std::optional<std::array<double, 3>> read_three_numbers(std::string_view text,
                                                        std::uint32_t offset) {
  if (std::array<double, 3> fast{}; three_numbers_fast(text, offset, fast)) return fast;
  syntax::Scanner scanner(text);
  scanner.seek(offset, 0);
  syntax::LogicalLine line;
  if (!scanner.next(line) || line.tokens.size() != 4) return std::nullopt;
  std::array<double, 3> v{};
  for (int i = 0; i < 3; ++i) v[i] = syntax::parse_float(line.tokens[i + 1].text(text));
  return v;
}

std::optional<std::array<double, 3>> Model::vertex_point(const VertexValue& v) const {
  return three_numbers(*this, v.point);
}

std::optional<std::array<double, 3>> Model::vertex_normal(const VertexValue& v) const {
  return three_numbers(*this, v.normal);
}

std::size_t Model::error_count(FileId f) const {
  std::size_t n = 0;
  if (f < diagnostics.size())
    for (const Diagnostic& d : diagnostics[f])
      if (d.severity == Severity::Error) n += 1 + d.unlisted;  // a summary counts the rest
  return n;
}

}  // namespace mgf::model
