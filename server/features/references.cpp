// textDocument/references: every use of a colour, material or vertex name, in every file the
// document's analysis read (includes, and the includer when the document is analysed in its
// context), with or without the definitions (`context.includeDeclaration`). Names are global in
// MGF, so every version of the name counts: a later `K name =` redefines the same name. And the
// uses the workspace's other scenes make of the definitions found here (a library's material in
// every scene that includes the library: references_elsewhere()).
#include <fmt/format.h>

#include <set>
#include <string>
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
        // A file read more than once records its uses on every reading, and a library is read by
        // this analysis and the other scenes': list each place once.
        std::set<std::tuple<std::string, Json, Json>> seen;
        const auto add = [&](Json location) {
          if (seen.emplace(location["uri"].get<std::string>(), location["range"]["start"]["line"],
                           location["range"]["start"]["character"])
                  .second)
            out.push_back(std::move(location));
        };
        for (const model::Reference& r : model::references_to(m, t->name, with_definitions))
          add(location_json(session, *dm.snapshot, r.at()));
        bool truncated = false;
        for (const ElsewhereReference& e :
             references_elsewhere(session, dm, t->name, with_definitions, truncated))
          add(location_json(session, *e.snapshot, e.reference.at()));
        if (truncated)
          session.out.log(LogLevel::Warning,
                          fmt::format("references: more than {} scenes read the definition; the "
                                      "others are not searched",
                                      kMaxScenesElsewhere));
        return out;
      },
      [](Json& caps) { caps["referencesProvider"] = true; });
}

}  // namespace mgf::lsp
