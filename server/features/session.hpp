// The state that the LSP features share for one client session: the negotiated encoding, what the
// client can do, the open documents, the configuration received, and the diagnostics scheduler.
// Owned by Server; features receive it by reference at registration and use it only on the
// dispatch thread (nothing here is locked).
#pragma once

#include <bitset>
#include <cstddef>
#include <deque>
#include <map>
#include <optional>
#include <string>

#include "server/dispatch/inbox.hpp"
#include "server/dispatch/outbox.hpp"
#include "server/documents/document.hpp"
#include "server/protocol/json.hpp"
#include "server/protocol/position_encoding.hpp"

namespace mgf::lsp {

class DiagnosticsScheduler;

// The SymbolKind or CompletionItemKind values a client takes: the valueSet it lists, else the
// kinds 1 to 18 of the protocol's first version, which is all such a client is promised.
struct KindSet {
  std::bitset<32> supported = (1u << 19) - 2;  // 1..18
  // `kind` if the client takes it, else the first of `fallbacks` it takes (else `kind` anyway:
  // a client that lists none of them gets what it would get from any server).
  int pick(int kind, std::initializer_list<int> fallbacks) const {
    if (kind >= 0 && kind < 32 && supported.test(static_cast<std::size_t>(kind))) return kind;
    for (int k : fallbacks)
      if (k >= 0 && k < 32 && supported.test(static_cast<std::size_t>(k))) return k;
    return kind;
  }
};

// SymbolKind for the client (document and workspace symbols): Object falls back to Namespace,
// Struct to Class, anything else to Variable.
inline int client_symbol_kind(const KindSet& kinds, int kind) {
  switch (kind) {
    case 19:  // Object
      return kinds.pick(kind, {3, 2});
    case 23:  // Struct
      return kinds.pick(kind, {5, 13});
    default:  // (Constant, 14, is in the first version's kinds)
      return kinds.pick(kind, {13});
  }
}

// CompletionItemKind for the client: Folder falls back to File, Operator to Text.
inline int client_completion_kind(const KindSet& kinds, int kind) {
  switch (kind) {
    case 19:  // Folder
      return kinds.pick(kind, {17, 1});
    default:
      return kinds.pick(kind, {1});
  }
}

// What the client advertised in `initialize` that changes what the server sends.
struct ClientFeatures {
  bool related_information = false;   // publishDiagnostics.relatedInformation
  bool code_description = false;      // publishDiagnostics.codeDescriptionSupport
  bool hover_markdown = true;         // hover.contentFormat includes markdown (or absent)
  bool hierarchical_symbols = false;  // documentSymbol.hierarchicalDocumentSymbolSupport
  bool completion_snippets = false;   // completion.completionItem.snippetSupport
  bool completion_markdown = false;   // completionItem.documentationFormat has markdown
  bool signature_markdown = false;    // signatureInformation.documentationFormat: markdown
  // signatureInformation.parameterInformation.labelOffsetSupport
  bool signature_label_offsets = false;
  KindSet document_symbol_kinds;            // documentSymbol.symbolKind.valueSet
  KindSet workspace_symbol_kinds;           // workspace.symbol.symbolKind.valueSet
  KindSet completion_kinds;                 // completion.completionItemKind.valueSet
  bool code_action_literals = false;        // codeAction.codeActionLiteralSupport
  bool prepare_rename = false;              // rename.prepareSupport
  bool configuration_pull = false;          // workspace.configuration
  bool watched_files_registration = false;  // didChangeWatchedFiles.dynamicRegistration
  std::size_t folding_range_limit = 0;      // foldingRange.rangeLimit (0: none given)
  std::string name;                         // clientInfo.name, for logs only
};

// Configuration as received, kept raw: the config file format belongs to the linter, and the
// server stores whatever arrives. effective() merges the sources, later ones winning per key:
// initializationOptions, then didChangeConfiguration's settings, then the pulled section. The
// tables of the user's own entries (`contexts`, `lint.rules`) are taken whole from the latest
// source that has them, so that an entry removed from the settings goes.
struct Settings {
  Json initialization_options = Json::object();
  Json pushed;  // null until a didChangeConfiguration with settings
  Json pulled;  // null until a workspace/configuration response
  std::size_t pull_requests = 0;
  std::size_t pull_responses = 0;
  // One pull at a time: a change notified while one is unanswered asks again once it is
  // answered, so answers cannot arrive out of order and unanswered pulls do not pile up.
  bool pull_in_flight = false;
  bool pull_again = false;
  Json effective() const;
};

struct WatchedFileEvent {
  std::string uri;
  int type = 0;  // 1 created, 2 changed, 3 deleted
};

struct WatchedFiles {
  bool registered = false;              // our registration was accepted by the client
  std::size_t events = 0;               // events received in total
  std::deque<WatchedFileEvent> recent;  // the last kRecent, oldest first
  static constexpr std::size_t kRecent = 32;
};

struct Session {
  Session(Outbox& o, Inbox& i) : out(o), inbox(i) {}

  Outbox& out;
  Inbox& inbox;
  PositionEncoding encoding = PositionEncoding::Utf16;
  ClientFeatures client;
  std::map<std::string, Document, std::less<>> documents;  // by URI
  Settings settings;
  WatchedFiles watched;
  // initialize's processId: the server exits when that process no longer exists (the LSP says
  // it should; an editor that dies without closing the pipe would otherwise leave it running).
  std::optional<long> client_process;
  DiagnosticsScheduler* diagnostics = nullptr;  // set by Server
};

// `file:` URI to a path (percent-decoded), or empty for other schemes.
std::string uri_to_path(std::string_view uri);

}  // namespace mgf::lsp
