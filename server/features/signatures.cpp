#include "server/features/signatures.hpp"

#include <fmt/format.h>

namespace mgf::lsp {
namespace {

using syntax::ArgType;
using syntax::Entity;
using syntax::EntitySpec;
using syntax::ShapeKind;

// Longest signature we spell out word by word; longer argument lists are elided around the
// active argument (a face of 500 vertices gets a readable hover).
constexpr std::size_t kMaxSignatureWords = 12;

model::NameKind kind_of_context(Entity e) {
  switch (e) {
    case Entity::Color:
      return model::NameKind::Color;
    case Entity::Material:
      return model::NameKind::Material;
    default:
      return model::NameKind::Vertex;
  }
}

// Whether word `index` of transform words starting at `first` is where an option goes (not an
// operand of the option before it).
bool option_position(std::string_view text, const std::vector<syntax::Token>& words,
                     std::size_t first, std::size_t index) {
  std::size_t i = first;
  while (i < index) {
    const auto option = syntax::find_transform_option(words[i].text(text));
    i += option ? 1 + syntax::transform_option_spec(*option).operands : 1;
  }
  return i == index;
}

}  // namespace

std::string render_signature(std::string_view keyword, const std::vector<SigWord>& words) {
  std::string out = fmt::format("`{}`", keyword);
  std::size_t active = words.size();
  for (std::size_t i = 0; i < words.size(); ++i)
    if (words[i].active) active = i;
  const bool elide = words.size() > kMaxSignatureWords && active < words.size();
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (elide && i > 1 && i + 2 < words.size() && (i + 2 < active || i > active + 2)) {
      if (i == 2 || i == active + 3) out += " …";
      continue;
    }
    out += words[i].active ? fmt::format(" **{}**", words[i].text) : " " + words[i].text;
  }
  return out;
}

SlotPick positional_slot(const EntitySpec& spec, std::size_t index, std::size_t nargs,
                         std::vector<SigWord>& sig) {
  SlotPick pick;
  const std::size_t p = spec.prefix.size(), r = spec.repeat.size(), s = spec.suffix.size();
  if (spec.shape == ShapeKind::Fixed || r == 0) {
    for (std::size_t i = 0; i < p; ++i)
      sig.push_back({std::string(spec.prefix[i].name), i == index, &spec.prefix[i]});
    if (index < p) pick = {&spec.prefix[index], std::string(spec.prefix[index].name)};
    return pick;
  }
  // Variadic: prefix, the repeat group, suffix. A complete line matches the suffix from its end; a
  // line still being typed (too short for the minimum) is read from the left.
  const bool complete = nargs >= p + spec.min_repeat * r + s;
  const std::size_t groups = complete ? (nargs - p - s + r - 1) / r : spec.min_repeat;
  const std::size_t suffix_begin = complete ? nargs - s : p + groups * r;
  for (std::size_t i = 0; i < p; ++i) {
    sig.push_back({std::string(spec.prefix[i].name), i == index, &spec.prefix[i]});
    if (i == index) pick = {&spec.prefix[i], std::string(spec.prefix[i].name)};
  }
  for (std::size_t g = 0; g < groups; ++g)
    for (std::size_t k = 0; k < r; ++k) {
      const std::size_t at = p + g * r + k;
      std::string label = fmt::format("{}{}", spec.repeat[k].name, g + 1);
      const bool active = at == index && index < suffix_begin;
      if (active) pick = {&spec.repeat[k], label};
      sig.push_back({std::move(label), active, &spec.repeat[k]});
    }
  for (std::size_t i = 0; i < s; ++i) {
    const bool active = index == suffix_begin + i;
    sig.push_back({std::string(spec.suffix[i].name), active, &spec.suffix[i]});
    if (active) pick = {&spec.suffix[i], std::string(spec.suffix[i].name)};
  }
  return pick;
}

std::vector<std::string_view> operand_names(std::string_view signature) {
  std::vector<std::string_view> out;
  std::size_t at = signature.find(' ');
  while (at != std::string_view::npos) {
    const std::size_t next = signature.find(' ', at + 1);
    out.push_back(signature.substr(at + 1, next == std::string_view::npos ? next : next - at - 1));
    at = next;
  }
  return out;
}

