#include "server/protocol/types.hpp"

#include <fmt/format.h>

#include <utility>

namespace mgf::lsp {

ClientPosition parse_position(const Json& j) {
  if (!j.is_object()) throw InvalidParamsError("a position must be an object");
  return {require_uint32(j, "line"), require_uint32(j, "character")};
}

ClientRange parse_range(const Json& j) {
  if (!j.is_object()) throw InvalidParamsError("a range must be an object");
  ClientRange r{parse_position(require_member(j, "start")),
                parse_position(require_member(j, "end"))};
  // The specification requires start <= end; clients that swap them get an error, not a guess.
  if (r.end.line < r.start.line ||
      (r.end.line == r.start.line && r.end.character < r.start.character))
    throw InvalidParamsError("range end before its start");
  return r;
}

TextDocumentItem parse_did_open(Json& params) {
  const Json& doc = require_member(params, "textDocument");
  TextDocumentItem item;
  item.uri = require_string(doc, "uri");
  item.languageId = require_string(doc, "languageId");
  item.version = require_int(doc, "version");
  const Json& text = require_member(doc, "text");
  if (!text.is_string()) throw InvalidParamsError("'text' must be a string");
  // Move, not copy: didOpen of a 100 MB file must not hold the text twice.
  item.text = std::move(params["textDocument"]["text"].get_ref<std::string&>());
  return item;
}

DidChangeTextDocumentParams parse_did_change(Json& params) {
  const Json& doc = require_member(params, "textDocument");
  DidChangeTextDocumentParams p;
  p.uri = require_string(doc, "uri");
  p.version = require_int(doc, "version");
  Json& changes = params["contentChanges"];
  if (!changes.is_array()) throw InvalidParamsError("'contentChanges' must be an array");
  p.contentChanges.reserve(changes.size());
  for (Json& c : changes) {
    TextDocumentContentChangeEvent e;
    if (const Json* r = member(c, "range")) e.range = parse_range(*r);
    if (!c.is_object() || !c.contains("text") || !c["text"].is_string())
      throw InvalidParamsError("each content change needs a string 'text'");
    // Move, not copy: a full-text change of a large file is the biggest thing the server handles.
    e.text = std::move(c["text"].get_ref<std::string&>());
    p.contentChanges.push_back(std::move(e));
  }
  return p;
}

std::string parse_text_document_uri(const Json& params) {
  return require_string(require_member(params, "textDocument"), "uri");
}

TextDocumentPositionParams parse_text_document_position(const Json& params) {
  return {parse_text_document_uri(params), parse_position(require_member(params, "position"))};
}

Json to_json(const ClientPosition& p) {
  return {{"line", p.line}, {"character", p.character}};
}

Json to_json(const ClientRange& r) {
  return {{"start", to_json(r.start)}, {"end", to_json(r.end)}};
}

Json to_json(const Hover& h) {
  Json j = {{"contents", {{"kind", h.contents.kind}, {"value", h.contents.value}}}};
  if (h.range) j["range"] = to_json(*h.range);
  return j;
}

Json to_json(const LspDiagnostic& d) {
  Json j = {{"range", to_json(d.range)},
            {"severity", d.severity},
            {"code", d.code},
            {"source", d.source},
            {"message", d.message}};
  if (d.codeDescriptionHref) j["codeDescription"] = {{"href", *d.codeDescriptionHref}};
  if (d.relatedInformation) {
    Json related = Json::array();
    for (const auto& r : *d.relatedInformation)
      related.push_back(
          {{"location", {{"uri", r.uri}, {"range", to_json(r.range)}}}, {"message", r.message}});
    j["relatedInformation"] = std::move(related);
  }
  return j;
}

Json to_json(const PublishDiagnosticsParams& p) {
  Json diagnostics = Json::array();
  for (const auto& d : p.diagnostics) diagnostics.push_back(to_json(d));
  Json j = {{"uri", p.uri}, {"diagnostics", std::move(diagnostics)}};
  set_optional(j, "version", p.version);
  return j;
}

namespace {

// A JSON string as dump_compact() writes it: ASCII text escaped by hand, anything else (which may
// be invalid UTF-8, replaced there) by the library itself.
void append_string(std::string& out, std::string_view s) {
  for (char c : s)
    if (static_cast<unsigned char>(c) >= 0x80) {
      out += dump_compact(Json(std::string(s)));
      return;
    }
  out += '"';
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          static constexpr char kHex[] = "0123456789abcdef";
          out += "\\u00";
          out += kHex[(c >> 4) & 0xf];
          out += kHex[c & 0xf];
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

void append_range(std::string& out, const ClientRange& r) {
  out +=
      fmt::format(R"({{"end":{{"character":{},"line":{}}},"start":{{"character":{},"line":{}}}}})",
                  r.end.character, r.end.line, r.start.character, r.start.line);
}

}  // namespace

std::string publish_diagnostics_message(const PublishDiagnosticsParams& p) {
  std::string out;
  out.reserve(96 + p.diagnostics.size() * 256);
  out += R"({"jsonrpc":"2.0","method":"textDocument/publishDiagnostics","params":{"diagnostics":[)";
  for (std::size_t i = 0; i < p.diagnostics.size(); ++i) {
    const LspDiagnostic& d = p.diagnostics[i];
    if (i) out += ',';
    out += R"({"code":)";
    append_string(out, d.code);
    if (d.codeDescriptionHref) {
      out += R"(,"codeDescription":{"href":)";
      append_string(out, *d.codeDescriptionHref);
      out += '}';
    }
    out += R"(,"message":)";
    append_string(out, d.message);
    out += R"(,"range":)";
    append_range(out, d.range);
    if (d.relatedInformation) {
      out += R"(,"relatedInformation":[)";
      for (std::size_t k = 0; k < d.relatedInformation->size(); ++k) {
        const DiagnosticRelatedInformation& r = (*d.relatedInformation)[k];
        if (k) out += ',';
        out += R"({"location":{"range":)";
        append_range(out, r.range);
        out += R"(,"uri":)";
        append_string(out, r.uri);
        out += R"(},"message":)";
        append_string(out, r.message);
        out += '}';
      }
      out += ']';
    }
    out += fmt::format(R"(,"severity":{},"source":)", d.severity);
    append_string(out, d.source);
    out += '}';
  }
  out += R"(],"uri":)";
  append_string(out, p.uri);
  if (p.version) out += fmt::format(R"(,"version":{})", *p.version);
  out += "}}";
  return out;
}

}  // namespace mgf::lsp
