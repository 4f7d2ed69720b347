// textDocument/documentLink: the path of every `i` and `ies` line of the document that names a
// file the analysis could read, linked to that file (the open buffer's URI when it is open),
// with the resolved path as the tooltip. Paths that could not be read get no link: their
// diagnostic says why.
#include <algorithm>
#include <filesystem>
#include <utility>
#include <vector>

#include "server/features/features.hpp"
#include "server/features/model_query.hpp"

namespace mgf::lsp {

void register_document_link(MethodTable& table, Session& session) {
  table.add_request(
      "textDocument/documentLink",
      [&session](Json& params, const RequestContext&) -> Json {
        const DocumentModel dm = document_model(session, parse_text_document_uri(params));
        if (!dm.has_model()) return Json::array();
        std::vector<std::pair<std::uint32_t, Json>> links;  // by offset, to sort `i` and `ies`
        const model::Model& m = dm.model();
        const analysis::Snapshot& snap = *dm.snapshot;
        const auto link = [&](const model::Site& at, std::string target, const std::string& path) {
          links.emplace_back(
              at.offset,
              Json{{"range", to_json(client_range_of(snap, at.file, at.range(), session.encoding))},
                   {"target", std::move(target)},
                   {"tooltip", "Open " + path}});
        };
        const auto normal = [](const std::string& p) {
          return std::filesystem::path(p).lexically_normal().string();
        };
        // Records are kept once per line, however often the file is read.
        for (const model::IncludeRecord& inc : m.includes)
          if (inc.at.file == dm.file() && inc.to != model::kNone)
            link(inc.at, uri_of(snap, inc.to), normal(m.files[inc.to].path));
        for (const model::IesRecord& ies : m.ies_files)
          if (ies.at.file == dm.file() && ies.readable)
            link(ies.at, uri_of_ies(snap, ies.resolved), normal(ies.resolved));
        std::stable_sort(links.begin(), links.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
        Json out = Json::array();
        for (auto& [offset, l] : links) out.push_back(std::move(l));
        return out;
      },
      [](Json& caps) {
        caps["documentLinkProvider"] = Json{{"resolveProvider", false}};
      });
}

}  // namespace mgf::lsp
