// textDocument/definition and textDocument/declaration.
//
// Definition: from a colour, material or vertex name (a definition, a selection, a template, a
// cmix operand, a vertex of a surface) to the `K name =` of the version in effect at that use,
// in whichever file defined it; from an `i` or `ies` path to the start of that file; from a
// closing `o` or `xf` to the word that opened the block. Declaration: for names, the first
// definition of the name (a name redefined later still has one declaration); elsewhere the same
// answer as definition. Both answer from the document's snapshot through its position index.

#include "grammar/model/queries.hpp"
#include "server/features/features.hpp"
#include "server/features/model_query.hpp"

namespace mgf::lsp {
namespace {

Json answer(Session& session, const Json& params, bool declaration) {
  const TextDocumentPositionParams p = parse_text_document_position(params);
  const DocumentModel dm = document_model(session, p.uri);
  const std::optional<analysis::Target> t = target_at(session, dm, p.position);
  if (!t) return nullptr;
  const model::Model& m = dm.model();
  const analysis::Snapshot& snap = *dm.snapshot;
  switch (t->kind) {
    case analysis::TargetKind::Name: {
      const model::Reference& r = t->name;
      const std::optional<model::Site> site =
          declaration ? model::declaration_of(m, r) : model::definition_of(m, r);
      if (!site) return nullptr;
      return location_json(session, snap, *site);
    }
    case analysis::TargetKind::IncludePath: {
      const model::IncludeRecord& inc = m.includes[t->index];
      if (inc.to == model::kNone) return nullptr;
      return file_start_location(uri_of(snap, inc.to));
    }
    case analysis::TargetKind::IesPath: {
      const model::IesRecord& ies = m.ies_files[t->index];
      if (!ies.readable) return nullptr;
      return file_start_location(uri_of_ies(snap, ies.resolved));
    }
    case analysis::TargetKind::TransformClose:
      return location_json(session, snap, m.transforms[t->index].at);
    case analysis::TargetKind::ObjectClose:
      return location_json(session, snap, m.objects[t->index].opened);
    case analysis::TargetKind::TransformOpen:
    case analysis::TargetKind::ObjectOpen:
      return nullptr;
  }
  return nullptr;
}

}  // namespace

void register_definition(MethodTable& table, Session& session) {
  table.add_request(
      "textDocument/definition",
      [&session](Json& params, const RequestContext&) -> Json {
        return answer(session, params, false);
      },
      [](Json& caps) { caps["definitionProvider"] = true; });
  table.add_request(
      "textDocument/declaration",
      [&session](Json& params, const RequestContext&) -> Json {
        return answer(session, params, true);
      },
      [](Json& caps) { caps["declarationProvider"] = true; });
}

}  // namespace mgf::lsp
