// mgf/serverStatus: a read-only snapshot of the session (documents, settings, watched-file events,
// diagnostics scheduling). Tests use it to observe what the server received; people use it to
// see why the server behaves as it does. Advertised under `experimental`.
#include "server/features/diagnostics.hpp"
#include "server/features/features.hpp"

namespace mgf::lsp {

void register_server_status(MethodTable& table, Session& session) {
  table.add_request(
      "mgf/serverStatus",
      [&session](Json&, const RequestContext&) -> Json {
        Json documents = Json::array();
        std::size_t bytes = 0;
        for (const auto& [uri, doc] : session.documents) {
          documents.push_back({{"uri", uri},
                               {"version", doc.version()},
                               {"lines", doc.lines().line_count()},
                               {"bytes", doc.text().size()}});
          bytes += doc.memory_bytes();
        }
        Json recent = Json::array();
        for (const auto& e : session.watched.recent)
          recent.push_back({{"uri", e.uri}, {"type", e.type}});
        return {{"positionEncoding", encoding_name(session.encoding)},
                {"documents", std::move(documents)},
                {"documentMemoryBytes", bytes},
                {"settings",
                 {{"initializationOptions", session.settings.initialization_options},
                  {"pushed", session.settings.pushed},
                  {"pulled", session.settings.pulled},
                  {"pullRequests", session.settings.pull_requests},
                  {"pullResponses", session.settings.pull_responses},
                  {"effective", session.settings.effective()}}},
                {"watchedFiles",
                 {{"registered", session.watched.registered},
                  {"events", session.watched.events},
                  {"recent", std::move(recent)}}},
                {"diagnostics", session.diagnostics->status()}};
      },
      [](Json& caps) { caps["experimental"]["serverStatusRequest"] = "mgf/serverStatus"; });
}

}  // namespace mgf::lsp
