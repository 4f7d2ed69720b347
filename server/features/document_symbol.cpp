// textDocument/documentSymbol: the outline of the document. Objects (`o name` … `o`) and
// transform blocks (`xf …` … `xf`) are containers spanning their block; colour, material and
// vertex definitions are leaves spanning their field lines, `i` includes leaves on their line.
// Containment comes from the positions, so a definition inside an object is its child. Hierarchical
// DocumentSymbol[] when the client supports it, else SymbolInformation[] with the enclosing symbol
// as containerName.
#include <algorithm>
#include <string>
#include <vector>

#include "grammar/syntax/scanner.hpp"
#include "server/features/definition_body.hpp"
#include "server/features/features.hpp"
#include "server/features/model_query.hpp"

namespace mgf::lsp {
namespace {

// SymbolKind values (LSP 3.17); those of names and objects are model_query.hpp's.
constexpr int kFile = 1, kNamespace = 3, kObject = kObjectSymbolKind;
// An outline of a million vertices helps nobody and costs the client dearly.
constexpr std::size_t kMaxSymbols = 20000;
// Nesting levels of the outline (each takes two of the reply's JSON).
constexpr std::size_t kMaxDepth = 100;

struct Item {
  std::string name;
  std::string detail;
  int kind;
  Position start, end;
  model::Site selection;
  std::vector<std::size_t> children;
  bool definition = false;  // a c/m/v definition: its range takes its body (definition_body.hpp)
};

Position line_end(std::string_view text, const model::Site& s) {
  std::size_t end = text.find_first_of("\r\n", s.offset);
  if (end == std::string_view::npos) end = text.size();
  const auto e = static_cast<std::uint32_t>(end);
  return {s.line, e - (s.offset - s.column), e};
}

Position word_end(const model::Site& s) {
  return {s.line, s.column + s.length, s.offset + s.length};
}

// The outline in the document's current positions (a snapshot reused after a layout edit has
// the model's positions mapped; line starts and ends are those of the current text).
std::vector<Item> collect(const DocumentModel& dm) {
  const model::Model& m = dm.model();
  const analysis::Snapshot& snap = *dm.snapshot;
  const model::FileId file = dm.file();
  const std::string_view model_text = m.files[file].text;
  const std::string_view text = dm.document->text();
  const LineTable& lines = dm.document->lines();
  const std::uint32_t last = lines.line_count() - 1;
  const auto size = static_cast<std::uint32_t>(text.size());
  const Position end_of_text{last, size - std::min(size, lines.line_start(last)), size};
  const auto now = [&](const model::Site& s) {
    const Position p = snap.to_current(file, Position{s.line, s.column, s.offset});
    return model::Site{s.file, p.offset, p.line, p.column, s.length};
  };
  // Where the logical line of a site starts: its physical line, or an earlier one where `\`
  // line ends join them (`c \` above ` red =`).
  const auto line_start = [&](const model::Site& s) {
    std::uint32_t line = s.line;
    while (line > 0) {
      const std::uint32_t end = lines.content_end(text, line - 1);
      if (end == 0 || end <= lines.line_start(line - 1) || text[end - 1] != '\\') break;
      --line;
    }
    return Position{line, 0, lines.line_start(line)};
  };
  const auto block_end = [&](const model::Site& closed) {
    return closed.valid() && closed.file == file ? word_end(now(closed)) : end_of_text;
  };

  std::vector<Item> items;
  for (const model::ObjectNode& o : m.objects)
    if (o.opened.file == file) {
      const model::Site at = now(o.opened);
      items.push_back(
          {std::string(o.name), "object", kObject, line_start(at), block_end(o.closed), at, {}});
    }
  for (const model::TransformRecord& x : m.transforms)
    if (x.at.file == file && model_text.substr(x.at.offset, x.at.length) == "xf") {
      const model::Site at = now(x.at);
      items.push_back({"xf " + transform_words_now(dm, m, x),
                       "transform",
                       kNamespace,
                       {at.line, at.column, at.offset},
                       block_end(x.closed),
                       at,
                       {}});
    }
  // A name used but never defined has an unknown version at its first use, for cascade control;
  // that use is no definition. A definition that failed (`c q = undefined`) still is one.
  // Read with the scanner from the name's physical line: the word after the name is `=`.
  syntax::Scanner scanner(model_text);
  const auto written_as_definition = [&](const model::Site& s) {
    scanner.seek(s.offset - s.column, s.line);
    syntax::LogicalLine l;
    if (!scanner.next(l)) return false;
    for (std::size_t i = 0; i + 1 < l.tokens.size(); ++i)
      if (l.tokens[i].offset == s.offset) return l.tokens[i + 1].text(model_text) == "=";
    return false;
  };
  for (const model::Version& v : m.versions)
    if (v.defined.file == file && !v.preloaded &&
        (!v.unknown || written_as_definition(v.defined))) {
      const model::Site at = now(v.defined);
      items.push_back({std::string(model_text.substr(v.defined.offset, v.defined.length)),
                       std::string(model::kind_noun(v.kind)),
                       symbol_kind(v.kind),
                       line_start(at),
                       line_end(text, at),
                       at,
                       {},
                       true});
    }
  for (const model::IncludeRecord& inc : m.includes)
    if (inc.at.file == file) {
      const model::Site at = now(inc.at);
      items.push_back({std::string(model_text.substr(inc.at.offset, inc.at.length)),
                       inc.to != model::kNone      ? "include"
                       : !inc.not_followed.empty() ? "include (not followed)"
                                                   : "include (not found)",
                       kFile,
                       line_start(at),
                       line_end(text, at),
                       at,
                       {}});
    }
  // Outer blocks before what they contain; a file read twice records each place once.
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    if (a.start.offset != b.start.offset) return a.start.offset < b.start.offset;
    if (a.end.offset != b.end.offset) return a.end.offset > b.end.offset;
    return a.selection.offset < b.selection.offset;
  });
  items.erase(std::unique(items.begin(), items.end(),
                          [](const Item& a, const Item& b) {
                            return a.selection.offset == b.selection.offset && a.kind == b.kind;
                          }),
              items.end());
  if (items.size() > kMaxSymbols) items.resize(kMaxSymbols);
  // A definition's range covers its field lines, so that breadcrumbs and the outline follow the
  // cursor into them (only for the symbols kept: a mesh has a definition per vertex).
  for (Item& it : items)
    if (it.definition) {
      const std::uint32_t end = definition_body_end(text, it.start.offset, it.start.line);
      if (end > it.end.offset) {
        const std::uint32_t line = lines.line_of(end);
        it.end = {line, end - lines.line_start(line), end};
      }
    }
  return items;
}

}  // namespace

