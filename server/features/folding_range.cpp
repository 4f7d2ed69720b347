// textDocument/foldingRange: the blocks of the document an editor can fold. Objects (`o name` …
// `o`) and transform blocks (`xf …` … `xf`) fold from their opening line to the line before
// their close, so the close stays in view; a definition (`c`/`m`/`v name =`) folds its body
// (definition_body.hpp); runs of two or more comment
// lines fold as comments. Found from the document's current text alone, with the scanner: no
// model is needed, so the answer never waits for an analysis and follows every keystroke.
// Closes without an opening (or in another file) fold nothing.
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "grammar/entities.hpp"
#include "grammar/syntax/scanner.hpp"
#include "server/features/definition_body.hpp"
#include "server/features/features.hpp"

namespace mgf::lsp {
namespace {

using syntax::Entity;

struct Fold {
  std::uint32_t start, end;  // 0-based lines, start < end
  const char* kind;          // "comment", "region", or nullptr
};

// The folds of `text`, in the order their first lines come (an editor nests them by lines).
std::vector<Fold> folds_of(std::string_view text, std::size_t limit) {
  std::vector<Fold> out;
  std::vector<std::uint32_t> objects, transforms;  // opening lines of the blocks still open
  struct Body {
    Entity kind;  // Color, Material or Vertex
    std::uint32_t start, last;
  };
  std::optional<Body> body;  // the definition whose field lines are being read
  std::optional<std::pair<std::uint32_t, std::uint32_t>> comments;  // first and last line
  const auto close_body = [&] {
    if (body && body->last > body->start) out.push_back({body->start, body->last, nullptr});
    body.reset();
  };
  const auto close_comments = [&] {
    if (comments && comments->second > comments->first)
      out.push_back({comments->first, comments->second, "comment"});
    comments.reset();
  };
  const auto block = [&](std::vector<std::uint32_t>& open, std::uint32_t close_line) {
    if (open.empty()) return;
    if (close_line > open.back() + 1) out.push_back({open.back(), close_line - 1, "region"});
    open.pop_back();
  };

  syntax::Scanner scanner(text);
  syntax::LogicalLine line;
  while (scanner.next(line) && out.size() < limit) {
    if (line.blank()) continue;  // blank lines neither end nor extend a body or comment run
    const std::string_view keyword = line.tokens[0].text(text);
    const std::optional<Entity> e = syntax::find_entity(keyword);
    const std::size_t n = line.tokens.size();
    if (e == Entity::Comment || keyword.starts_with('#')) {
      if (comments && comments->second + 1 >= line.first_line)
        comments->second = line.last_line;
      else {
        close_comments();
        comments.emplace(line.first_line, line.last_line);
      }
      continue;
    }
    close_comments();
    const bool defines = n >= 3 && line.tokens[2].text(text) == "=";
    // Field lines extend the definition being read.
    if (body && e && !defines && continues_body(body->kind, *e)) {
      body->last = line.last_line;
      continue;
    }
    close_body();
    if (!e) continue;
    switch (*e) {
      case Entity::Color:
      case Entity::Material:
      case Entity::Vertex:
        if (defines) body = Body{*e, line.first_line, line.last_line};
        break;
      case Entity::Object:
      case Entity::Transform: {  // with words it opens a block, alone it closes one
        std::vector<std::uint32_t>& open = *e == Entity::Object ? objects : transforms;
        if (n > 1)
          open.push_back(line.first_line);
        else
          block(open, line.first_line);
        break;
      }
      default:
        break;
    }
  }
  close_body();
  close_comments();
  std::stable_sort(out.begin(), out.end(),
                   [](const Fold& a, const Fold& b) { return a.start < b.start; });
  if (out.size() > limit) out.resize(limit);
  return out;
}

}  // namespace

void register_folding_range(MethodTable& table, Session& session) {
  table.add_request(
      "textDocument/foldingRange",
      [&session](Json& params, const RequestContext&) -> Json {
        const std::string uri = parse_text_document_uri(params);
        const auto doc = session.documents.find(uri);
        if (doc == session.documents.end())
          throw ResponseError(error_code::kInvalidParams, "document not open: " + uri);
        // The client's limit (VS Code's default is 5,000), else a bound of our own: a mesh of
        // a million vertices would otherwise answer a fold per vertex.
        const std::size_t limit =
            session.client.folding_range_limit ? session.client.folding_range_limit : 20000;
        Json out = Json::array();
        for (const Fold& f : folds_of(doc->second.text(), limit)) {
          Json r = {{"startLine", f.start}, {"endLine", f.end}};
          if (f.kind) r["kind"] = f.kind;
          out.push_back(std::move(r));
        }
        return out;
      },
      [](Json& caps) { caps["foldingRangeProvider"] = true; });
}

}  // namespace mgf::lsp
