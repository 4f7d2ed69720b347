// workspace/didChangeWatchedFiles: MGF files on disk can be included by open documents, and the
// linter's configuration file can change, so both are watched (registered dynamically after
// `initialized`, the only way LSP offers). Events are recorded and every open document is
// re-analysed after its debounce; the context model will narrow that to the documents whose
// include graph contains the changed file.
#include "server/features/diagnostics.hpp"
#include "server/features/features.hpp"

namespace mgf::lsp {

// The config file is the linter's: `.mgflint.json` / `.mgflint.jsonc` is its provisional name
// (anchors-lsp.md §3.3); change it here when the linter settles on one.
// Besides `.mgf`, the suffixes included and photometry files usually have (`.inc` is the one
// the specification suggests; `ies` files and their TILT= files); a file of another name that a
// document reads is still checked for changes at its next analysis (Snapshot::disk_inputs).
constexpr const char* kWatchedGlobs[] = {"**/*.mgf",         "**/*.inc",         "**/*.ies",
                                         "**/*.IES",         "**/*.tlt",         "**/*.TLT",
                                         "**/.mgflint.json", "**/.mgflint.jsonc"};

void register_file_watchers(Session& session) {
  if (!session.client.watched_files_registration) return;
  Json watchers = Json::array();
  for (const char* glob : kWatchedGlobs) watchers.push_back({{"globPattern", glob}});
  const Json registration = {{"id", "mgfls/watched-files"},
                             {"method", "workspace/didChangeWatchedFiles"},
                             {"registerOptions", {{"watchers", std::move(watchers)}}}};
  session.out.request("client/registerCapability", {{"registrations", {registration}}},
                      [&session](bool ok, const Json& result) {
                        session.watched.registered = ok;
                        if (!ok)
                          session.out.log(LogLevel::Warning,
                                          "file watcher registration refused: " + result.dump());
                      });
}

void register_watched_files(MethodTable& table, Session& session) {
  table.add_notification("workspace/didChangeWatchedFiles", [&session](Json& params) {
    const Json& changes = require_member(params, "changes");
    if (!changes.is_array()) throw InvalidParamsError("'changes' must be an array");
    for (const Json& c : changes) {
      WatchedFileEvent e{require_string(c, "uri"), static_cast<int>(require_int(c, "type"))};
      ++session.watched.events;
      session.watched.recent.push_back(std::move(e));
      if (session.watched.recent.size() > WatchedFiles::kRecent) session.watched.recent.pop_front();
    }
    if (!changes.empty()) session.diagnostics->workspace_files_changed();
  });
}

}  // namespace mgf::lsp
