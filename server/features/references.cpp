// textDocument/references: every use of a colour, material or vertex name, in every file the
// document's analysis read (includes, and the includer when the document is analysed in its
// context), with or without the definitions (`context.includeDeclaration`). Names are global in
// MGF, so every version of the name counts: a later `K name =` redefines the same name.
#include <set>
#include <tuple>

#include "grammar/model/queries.hpp"
#include "server/features/features.hpp"
#include "server/features/model_query.hpp"

namespace mgf::lsp {

void register_references(MethodTable& table, Session& session) {
  table.add_request(
      "textDocument/references",
      [&session](Json& params, const RequestContext&) -> Json {
        const TextDocumentPositionParams p = parse_text_document_position(params);
        bool with_definitions = false;
        if (const Json* context = member(params, "context"))
          if (const Json* v = member(*context, "includeDeclaration"); v && v->is_boolean())
            with_definitions = v->get<bool>();
        const DocumentModel dm = document_model(session, p.uri);
        const std::optional<analysis::Target> t = target_at(session, dm, p.position);
        Json out = Json::array();
        if (!t || t->kind != analysis::TargetKind::Name) return out;
        const model::Model& m = dm.model();
        // A file read more than once records its uses on every reading: list each place once.
        std::set<std::tuple<model::FileId, std::uint32_t>> seen;
        for (const model::Reference& r : model::references_to(m, t->name, with_definitions))
          if (seen.emplace(r.file, r.offset).second)
            out.push_back(location_json(session, *dm.snapshot, r.at()));
        return out;
      },
      [](Json& caps) { caps["referencesProvider"] = true; });
}

}  // namespace mgf::lsp