void register_document_symbol(MethodTable& table, Session& session) {
  table.add_request(
      "textDocument/documentSymbol",
      [&session](Json& params, const RequestContext&) -> Json {
        const DocumentModel dm = document_model(session, parse_text_document_uri(params));
        Json out = Json::array();
        if (!dm.has_model()) return out;
        std::vector<Item> items = collect(dm);
        // Nest by containment: a stack of the open containers, innermost last.
        std::vector<std::size_t> roots, open;
        std::vector<std::size_t> parent(items.size(), SIZE_MAX);
        for (std::size_t i = 0; i < items.size(); ++i) {
          while (!open.empty() && items[open.back()].end.offset <= items[i].start.offset)
            open.pop_back();
          if (open.empty()) {
            roots.push_back(i);
          } else {
            parent[i] = open.back();
            items[open.back()].children.push_back(i);
            // Overlapping `o` and `xf` scopes (an error of their own) do not nest: the child is
            // cut at its parent's end, so that the outline stays a tree, as clients expect.
            if (items[i].end.offset > items[open.back()].end.offset)
              items[i].end = items[open.back()].end;
          }
          // Beyond kMaxDepth a block is a leaf, and what it holds joins the block at that depth:
          // the reply's JSON stays within the nesting that clients' parsers take (Neovim's stops
          // at 1,000 levels, found by stress test: 600 nested objects made 1,203).
          if ((items[i].kind == kObject || items[i].kind == kNamespace) && open.size() < kMaxDepth)
            open.push_back(i);
        }
        const auto range = [&](const Position& a, const Position& b) {
          return to_json(dm.document->client_range({a, b}, session.encoding));
        };
        if (!session.client.hierarchical_symbols) {
          for (std::size_t i = 0; i < items.size(); ++i) {
            Json s = {
                {"name", items[i].name},
                {"kind", client_symbol_kind(session.client.document_symbol_kinds, items[i].kind)},
                {"location",
                 {{"uri", dm.document->uri()}, {"range", range(items[i].start, items[i].end)}}}};
            if (parent[i] != SIZE_MAX) s["containerName"] = items[parent[i]].name;
            out.push_back(std::move(s));
          }
          return out;
        }
        // Children are emitted before their parents (they come later in `items`), so each
        // symbol's JSON is complete when its parent takes it.
        std::vector<Json> built(items.size());
        for (std::size_t i = items.size(); i-- > 0;) {
          const Item& it = items[i];
          Json s = {{"name", it.name},
                    {"detail", it.detail},
                    {"kind", client_symbol_kind(session.client.document_symbol_kinds, it.kind)},
                    {"range", range(it.start, it.end)},
                    {"selectionRange",
                     range({it.selection.line, it.selection.column, it.selection.offset},
                           word_end(it.selection))}};
          if (!it.children.empty()) {
            Json children = Json::array();
            for (const std::size_t c : it.children) children.push_back(std::move(built[c]));
            s["children"] = std::move(children);
          }
          built[i] = std::move(s);
        }
        for (const std::size_t r : roots) out.push_back(std::move(built[r]));
        return out;
      },
      [](Json& caps) { caps["documentSymbolProvider"] = true; });
}

}  // namespace mgf::lsp
