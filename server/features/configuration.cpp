// Configuration plumbing: initializationOptions (read in lifecycle.cpp), the
// workspace/configuration pull of section "mgf", and workspace/didChangeConfiguration pushes. What
// arrives is stored as is (Settings), and what is in effect is their merge (Settings::effective),
// which DiagnosticsScheduler::configure() reads: the debounce bounds, the rule documentation
// link, the includer contexts, and the linter's options (analysis::client_settings_from()).
#include "server/features/diagnostics.hpp"
#include "server/features/features.hpp"

namespace mgf::lsp {
namespace {

constexpr const char* kSection = "mgf";

void settings_changed(Session& session) {
  session.diagnostics->configure(session.settings.effective());
  session.diagnostics->invalidate_all();
}

}  // namespace

void pull_configuration(Session& session) {
  if (!session.client.configuration_pull) return;
  // (Found by review: 2,000 changes left 2,000 pulls unanswered, and answers applied in the
  // order they arrived, an older one last.)
  if (session.settings.pull_in_flight) {
    session.settings.pull_again = true;
    return;
  }
  session.settings.pull_in_flight = true;
  ++session.settings.pull_requests;
  session.out.request("workspace/configuration", {{"items", {{{"section", kSection}}}}},
                      [&session](bool ok, const Json& result) {
                        session.settings.pull_in_flight = false;
                        if (!ok || !result.is_array() || result.empty()) {
                          session.out.log(LogLevel::Warning,
                                          "workspace/configuration failed: " + result.dump());
                        } else {
                          ++session.settings.pull_responses;
                          // A client without settings for the section answers null.
                          session.settings.pulled = result[0].is_object() ? result[0] : Json();
                          settings_changed(session);
                        }
                        if (session.settings.pull_again) {
                          session.settings.pull_again = false;
                          pull_configuration(session);
                        }
                      });
}

void register_configuration(MethodTable& table, Session& session) {
  table.add_notification("workspace/didChangeConfiguration", [&session](Json& params) {
    // VS Code-style clients push {"mgf": {...}}; others push the section itself; pull-model
    // clients push null and expect us to ask.
    if (const Json* settings = member(params, "settings"); settings && settings->is_object()) {
      const Json* section = member(*settings, kSection);
      session.settings.pushed = section && section->is_object() ? *section : *settings;
      settings_changed(session);
    }
    pull_configuration(session);
  });
}

}  // namespace mgf::lsp
