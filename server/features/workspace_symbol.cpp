// workspace/symbol: the colours, materials, vertices and objects that the workspace's files
// define, found by name. The workspace index (analysis/includers.hpp) records every `.mgf` file's
// definitions when it scans the workspace folders for includes; open documents are read from
// their buffers instead, so unsaved definitions are found and stale ones are not. Matching is
// case-insensitive: exact names first, then prefixes, substrings, and names holding the query's
// characters in order; at most kMaxResults, best first.
#include <algorithm>
#include <filesystem>
#include <map>
#include <tuple>

#include "server/analysis/analysis.hpp"
#include "server/features/diagnostics.hpp"
#include "server/features/features.hpp"
#include "server/features/model_query.hpp"

namespace mgf::lsp {
namespace {

using Definition = analysis::IncluderIndex::Definition;
constexpr std::size_t kMaxResults = 500;

char lower(char c) {
  return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}

// 0 exact, 1 prefix, 2 substring, 3 subsequence (case-insensitive); nullopt: no match.
std::optional<int> match(std::string_view name, std::string_view query) {
  if (query.empty()) return 3;
  std::string n(name), q(query);
  std::transform(n.begin(), n.end(), n.begin(), lower);
  std::transform(q.begin(), q.end(), q.begin(), lower);
  if (n == q) return 0;
  if (n.starts_with(q)) return 1;
  if (n.find(q) != std::string::npos) return 2;
  std::size_t at = 0;
  for (char c : n)
    if (at < q.size() && c == q[at]) ++at;
  if (at == q.size()) return 3;
  return std::nullopt;
}

int kind_of(char keyword) {
  switch (keyword) {
    case 'c':
      return symbol_kind(model::NameKind::Color);
    case 'm':
      return symbol_kind(model::NameKind::Material);
    case 'v':
      return symbol_kind(model::NameKind::Vertex);
    default:
      return kObjectSymbolKind;
  }
}

Json search(Session& session, const Json& params) {
  const std::string query = optional_string(params, "query").value_or("");
  // URI -> (container shown, definitions): the index's files, then the open buffers over them.
  std::map<std::string, std::pair<std::string, std::vector<Definition>>> files;
  for (const auto& [path, defs] : session.diagnostics->workspace_index().definitions())
    files[analysis::path_to_uri(path)] = {std::filesystem::path(path).filename().string(), defs};
  for (const auto& [uri, doc] : session.documents) {
    const std::string path = uri_to_path(uri);
    const std::string shown = path.empty() ? uri : std::filesystem::path(path).filename().string();
    // The index names a file by its path's URI; an open document may spell its URI otherwise.
    if (!path.empty()) files.erase(analysis::path_to_uri(path));
    files[uri] = {shown, analysis::IncluderIndex::definitions_in(doc.text())};
  }
  std::vector<
      std::tuple<int, std::size_t, const Definition*, const std::string*, const std::string*>>
      found;
  for (const auto& [uri, entry] : files)
    for (const Definition& d : entry.second)
      if (const std::optional<int> score = match(d.name, query))
        found.emplace_back(*score, d.name.size(), &d, &uri, &entry.first);
  const std::size_t n = std::min(found.size(), kMaxResults);
  std::partial_sort(found.begin(), found.begin() + static_cast<std::ptrdiff_t>(n), found.end(),
                    [](const auto& a, const auto& b) {
                      return std::tie(std::get<0>(a), std::get<1>(a), std::get<2>(a)->name,
                                      *std::get<3>(a), std::get<2>(a)->line) <
                             std::tie(std::get<0>(b), std::get<1>(b), std::get<2>(b)->name,
                                      *std::get<3>(b), std::get<2>(b)->line);
                    });
  const bool utf8 = session.encoding == PositionEncoding::Utf8;
  Json out = Json::array();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& [score, size, d, uri, shown] = found[i];
    const std::uint32_t column = utf8 ? d->column8 : d->column16;
    const std::uint32_t length = utf8 ? d->length8 : d->length16;
    const ClientRange range{{d->line, column}, {d->line, column + length}};
    out.push_back(
        {{"name", d->name},
         {"kind", client_symbol_kind(session.client.workspace_symbol_kinds, kind_of(d->keyword))},
         {"location", {{"uri", *uri}, {"range", to_json(range)}}},
         {"containerName", *shown}});
  }
  return out;
}

}  // namespace

void register_workspace_symbol(MethodTable& table, Session& session) {
  table.add_request(
      "workspace/symbol",
      [&session](Json& params, const RequestContext&) -> Json { return search(session, params); },
      [](Json& caps) { caps["workspaceSymbolProvider"] = true; });
}

}  // namespace mgf::lsp
