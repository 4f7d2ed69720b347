// textDocument/prepareRename and textDocument/rename for colour, material and vertex names.
// A name is global in MGF (a later `K name =` redefines the same name), so a rename changes every
// definition and use of the name in every file the document's analysis read: its includes, the
// includer it is analysed through, and preloaded libraries; and the uses the workspace's other
// scenes make of those definitions (every scene that includes the library). Refused, with the
// reason, for a position on no name, a name nothing defines, a new name that is not an MGF name,
// and a new name already in use by the same kind (the two would merge and change the scene's
// meaning).
#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <string_view>
#include <tuple>
#include <vector>

#include "grammar/model/queries.hpp"
#include "grammar/quoted.hpp"
#include "grammar/syntax/argument_checks.hpp"
#include "grammar/syntax/lexical.hpp"
#include "grammar/syntax/line_check.hpp"
#include "grammar/syntax/scanner.hpp"
#include "server/features/features.hpp"
#include "server/features/model_query.hpp"

namespace mgf::lsp {
namespace {

struct Renamable {
  DocumentModel dm;
  model::Reference name;
  std::string_view spelling;
};

// The defined name at the request's position, or a RequestFailed error saying why there is none.
Renamable renamable_at(Session& session, const Json& params) {
  const TextDocumentPositionParams p = parse_text_document_position(params);
  Renamable out{document_model(session, p.uri, /*for_edits=*/true), {}, {}};
  const std::optional<analysis::Target> t = target_at(session, out.dm, p.position);
  if (!t || t->kind != analysis::TargetKind::Name)
    throw ResponseError(error_code::kRequestFailed,
                        "only colour, material and vertex names can be renamed");
  const model::Model& m = out.dm.model();
  out.name = t->name;
  out.spelling = m.files[t->name.file].text.substr(t->name.offset, t->name.length);
  if (!model::definition_of(m, t->name) && !model::declaration_of(m, t->name))
    throw ResponseError(error_code::kRequestFailed,
                        fmt::format("{} {} is not defined: there is nothing to rename",
                                    model::kind_noun(t->name.kind), mgf::quoted(out.spelling)));
  return out;
}

Json prepare(Session& session, const Json& params) {
  const Renamable r = renamable_at(session, params);
  const analysis::Snapshot& snap = *r.dm.snapshot;
  return {
      {"range", to_json(client_range_of(snap, r.name.file, r.name.at().range(), session.encoding))},
      {"placeholder", r.spelling}};
}

Json rename(Session& session, const Json& params) {
  const std::string new_name = require_string(params, "newName");
  const Renamable r = renamable_at(session, params);
  const model::Model& m = r.dm.model();
  if (!syntax::is_name(new_name)) {
    const std::string_view why = syntax::name_problem(new_name);
    throw ResponseError(error_code::kRequestFailed,
                        fmt::format("{} is not an MGF name{}{}", mgf::quoted(new_name),
                                    why.empty() ? "" : ": ", why));
  }
  if (new_name == r.spelling) return {{"changes", Json::object()}};
  // A rename must not make a finding of its own: names with a leading underscore are reserved
  // (MGF207), unless the name had one already.
  if (new_name.starts_with('_') && !r.spelling.starts_with('_'))
    throw ResponseError(error_code::kRequestFailed,
                        fmt::format("{} starts with an underscore, which the specification "
                                    "reserves for the parser's own names (MGF207)",
                                    mgf::quoted(new_name)));
  // The new name must be free in this analysis and in every other scene the rename edits: a
  // scene that defines or uses it would have its uses of the old name merged into it (found by
  // review: renaming a library's `paint` to a `coat` that only an includer defines).
  const auto refuse_if_taken = [&](const model::Model& in) {
    const std::uint32_t other = in.find_symbol(r.name.kind, new_name);
    if (other == model::kNone) return;
    const model::Symbol& s = in.symbols[other];
    std::string where;
    for (std::uint32_t v = s.latest; v != model::kNone; v = in.versions[v].previous)
      if (!in.versions[v].unknown && in.versions[v].defined.valid()) {
        const model::Site& d = in.versions[v].defined;
        where = fmt::format(" ({}:{})", file_name(in.files[d.file].path), d.line + 1);
      }
    throw ResponseError(error_code::kRequestFailed,
                        fmt::format("a {} named {} already exists{}: renaming {} would merge the "
                                    "two",
                                    model::kind_noun(r.name.kind), mgf::quoted(new_name), where,
                                    mgf::quoted(r.spelling)));
  };
  refuse_if_taken(m);
  std::map<std::string, Json> by_uri;
  // A longer name must not take a logical line past what Radiance's parser reads (MGF107): the
  // offsets edited in each file, measured afterwards against the file's logical lines as the
  // scanner splits them (one pass per file, and only when the name grows).
  const bool grows = new_name.size() > r.spelling.size();
  struct EditedFile {
    std::string_view text;
    std::string path;
    std::vector<std::uint32_t> offsets;
  };
  std::map<std::string, EditedFile> edited;  // by uri
  // A file read more than once records its words on every reading, and a library is read by this
  // analysis and the other scenes': edit each word once.
  std::set<std::tuple<std::string, std::uint32_t, std::uint32_t>> seen;
  const auto edit = [&](const analysis::Snapshot& snap, const model::Reference& x) {
    const std::string uri = uri_of(snap, x.file);
    const ClientRange range = client_range_of(snap, x.file, x.at().range(), session.encoding);
    if (!seen.emplace(uri, range.start.line, range.start.character).second) return;
    if (grows) {
      EditedFile& e = edited[uri];
      e.text = snap.model->files[x.file].text;
      e.path = snap.model->files[x.file].path;
      e.offsets.push_back(x.offset);
    }
    Json& edits = by_uri[uri];
    if (edits.is_null()) edits = Json::array();
    edits.push_back({{"range", to_json(range)}, {"newText", new_name}});
  };
  for (const model::Reference& x : model::references_to(m, r.name, true)) edit(*r.dm.snapshot, x);
  // The uses the workspace's other scenes make of these definitions, so that no scene is left
  // using the old name.
  bool truncated = false;
  const std::vector<ElsewhereReference> elsewhere =
      references_elsewhere(session, r.dm, r.name, true, truncated);
  if (truncated)
    throw ResponseError(error_code::kRequestFailed,
                        fmt::format("more than {} scenes read {}: a rename would miss some of "
                                    "them",
                                    kMaxScenesElsewhere, mgf::quoted(r.spelling)));
  std::set<const model::Model*> checked{&m};
  for (const ElsewhereReference& e : elsewhere)
    if (checked.insert(e.snapshot->model.get()).second) refuse_if_taken(*e.snapshot->model);
  for (const ElsewhereReference& e : elsewhere) edit(*e.snapshot, e.reference);
  for (auto& [uri, e] : edited) {
    std::sort(e.offsets.begin(), e.offsets.end());
    syntax::Scanner scanner(e.text);
    syntax::LogicalLine line;
    auto next = e.offsets.begin();
    while (next != e.offsets.end() && scanner.next(line)) {
      std::uint64_t count = 0;
      for (; next != e.offsets.end() && *next < line.next; ++next) ++count;
      if (line.byte_length() + count * (new_name.size() - r.spelling.size()) >
          syntax::kReferenceMaxLineBytes)
        throw ResponseError(error_code::kRequestFailed,
                            fmt::format("{} would make line {} of {} longer than the {} bytes "
                                        "Radiance's parser reads (MGF107)",
                                        mgf::quoted(new_name), line.first_line + 1,
                                        file_name(e.path), syntax::kReferenceMaxLineBytes));
    }
  }
  Json changes = Json::object();
  for (auto& [uri, edits] : by_uri) changes[uri] = std::move(edits);
  return {{"changes", std::move(changes)}};
}

}  // namespace

void register_rename(MethodTable& table, Session& session) {
  table.add_request(
      "textDocument/prepareRename",
      [&session](Json& params, const RequestContext&) -> Json { return prepare(session, params); },
      nullptr);
  table.add_request(
      "textDocument/rename",
      [&session](Json& params, const RequestContext&) -> Json { return rename(session, params); },
      [&session](Json& caps) {
        // RenameOptions only for clients that said they send prepareRename.
        caps["renameProvider"] =
            session.client.prepare_rename ? Json{{"prepareProvider", true}} : Json(true);
      });
}

}  // namespace mgf::lsp
