// Registration of every LSP feature into the method table, one function per feature file. The
// server calls them once, in this order, before reading the first message; the order is also the
// order in which capabilities are assembled.
#pragma once

#include <string_view>

#include "server/dispatch/method_table.hpp"
#include "server/features/session.hpp"

namespace mgf::lsp {

struct ServerIdentity {
  std::string_view name;
  std::string_view version;
};

// initialize, initialized, shutdown (`exit` is the dispatcher's). `table` is read when
// `initialize` arrives, so every other feature's capabilities are included.
void register_lifecycle(MethodTable& table, Session& session, ServerIdentity identity);
// textDocument/didOpen, didChange, didClose.
void register_text_sync(MethodTable& table, Session& session);
// textDocument/hover (features/hover.hpp).
void register_hover(MethodTable& table, Session& session);
// textDocument/definition and textDocument/declaration (features/definition.cpp).
void register_definition(MethodTable& table, Session& session);
// textDocument/references.
void register_references(MethodTable& table, Session& session);
// textDocument/documentHighlight.
void register_document_highlight(MethodTable& table, Session& session);
// textDocument/documentSymbol.
void register_document_symbol(MethodTable& table, Session& session);
// textDocument/documentLink.
void register_document_link(MethodTable& table, Session& session);
// textDocument/completion (features/completion.cpp).
void register_completion(MethodTable& table, Session& session);
// textDocument/signatureHelp.
void register_signature_help(MethodTable& table, Session& session);
// textDocument/codeAction: quick fixes, suppressions, fix all (features/code_action.cpp).
void register_code_action(MethodTable& table, Session& session);
// textDocument/prepareRename and textDocument/rename (features/rename.cpp).
void register_rename(MethodTable& table, Session& session);
// workspace/symbol (features/workspace_symbol.cpp).
void register_workspace_symbol(MethodTable& table, Session& session);
// textDocument/foldingRange (features/folding_range.cpp).
void register_folding_range(MethodTable& table, Session& session);
// workspace/didChangeConfiguration and the workspace/configuration pull.
void register_configuration(MethodTable& table, Session& session);
// workspace/didChangeWatchedFiles and its dynamic registration.
void register_watched_files(MethodTable& table, Session& session);
// mgf/serverStatus: the server's view of the session, for tests and troubleshooting.
void register_server_status(MethodTable& table, Session& session);

// Sent after `initialized`: pulls the configuration (when the client supports it).
void pull_configuration(Session& session);
// Sent after `initialized`: registers the file watchers (when the client supports it).
void register_file_watchers(Session& session);

}  // namespace mgf::lsp
