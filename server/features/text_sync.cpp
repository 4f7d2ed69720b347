// textDocument/didOpen, didChange, didClose: the document store and what each event schedules.
#include <utility>

#include "server/features/diagnostics.hpp"
#include "server/features/features.hpp"
#include "server/protocol/types.hpp"

namespace mgf::lsp {

void register_text_sync(MethodTable& table, Session& session) {
  table.add_notification(
      "textDocument/didOpen",
      [&session](Json& params) {
        TextDocumentItem item = parse_did_open(params);
        if (item.text.size() > kMaxDocumentBytes) {
          session.out.log(LogLevel::Error, item.uri + " is larger than 1 GiB; not analysed");
          return;
        }
        const std::string uri = item.uri;
        session.documents.erase(uri);  // a repeated didOpen replaces the document
        session.documents.emplace(uri, Document(std::move(item.uri), std::move(item.languageId),
                                                item.version, std::move(item.text)));
        session.diagnostics->opened(uri);
      },
      [](Json& caps) { caps["textDocumentSync"]["openClose"] = true; });

  table.add_notification(
      "textDocument/didChange",
      [&session](Json& params) {
        DidChangeTextDocumentParams p = parse_did_change(params);
        const auto it = session.documents.find(p.uri);
        if (it == session.documents.end()) {
          session.out.log(LogLevel::Error, "didChange for a document that is not open: " + p.uri);
          return;
        }
        Document& doc = it->second;
        if (p.version <= doc.version())
          session.out.log(LogLevel::Warning, "didChange version " + std::to_string(p.version) +
                                                 " does not increase on " +
                                                 std::to_string(doc.version()));
        for (auto& change : p.contentChanges) {
          if (!doc.apply_change(std::move(change), session.encoding)) {
            // The client's text and ours now differ; diagnostics for it would be wrong.
            session.out.log(LogLevel::Error,
                            p.uri + " would grow beyond 1 GiB; closed on the server side");
            session.documents.erase(it);
            session.diagnostics->closed(p.uri);
            return;
          }
        }
        doc.set_version(p.version);
        session.diagnostics->changed(p.uri);
      },
      // 2 = TextDocumentSyncKind.Incremental; full-text changes are accepted all the same.
      [](Json& caps) { caps["textDocumentSync"]["change"] = 2; });

  table.add_notification("textDocument/didClose", [&session](Json& params) {
    const std::string uri = parse_text_document_uri(params);
    if (session.documents.erase(uri) == 0)
      session.out.log(LogLevel::Warning, "didClose for a document that is not open: " + uri);
    session.diagnostics->closed(uri);
  });
}

}  // namespace mgf::lsp
