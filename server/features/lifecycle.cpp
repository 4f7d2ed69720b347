// initialize / initialized / shutdown: capability negotiation in both directions.
#include <algorithm>
#include <limits>
#include <string>

#include "server/features/diagnostics.hpp"
#include "server/features/features.hpp"
#include "server/protocol/position_encoding.hpp"

namespace mgf::lsp {
namespace {

ClientFeatures read_client_features(const Json& caps) {
  ClientFeatures f;
  f.related_information = flag(caps, {"textDocument", "publishDiagnostics", "relatedInformation"});
  f.code_description = flag(caps, {"textDocument", "publishDiagnostics", "codeDescriptionSupport"});
  if (const Json* formats = member_path(caps, {"textDocument", "hover", "contentFormat"});
      formats && formats->is_array()) {
    f.hover_markdown = false;
    for (const Json& fmt : *formats) f.hover_markdown |= fmt == "markdown";
  }
  f.hierarchical_symbols =
      flag(caps, {"textDocument", "documentSymbol", "hierarchicalDocumentSymbolSupport"});
  f.completion_snippets =
      flag(caps, {"textDocument", "completion", "completionItem", "snippetSupport"});
  const auto has_markdown = [&](std::initializer_list<std::string_view> path) {
    const Json* formats = member_path(caps, path);
    if (!formats || !formats->is_array()) return false;
    for (const Json& fmt : *formats)
      if (fmt == "markdown") return true;
    return false;
  };
  f.completion_markdown =
      has_markdown({"textDocument", "completion", "completionItem", "documentationFormat"});
  f.signature_markdown = has_markdown(
      {"textDocument", "signatureHelp", "signatureInformation", "documentationFormat"});
  f.signature_label_offsets = flag(caps, {"textDocument", "signatureHelp", "signatureInformation",
                                          "parameterInformation", "labelOffsetSupport"});
  const auto kinds = [&](std::initializer_list<std::string_view> path) {
    KindSet set;
    if (const Json* listed = member_path(caps, path); listed && listed->is_array()) {
      set.supported.reset();
      for (const Json& k : *listed)
        if (k.is_number_unsigned() && k.get<std::uint64_t>() < 32)
          set.supported.set(k.get<std::size_t>());
    }
    return set;
  };
  f.document_symbol_kinds = kinds({"textDocument", "documentSymbol", "symbolKind", "valueSet"});
  f.workspace_symbol_kinds = kinds({"workspace", "symbol", "symbolKind", "valueSet"});
  f.completion_kinds = kinds({"textDocument", "completion", "completionItemKind", "valueSet"});
  f.code_action_literals =
      member_path(caps, {"textDocument", "codeAction", "codeActionLiteralSupport"}) != nullptr;
  f.prepare_rename = flag(caps, {"textDocument", "rename", "prepareSupport"});
  f.configuration_pull = flag(caps, {"workspace", "configuration"});
  f.watched_files_registration =
      flag(caps, {"workspace", "didChangeWatchedFiles", "dynamicRegistration"});
  if (const Json* limit = member_path(caps, {"textDocument", "foldingRange", "rangeLimit"});
      limit && limit->is_number_unsigned() && limit->get<std::uint64_t>() > 0)
    f.folding_range_limit =
        static_cast<std::size_t>(std::min<std::uint64_t>(limit->get<std::uint64_t>(), 1u << 20));
  return f;
}

}  // namespace

void register_lifecycle(MethodTable& table, Session& session, ServerIdentity identity) {
  table.add_request(
      "initialize", [&table, &session, identity](Json& params, const RequestContext&) -> Json {
        if (!params.is_object())
          throw InvalidParamsError("'initialize' needs an object of parameters");
        static const Json kNoCapabilities = Json::object();
        const Json* caps = member(params, "capabilities");
        if (caps && !caps->is_object())
          throw InvalidParamsError("'capabilities' must be an object");
        if (!caps) caps = &kNoCapabilities;
        session.client = read_client_features(*caps);
        if (const Json* info = member(params, "clientInfo"))
          if (const Json* name = member(*info, "name"); name && name->is_string())
            session.client.name = name->get<std::string>();
        session.encoding = negotiate_position_encoding(*caps);
        if (const Json* pid = member(params, "processId");
            pid && pid->is_number_integer() && pid->get<long long>() > 0 &&
            pid->get<long long>() <= std::numeric_limits<int>::max())
          session.client_process = static_cast<long>(pid->get<long long>());
        // Workspace folders (where includers of a document are looked for): the folders, else
        // the deprecated rootUri, else rootPath.
        std::vector<std::string> roots;
        if (const Json* folders = member(params, "workspaceFolders");
            folders && folders->is_array())
          for (const Json& f : *folders)
            if (const Json* uri = member(f, "uri"); uri && uri->is_string())
              if (std::string p = uri_to_path(uri->get<std::string>()); !p.empty())
                roots.push_back(std::move(p));
        if (roots.empty())
          if (const Json* uri = member(params, "rootUri"); uri && uri->is_string())
            if (std::string p = uri_to_path(uri->get<std::string>()); !p.empty())
              roots.push_back(std::move(p));
        if (roots.empty())
          if (const Json* path = member(params, "rootPath");
              path && path->is_string() && !path->get<std::string>().empty())
            roots.push_back(path->get<std::string>());
        session.diagnostics->set_workspace_roots(std::move(roots));
        if (const Json* options = member(params, "initializationOptions"))
          session.settings.initialization_options = *options;
        session.diagnostics->configure(session.settings.effective());
        session.out.set_client_logging(true);

        Json capabilities = table.capabilities();
        capabilities["positionEncoding"] = encoding_name(session.encoding);
        return {{"capabilities", std::move(capabilities)},
                {"serverInfo", {{"name", identity.name}, {"version", identity.version}}}};
      });

  table.add_notification("initialized", [&session](Json&) {
    session.out.log(
        LogLevel::Info,
        "initialized" +
            (session.client.name.empty() ? std::string() : " by " + session.client.name) +
            ", position encoding " + std::string(encoding_name(session.encoding)));
    pull_configuration(session);
    register_file_watchers(session);
  });

  table.add_request("shutdown", [](Json&, const RequestContext&) -> Json { return nullptr; });
}

}  // namespace mgf::lsp
