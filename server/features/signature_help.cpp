// textDocument/signatureHelp: while a line's arguments are typed, the entity's argument list as
// the line reads so far, with the argument at the cursor active and documented (a face grows
// v1 v2 v3 v4 ... as vertices are added; cmix shows its weight/colour pairs). Inside the
// transform words of `xf`, `i` and `ies`, the signature of the option being written. Triggered
// by a blank, the MGF word separator; answered from the text alone.
#include <fmt/format.h>

#include "server/features/features.hpp"
#include "server/features/hover.hpp"
#include "server/features/signatures.hpp"

namespace mgf::lsp {
namespace {

using syntax::EntitySpec;
using syntax::ShapeKind;

struct Signature {
  std::string label;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> parameters;  // [begin, end) in label
  std::vector<std::string> parameter_docs;
  std::optional<std::size_t> active;
  std::string documentation;  // markdown
};

// A label "keyword w1 w2 ..." with every word after the keyword a parameter.
Signature from_words(std::string_view keyword, const std::vector<SigWord>& words,
                     const std::vector<std::string>& docs) {
  Signature s;
  s.label = std::string(keyword);
  for (std::size_t i = 0; i < words.size(); ++i) {
    s.label += ' ';
    const auto begin = static_cast<std::uint32_t>(s.label.size());
    s.label += words[i].text;
    s.parameters.emplace_back(begin, static_cast<std::uint32_t>(s.label.size()));
    s.parameter_docs.push_back(i < docs.size() ? docs[i] : "");
    if (words[i].active) s.active = i;
  }
  return s;
}

// The signature of the transform option whose words hold word `index`, if any. `-m` is an
// option only as the first word after an `ies` line's path (`multiplier`).
std::optional<Signature> option_signature(std::string_view text, const CursorLine& c,
                                          std::size_t first, bool multiplier = false) {
  std::size_t i = first;
  while (i < c.words.size() || i <= c.index) {
    auto option =
        i < c.words.size() ? syntax::find_transform_option(c.words[i].text(text)) : std::nullopt;
    if (option == syntax::TransformOption::Multiplier && !(multiplier && i == first))
      option = std::nullopt;
    if (!option) {
      if (i >= c.index) return std::nullopt;
      ++i;
      continue;
    }
    const syntax::TransformOptionSpec& o = syntax::transform_option_spec(*option);
    if (c.index > i && c.index <= i + o.operands) {
      std::vector<SigWord> words;
      std::vector<std::string> docs;
      const std::vector<std::string_view> names = operand_names(o.signature);
      for (std::size_t k = 0; k < names.size(); ++k) {
        words.push_back({std::string(names[k]), i + 1 + k == c.index});
        docs.push_back(
            fmt::format("operand {} of `{}` ({})", k + 1, o.word,
                        o.operand_type == syntax::ArgType::Integer ? "integer" : "number"));
      }
      Signature s = from_words(o.word, words, docs);
      s.documentation = std::string(o.summary);
      return s;
    }
    if (c.index <= i) return std::nullopt;
    i += 1 + o.operands;
  }
  return std::nullopt;
}

std::optional<Signature> signature_at(std::string_view text, const CursorLine& c) {
  if (c.index == 0 || c.words.empty() || c.is_comment(text)) return std::nullopt;
  const auto entity = syntax::find_entity(c.words[0].text(text));
  if (!entity) return std::nullopt;
  const EntitySpec& spec = syntax::entity_spec(*entity);
  const std::size_t arg = c.index - 1;
  const std::size_t nargs = std::max(c.words.size() - 1, c.index);
  std::vector<SigWord> words;
  std::vector<std::string> docs;
  switch (spec.shape) {
    case ShapeKind::Comment:
      return std::nullopt;
    case ShapeKind::Fixed:
    case ShapeKind::Variadic: {
      positional_slot(spec, arg, nargs, words);
      for (const SigWord& w : words) docs.emplace_back(w.slot ? w.slot->doc : "");
      break;
    }
    case ShapeKind::ContextControl:
    case ShapeKind::Object:
      for (std::size_t i = 0; i < spec.prefix.size(); ++i) {
        words.push_back({std::string(spec.prefix[i].name), i == arg});
        docs.emplace_back(spec.prefix[i].doc);
      }
      break;
    case ShapeKind::Transform:
      if (auto s = option_signature(text, c, 1)) return s;
      words = {{"[xform]", true}};
      docs = {std::string(spec.prefix.empty() ? "" : spec.prefix[0].doc)};
      break;
    case ShapeKind::Include:
    case ShapeKind::Ies: {
      const bool ies = spec.shape == ShapeKind::Ies;
      if (arg > 0)
        if (auto s = option_signature(text, c, 2, ies)) return s;
      words.push_back({"pathname", arg == 0});
      docs.emplace_back(spec.prefix[0].doc);
      // On an ies line's `-m` itself, its parameter is the active one.
      const bool on_multiplier =
          ies && arg == 1 && c.index < c.words.size() && c.words[c.index].text(text) == "-m";
      if (ies) {
        words.push_back({"[-m f]", on_multiplier});
        docs.emplace_back("a multiplier of the luminaire's output");
      }
      words.push_back({"[xform]", arg > 0 && !on_multiplier});
      docs.emplace_back(spec.prefix.back().doc);
      break;
    }
    case ShapeKind::FaceHoles: {
      // The contour the cursor is in, and its position there.
      std::size_t contour = 0, position = 0;
      for (std::size_t i = 1; i < c.index && i < c.words.size(); ++i) {
        if (c.words[i].text(text) == "-") {
          ++contour;
          position = 0;
        } else {
          ++position;
        }
      }
      // On a `-` itself: the separator that ends this contour and starts the next hole.
      const bool on_separator = c.index < c.words.size() && c.words[c.index].text(text) == "-";
      const std::string_view v = contour == 0 ? "v" : "h";
      const std::size_t shown = on_separator ? std::max<std::size_t>(3, position)
                                             : std::max<std::size_t>(3, position + 1);
      for (std::size_t k = 0; k < shown; ++k) {
        words.push_back({fmt::format("{}{}", v, k + 1), !on_separator && k == position});
        docs.push_back(contour == 0 ? "a vertex of the outer contour"
                                    : fmt::format("a vertex of hole {}", contour));
      }
      if (on_separator) {
        words.push_back({"-", true});
        docs.push_back(fmt::format("starts hole {}", contour + 1));
      }
      words.push_back({"...", false});
      docs.emplace_back("");
      break;
    }
  }
  Signature s = from_words(spec.keyword, words, docs);
  s.documentation = fmt::format("**`{}`** — {}", spec.keyword, spec.summary);
  return s;
}

}  // namespace

void register_signature_help(MethodTable& table, Session& session) {
  table.add_request(
      "textDocument/signatureHelp",
      [&session](Json& params, const RequestContext&) -> Json {
        const TextDocumentPositionParams p = parse_text_document_position(params);
        const auto doc_it = session.documents.find(p.uri);
        if (doc_it == session.documents.end())
          throw InvalidParamsError("document is not open: " + p.uri);
        const Document& doc = doc_it->second;
        const std::uint32_t offset = doc.offset_of(p.position, session.encoding);
        const std::optional<CursorLine> c = cursor_line(doc.text(), doc.lines(), offset);
        if (!c) return nullptr;
        const std::optional<Signature> s = signature_at(doc.text(), *c);
        // A word past the last argument (a surplus one) has no parameter to show: LSP 3.17 would
        // read a missing or out-of-range activeParameter as the first one.
        if (!s || !s->active) return nullptr;
        const auto markup = [&](const std::string& md) -> Json {
          if (session.client.signature_markdown) return {{"kind", "markdown"}, {"value", md}};
          return {{"kind", "plaintext"}, {"value", markdown_to_plaintext(md)}};
        };
        Json parameters = Json::array();
        for (std::size_t i = 0; i < s->parameters.size(); ++i) {
          // Offsets only for a client that says it reads them (LSP 3.14); else the text, which
          // is the label's substring there.
          const auto [from, to] = s->parameters[i];
          Json param = {{"label", session.client.signature_label_offsets
                                      ? Json::array({from, to})
                                      : Json(s->label.substr(from, to - from))}};
          if (!s->parameter_docs[i].empty()) param["documentation"] = markup(s->parameter_docs[i]);
          parameters.push_back(std::move(param));
        }
        Json info = {{"label", s->label},
                     {"documentation", markup(s->documentation)},
                     {"parameters", std::move(parameters)}};
        return {{"signatures", Json::array({std::move(info)})},
                {"activeSignature", 0},
                {"activeParameter", *s->active}};
      },
      [](Json& caps) {
        caps["signatureHelpProvider"] = {{"triggerCharacters", Json::array({" "})},
                                         {"retriggerCharacters", Json::array({"\t"})}};
      });
}

}  // namespace mgf::lsp
