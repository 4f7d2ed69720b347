// The LSP structures the server reads and writes, with their JSON mapping. Only the subset the
// server uses is modelled, and field names keep the specification's spelling so that the mapping
// is mechanical. Readers (`parse_*`) validate types and throw InvalidParamsError; writers
// (`to_json`) omit absent optional fields rather than writing null.
//
// Positions here are client positions (line, character in the negotiated encoding); converting
// them to engine positions needs the document's text and is done in server/documents.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "server/protocol/json.hpp"

namespace mgf::lsp {

// JSON-RPC and LSP error codes (LSP specification 3.17, "Response Message").
namespace error_code {
inline constexpr int kParseError = -32700;
inline constexpr int kInvalidRequest = -32600;
inline constexpr int kMethodNotFound = -32601;
inline constexpr int kInvalidParams = -32602;
inline constexpr int kInternalError = -32603;
inline constexpr int kServerNotInitialized = -32002;
inline constexpr int kUnknownErrorCode = -32001;
inline constexpr int kRequestFailed = -32803;
inline constexpr int kContentModified = -32801;
inline constexpr int kRequestCancelled = -32800;
}  // namespace error_code

struct ClientPosition {
  std::uint32_t line = 0;
  std::uint32_t character = 0;
  friend bool operator==(const ClientPosition&, const ClientPosition&) = default;
};

struct ClientRange {
  ClientPosition start;
  ClientPosition end;
  friend bool operator==(const ClientRange&, const ClientRange&) = default;
};

struct TextDocumentItem {
  std::string uri;
  std::string languageId;
  std::int64_t version = 0;
  std::string text;
};

struct TextDocumentContentChangeEvent {
  std::optional<ClientRange> range;  // absent: `text` replaces the whole document (ALE does this)
  std::string text;
};

struct DidChangeTextDocumentParams {
  std::string uri;
  std::int64_t version = 0;
  std::vector<TextDocumentContentChangeEvent> contentChanges;
};

struct TextDocumentPositionParams {
  std::string uri;
  ClientPosition position;
};

struct MarkupContent {
  std::string kind;  // "markdown" or "plaintext"
  std::string value;
};

struct Hover {
  MarkupContent contents;
  std::optional<ClientRange> range;
};

struct DiagnosticRelatedInformation {
  std::string uri;
  ClientRange range;
  std::string message;
};

struct LspDiagnostic {
  ClientRange range;
  int severity = 1;  // 1 error, 2 warning, 3 information, 4 hint
  std::string code;
  std::optional<std::string> codeDescriptionHref;
  std::string source;
  std::string message;
  std::optional<std::vector<DiagnosticRelatedInformation>> relatedInformation;
};

struct PublishDiagnosticsParams {
  std::string uri;
  std::optional<std::int64_t> version;
  std::vector<LspDiagnostic> diagnostics;
};

ClientPosition parse_position(const Json& j);
ClientRange parse_range(const Json& j);
TextDocumentItem parse_did_open(Json& params);               // moves the text out of `params`
DidChangeTextDocumentParams parse_did_change(Json& params);  // moves the change texts out
std::string parse_text_document_uri(const Json& params);     // params.textDocument.uri
TextDocumentPositionParams parse_text_document_position(const Json& params);

Json to_json(const ClientPosition& p);
Json to_json(const ClientRange& r);
Json to_json(const Hover& h);
Json to_json(const LspDiagnostic& d);
Json to_json(const PublishDiagnosticsParams& p);
// The textDocument/publishDiagnostics notification carrying `p`, serialised directly: the same
// bytes as dump_compact() of the message built from to_json(p), without building it (a large
// file's hundreds of diagnostics are published after every edit).
std::string publish_diagnostics_message(const PublishDiagnosticsParams& p);

}  // namespace mgf::lsp
