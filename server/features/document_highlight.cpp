// textDocument/documentHighlight: in the document only, the definitions of the name under the
// cursor as Write (3) and its other uses as Read (2); on a block's opening `xf`, its opening `o`
// or object name, or its closing `o` / `xf`, the pair of words that open and close it, as Text
// (1).
#include <set>

#include "grammar/model/queries.hpp"
#include "server/features/features.hpp"
#include "server/features/model_query.hpp"

namespace mgf::lsp {
namespace {

constexpr int kText = 1, kRead = 2, kWrite = 3;

}  // namespace

void register_document_highlight(MethodTable& table, Session& session) {
  table.add_request(
      "textDocument/documentHighlight",
      [&session](Json& params, const RequestContext&) -> Json {
        const TextDocumentPositionParams p = parse_text_document_position(params);
        const DocumentModel dm = document_model(session, p.uri);
        const std::optional<analysis::Target> t = target_at(session, dm, p.position);
        Json out = Json::array();
        if (!t) return out;
        const model::Model& m = dm.model();
        const auto add = [&](const model::Site& s, int kind) {
          if (s.valid() && s.file == dm.file())
            out.push_back({{"range", to_json(client_range_of(*dm.snapshot, s.file, s.range(),
                                                             session.encoding))},
                           {"kind", kind}});
        };
        switch (t->kind) {
          case analysis::TargetKind::Name: {
            std::set<std::uint32_t> seen;
            for (const model::Reference& r : model::references_to(m, t->name, true))
              if (r.file == dm.file() && seen.insert(r.offset).second)
                add(r.at(), r.role == model::Role::Define ? kWrite : kRead);
            break;
          }
          case analysis::TargetKind::TransformOpen:
          case analysis::TargetKind::TransformClose:
            add(m.transforms[t->index].at, kText);
            add(m.transforms[t->index].closed, kText);
            break;
          case analysis::TargetKind::ObjectClose:
          case analysis::TargetKind::ObjectOpen:
            add(m.objects[t->index].opened, kText);
            add(m.objects[t->index].closed, kText);
            break;
          case analysis::TargetKind::IncludePath:
          case analysis::TargetKind::IesPath:
            break;
        }
        return out;
      },
      [](Json& caps) { caps["documentHighlightProvider"] = true; });
}

}  // namespace mgf::lsp
