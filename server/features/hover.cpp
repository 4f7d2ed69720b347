#include "server/features/hover.hpp"

#include <fmt/format.h>

#include <vector>

#include "grammar/entities.hpp"
#include "grammar/syntax/scanner.hpp"
#include "server/features/signatures.hpp"
#include "server/protocol/types.hpp"

namespace mgf::lsp {
namespace {

using syntax::ArgSlot;
using syntax::EntitySpec;
using syntax::ShapeKind;

std::string argument_markdown(const EntitySpec& spec, const std::string& signature,
                              const SlotPick& pick) {
  return fmt::format("{}\n\n**{}**: {}\n\n**`{}`** — {}", signature, pick.label, pick.slot->doc,
                     spec.keyword, spec.summary);
}

// Hover on word `index` of the transform words `words[first..]`, or nullopt.
std::optional<std::string> transform_markdown(std::string_view text, const EntitySpec& spec,
                                              std::span<const syntax::Token> words,
                                              std::size_t first, std::size_t index) {
  std::size_t i = first;
  while (i < words.size()) {
    const auto option = syntax::find_transform_option(words[i].text(text));
    if (!option) {
      if (i == index) return std::nullopt;  // not an option: nothing reliable to say
      ++i;
      continue;
    }
    const auto& o = syntax::transform_option_spec(*option);
    const std::size_t end = std::min(words.size(), i + 1 + o.operands);
    if (index >= i && index < end) {
      const auto names = operand_names(o.signature);
      std::string sig = fmt::format("`{}`", o.word);
      for (std::size_t k = 0; k < names.size(); ++k)
        sig += i + 1 + k == index ? fmt::format(" **{}**", names[k]) : fmt::format(" {}", names[k]);
      std::string md = fmt::format("{}\n\n", sig);
      if (index > i && index - i - 1 < names.size())
        md +=
            fmt::format("**{}**: operand {} of `{}` ({})\n\n", names[index - i - 1], index - i,
                        o.word, o.operand_type == syntax::ArgType::Integer ? "integer" : "number");
      md +=
          fmt::format("**`{}`** — {} (transform option of `{}`)", o.word, o.summary, spec.keyword);
      return md;
    }
    i = end;
  }
  return std::nullopt;
}

std::optional<std::string> argument_hover(std::string_view text, const EntitySpec& spec,
                                          std::span<const syntax::Token> words, std::size_t index) {
  const std::size_t arg = index - 1, nargs = words.size() - 1;
  std::vector<SigWord> sig;
  switch (spec.shape) {
    case ShapeKind::Comment:
      return std::nullopt;
    case ShapeKind::Fixed:
    case ShapeKind::Variadic: {
      const SlotPick pick = positional_slot(spec, arg, nargs, sig);
      if (!pick.slot) return std::nullopt;
      return argument_markdown(spec, render_signature(spec.keyword, sig), pick);
    }
    case ShapeKind::ContextControl:
    case ShapeKind::Object: {
      if (arg >= spec.prefix.size()) return std::nullopt;
      for (std::size_t i = 0; i < spec.prefix.size(); ++i)
        sig.push_back({std::string(spec.prefix[i].name), i == arg});
      return argument_markdown(spec, render_signature(spec.keyword, sig),
                               {&spec.prefix[arg], std::string(spec.prefix[arg].name)});
    }
    case ShapeKind::Transform:
      return transform_markdown(text, spec, words, 1, index);
    case ShapeKind::Include:
    case ShapeKind::Ies: {
      if (arg == 0) {
        sig = {{"path", true}, {"[xform]", false}};
        return argument_markdown(spec, render_signature(spec.keyword, sig),
                                 {&spec.prefix[0], "path"});
      }
      return transform_markdown(text, spec, words, 2, index);
    }
    case ShapeKind::FaceHoles: {
      // Which contour the word is in, and its position in it.
      std::size_t contour = 0, position = 0;
      for (std::size_t i = 1; i < index; ++i) {
        if (words[i].text(text) == "-") {
          ++contour;
          position = 0;
        } else {
          ++position;
        }
      }
      const bool separator = words[index].text(text) == "-";
      const ArgSlot& slot = separator ? spec.prefix[1] : spec.prefix[contour == 0 ? 0 : 2];
      std::string label = separator ? "-" : fmt::format("{}{}", slot.name, position + 1);
      std::string where = contour == 0 ? "outer contour" : fmt::format("hole {}", contour);
      return fmt::format("{}\n\n**{}**: {}{}\n\n**`{}`** — {}",
                         fmt::format("`fh` … **{}** …", label), label, slot.doc,
                         separator ? "" : fmt::format(" ({})", where), spec.keyword, spec.summary);
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<HoverInfo> hover_at(std::string_view text, const LineTable& lines,
                                  std::uint32_t offset) {
  const std::optional<CursorLine> c = cursor_line(text, lines, offset);
  if (!c || !c->in_word) return std::nullopt;
  const auto& words = c->words;
  const auto entity = syntax::find_entity(words[0].text(text));
  if (!entity) return std::nullopt;
  const EntitySpec& spec = syntax::entity_spec(*entity);
  std::optional<std::string> md = c->index == 0 ? std::optional(keyword_markdown(spec))
                                                : argument_hover(text, spec, words, c->index);
  if (!md) return std::nullopt;
  return HoverInfo{std::move(*md), words[c->index].range()};
}

std::string markdown_to_plaintext(std::string_view markdown) {
  // Only the markup hover_at() writes: code fences, `code`, **`keyword`** and **highlight**. The
  // highlighted argument keeps a visible mark, [name], since plain text has no bold.
  std::string out;
  out.reserve(markdown.size());
  bool open = false;
  for (std::size_t i = 0; i < markdown.size(); ++i) {
    if (markdown.substr(i, 4) == "```\n") {
      i += 3;
    } else if (markdown.substr(i, 3) == "**`" || markdown.substr(i, 3) == "`**") {
      i += 2;
    } else if (markdown.substr(i, 2) == "**") {
      out += open ? ']' : '[';
      open = !open;
      ++i;
    } else if (markdown[i] != '`') {
      out += markdown[i];
    }
  }
  return out;
}

void register_hover(MethodTable& table, Session& session) {
  table.add_request(
      "textDocument/hover",
      [&session](Json& params, const RequestContext&) -> Json {
        const TextDocumentPositionParams p = parse_text_document_position(params);
        const DocumentModel dm = document_model(session, p.uri);
        const Document& d = *dm.document;
        const std::uint32_t offset = d.offset_of(p.position, session.encoding);
        std::optional<HoverInfo> info = model_hover(dm, offset);
        const std::optional<HoverInfo> syntax = hover_at(d.text(), d.lines(), offset);
        if (info && info->then_keyword && syntax)
          info->markdown += "\n\n---\n\n" + syntax->markdown;
        if (!info) info = syntax;
        // The context a document is analysed in shows on its first line (anywhere on it).
        if (p.position.line == 0)
          if (const std::string note = context_note(dm); !note.empty()) {
            if (!info) {
              const std::uint32_t end = d.lines().content_end(d.text(), 0);
              info = HoverInfo{note, Range{{0, 0, 0}, {0, end, end}}};
            } else
              info->markdown += "\n\n---\n\n" + note;
          }
        if (!info) return nullptr;
        Hover h;
        h.contents = session.client.hover_markdown
                         ? MarkupContent{"markdown", info->markdown}
                         : MarkupContent{"plaintext", markdown_to_plaintext(info->markdown)};
        h.range = d.client_range(info->range, session.encoding);
        return to_json(h);
      },
      [](Json& caps) { caps["hoverProvider"] = true; });
}

}  // namespace mgf::lsp