std::string keyword_markdown(const EntitySpec& spec) {
  return fmt::format(
      "**`{}`** — {}\n\n```\n{}\n```\n\n{}{}", spec.keyword, spec.summary, spec.signature,
      spec.description,
      spec.since_version > 1 ? fmt::format("\n\n(MGF {}.0)", spec.since_version) : "");
}

std::optional<CursorLine> cursor_line(std::string_view text, const LineTable& lines,
                                      std::uint32_t offset) {
  if (text.size() >= syntax::kMaxBufferBytes || offset > text.size()) return std::nullopt;
  // The logical line containing `offset` starts at the first physical line that is not the
  // continuation (backslash before the line end) of the one before it.
  std::uint32_t line = lines.line_of(offset);
  while (line > 0) {
    const std::uint32_t end = lines.content_end(text, line - 1);
    if (end == lines.line_start(line - 1) || text[end - 1] != '\\') break;
    --line;
  }
  CursorLine c;
  c.cursor = offset;
  c.word_begin = offset;
  c.begin = offset;
  syntax::Scanner scanner(text);
  scanner.seek(lines.line_start(line), line);
  syntax::LogicalLine logical;
  if (!scanner.next(logical) || offset < logical.begin || offset > logical.next) return c;
  c.begin = logical.begin;
  c.words.assign(logical.tokens.begin(), logical.tokens.end());
  // A cursor just after a word (as editors place it while typing) is in that word.
  std::size_t before = 0;
  for (std::size_t i = 0; i < c.words.size(); ++i) {
    const auto& t = c.words[i];
    if (offset >= t.offset && offset <= t.offset + t.length) {
      c.index = i;
      c.in_word = true;
      c.word_begin = t.offset;
      if (offset < t.offset + t.length) break;
    }
    if (t.offset + t.length < offset) before = i + 1;
  }
  if (!c.in_word) c.index = before;
  return c;
}

Expectation expectation_at(std::string_view text, const CursorLine& c) {
  Expectation e;
  const auto& words = c.words;
  if (c.index == 0) {
    e.what = Expect::Keyword;
    return e;
  }
  if (words.empty() || c.is_comment(text)) return e;
  e.entity = syntax::find_entity(words[0].text(text));
  if (!e.entity) return e;
  const EntitySpec& spec = syntax::entity_spec(*e.entity);
  const std::size_t arg = c.index - 1;
  const auto name = [&](model::NameKind k) {
    e.what = Expect::Name;
    e.name_kind = k;
    return e;
  };
  switch (spec.shape) {
    case ShapeKind::Comment:
    case ShapeKind::Object:
      return e;
    case ShapeKind::ContextControl:
      if (arg == 0 || arg == 2) return name(kind_of_context(*e.entity));
      if (arg == 1) e.what = Expect::Equals;
      return e;
    case ShapeKind::FaceHoles:
      return name(model::NameKind::Vertex);
    case ShapeKind::Fixed:
    case ShapeKind::Variadic: {
      const syntax::ArgSlot* slot = nullptr;
      const std::size_t p = spec.prefix.size(), r = spec.repeat.size();
      if (arg < p) {
        slot = &spec.prefix[arg];
      } else if (spec.shape == ShapeKind::Variadic && r > 0 && c.at_end()) {
        // The end of a list being typed: another repetition is as likely as the suffix.
        slot = &spec.repeat[(arg - p) % r];
      } else {
        std::vector<SigWord> sig;
        slot = positional_slot(spec, arg, std::max(words.size() - 1, c.index), sig).slot;
      }
      if (slot && slot->type == ArgType::VertexRef) return name(model::NameKind::Vertex);
      if (slot && slot->type == ArgType::ColorRef) return name(model::NameKind::Color);
      return e;
    }
    case ShapeKind::Transform:
      if (option_position(text, words, 1, c.index)) e.what = Expect::TransformOption;
      return e;
    case ShapeKind::Include:
    case ShapeKind::Ies: {
      if (arg == 0) {
        e.what = Expect::Path;
        return e;
      }
      std::size_t first = 2;
      if (spec.shape == ShapeKind::Ies) {
        if (arg == 1) {
          e.what = Expect::TransformOption;
          e.multiplier_allowed = true;
          return e;
        }
        if (words.size() > 2 && words[2].text(text) == "-m") first = 4;
        if (c.index < first) return e;  // the multiplier's operand
      }
      if (option_position(text, words, first, c.index)) e.what = Expect::TransformOption;
      return e;
    }
  }
  return e;
}

}  // namespace mgf::lsp
