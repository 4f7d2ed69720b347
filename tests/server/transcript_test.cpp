// Transcript tests: whole client sessions against the server, in-process, through the real
// framing, JSON parsing, inbox, dispatcher and features.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "grammar/model/file_source.hpp"
#include "lint/engine.hpp"
#include "server/analysis/analysis.hpp"
#include "server/dispatch/dispatcher.hpp"
#include "tests/server/lsp_test_client.hpp"

namespace mgf::lsp::test {
namespace {

using namespace error_code;

const std::string kUri = "file:///scene/room.mgf";

int error_of(const Json& response) {
  return response.contains("error") ? response["error"]["code"].get<int>() : 0;
}

Json hover_params(const std::string& uri, std::uint32_t line, std::uint32_t character) {
  return {{"textDocument", {{"uri", uri}}},
          {"position", {{"line", line}, {"character", character}}}};
}

// "CODE@line:character" for each published diagnostic (0-based, client units).
std::vector<std::string> published(const Json& params) {
  std::vector<std::string> out;
  for (const Json& d : params["diagnostics"])
    out.push_back(d["code"].get<std::string>() + "@" +
                  std::to_string(d["range"]["start"]["line"].get<int>()) + ":" +
                  std::to_string(d["range"]["start"]["character"].get<int>()));
  return out;
}

// The same for the syntax layer run directly over `text` (byte columns, equal to UTF-16 columns
// for ASCII text).
// What a full analysis of `text` by the linter's engine finds (as `mgflint` would, with no
// configuration file): the reference the server's incremental state must match after every edit.
std::vector<std::string> expected_for(const std::string& text) {
  model::MemoryFileSource files;
  const lint::Config config = lint::default_config("/scene");
  lint::LintOptions options;
  options.config = &config;
  options.main_key = "/scene/room.mgf";
  lint::LintResult r = lint::lint_text("/scene/room.mgf", text, files, options);
  lint::finish_suppressions(r.files.front());
  std::vector<std::string> out;
  for (const auto& x : r.files.front().diagnostics)
    out.push_back(std::string(rule_info(x.rule).code) + "@" + std::to_string(x.range.start.line) +
                  ":" + std::to_string(x.range.start.column));
  return out;
}

TEST(Lifecycle, RequestsBeforeInitializeAreRefused) {
  TestClient c;
  EXPECT_EQ(error_of(c.request("textDocument/hover", hover_params(kUri, 0, 0))),
            kServerNotInitialized);
  EXPECT_EQ(error_of(c.request("shutdown", nullptr)), kServerNotInitialized);
  c.open(kUri, "sph\n");  // dropped: notifications before initialize are ignored
  EXPECT_TRUE(c.server().session().documents.empty());
  EXPECT_TRUE(c.notifications("textDocument/publishDiagnostics").empty());
}

TEST(Lifecycle, InitializeAdvertisesWhatTheTableImplements) {
  TestClient c;
  const Json result = c.initialize();
  const Json& caps = result["capabilities"];
  EXPECT_EQ(caps["positionEncoding"], "utf-16");
  EXPECT_EQ(caps["textDocumentSync"], Json::parse(R"({"openClose":true,"change":2})"));
  EXPECT_EQ(caps["hoverProvider"], true);
  for (const char* present : {"completionProvider", "signatureHelpProvider", "codeActionProvider",
                              "renameProvider", "foldingRangeProvider"})
    EXPECT_TRUE(caps.contains(present)) << present;
  EXPECT_EQ(caps["experimental"]["serverStatusRequest"], "mgf/serverStatus");
  // What is not implemented is not advertised.
  for (const char* absent :
       {"semanticTokensProvider", "documentFormattingProvider", "inlayHintProvider"})
    EXPECT_FALSE(caps.contains(absent)) << absent;
  EXPECT_EQ(result["serverInfo"]["name"], "mgfls");
  // Every advertised request has a handler.
  for (const char* method :
       {"textDocument/hover", "mgf/serverStatus", "textDocument/didOpen", "textDocument/didChange",
        "textDocument/didClose", "textDocument/definition", "textDocument/declaration",
        "textDocument/references", "textDocument/documentHighlight", "textDocument/documentSymbol",
        "textDocument/documentLink", "textDocument/completion", "textDocument/signatureHelp",
        "textDocument/codeAction", "textDocument/prepareRename", "textDocument/rename",
        "textDocument/foldingRange"})
    EXPECT_TRUE(c.server().methods().find(method)) << method;
  EXPECT_EQ(error_of(c.request("initialize", {{"capabilities", Json::object()}})), kInvalidRequest);
}

TEST(Lifecycle, Utf8IsChosenWhenOffered) {
  TestClient c;
  const Json result =
      c.initialize(Json::parse(R"({"general":{"positionEncodings":["utf-16","utf-8"]}})"));
  EXPECT_EQ(result["capabilities"]["positionEncoding"], "utf-8");
}

TEST(Lifecycle, ShutdownThenExitIsStatusZero) {
  TestClient c;
  c.initialize();
  const Json r = c.request("shutdown", nullptr);
  EXPECT_TRUE(r.contains("result"));
  EXPECT_TRUE(r["result"].is_null());
  EXPECT_EQ(error_of(c.request("textDocument/hover", hover_params(kUri, 0, 0))), kInvalidRequest);
  EXPECT_EQ(error_of(c.request("shutdown", nullptr)), kInvalidRequest);
  c.open(kUri, "x\n");
  EXPECT_TRUE(c.server().session().documents.empty()) << "notifications after shutdown are dropped";
  c.notify("exit", nullptr);
  EXPECT_EQ(c.server().lifecycle(), Lifecycle::Exited);
  EXPECT_EQ(c.server().exit_code(), 0);
  const std::size_t before = c.received().size();
  c.send({{"jsonrpc", "2.0"}, {"id", 99}, {"method", "shutdown"}});  // after exit: ignored
  EXPECT_EQ(c.received().size(), before) << "no reply after exit";
}

TEST(Lifecycle, ExitWithoutShutdownIsStatusOne) {
  TestClient c;
  c.initialize();
  c.notify("exit", nullptr);
  EXPECT_EQ(c.server().exit_code(), 1);
  TestClient before_init;
  before_init.notify("exit", nullptr);
  EXPECT_EQ(before_init.server().lifecycle(), Lifecycle::Exited);
  EXPECT_EQ(before_init.server().exit_code(), 1);
}

TEST(Errors, MalformedMessagesGetJsonRpcErrorsAndTheServerKeepsRunning) {
  TestClient c(0, /*max_message_bytes=*/4096);
  c.initialize();
  struct Case {
    std::string bytes;
    int code;
    Json id;
  } cases[] = {
      {frame_message("{not json"), kParseError, nullptr},
      {frame_message(R"([{"jsonrpc":"2.0","id":1,"method":"shutdown"}])"), kInvalidRequest,
       nullptr},
      {frame_message(R"("hello")"), kInvalidRequest, nullptr},
      {frame_message(R"({"id":5,"method":"shutdown"})"), kInvalidRequest, 5},
      {frame_message(R"({"jsonrpc":"1.0","id":"a","method":"shutdown"})"), kInvalidRequest, "a"},
      {frame_message(R"({"jsonrpc":"2.0","id":{"x":1},"method":"shutdown"})"), kInvalidRequest,
       nullptr},
      {frame_message(R"({"jsonrpc":"2.0","id":1.5,"method":"shutdown"})"), kInvalidRequest,
       nullptr},
      {frame_message(R"({"jsonrpc":"2.0","id":6,"method":7})"), kInvalidRequest, 6},
      {frame_message(R"({"jsonrpc":"2.0","id":7,"method":"shutdown","params":5})"), kInvalidRequest,
       7},
      {frame_message(R"({"jsonrpc":"2.0","id":8,"method":"no/such"})"), kMethodNotFound, 8},
      {"Content-Length: x\r\n\r\n", kInvalidRequest, nullptr},
      {frame_message(std::string(5000, ' ')), kInvalidRequest, nullptr},
  };
  for (const Case& k : cases) {
    c.clear();
    c.send_bytes(k.bytes);
    std::vector<Json> replies;
    for (const Json& m : c.received())
      if (m.value("method", "") != "window/logMessage") replies.push_back(m);
    ASSERT_EQ(replies.size(), 1u) << k.bytes.substr(0, 80);
    const Json& r = replies[0];
    EXPECT_EQ(error_of(r), k.code) << k.bytes.substr(0, 80);
    EXPECT_EQ(r["id"], k.id) << k.bytes.substr(0, 80);
    EXPECT_EQ(r["jsonrpc"], "2.0");
  }
  // Still alive and still initialized.
  EXPECT_EQ(c.server().lifecycle(), Lifecycle::Running);
  EXPECT_TRUE(c.request("mgf/serverStatus", nullptr).contains("result"));
}

TEST(Errors, WrongParameterTypesAreInvalidParams) {
  TestClient c;
  c.initialize();
  c.open(kUri, "sph a 1\n");
  const Json bad[] = {
      nullptr,
      Json::parse(R"({"textDocument":{"uri":3},"position":{"line":0,"character":0}})"),
      Json::parse(
          R"({"textDocument":{"uri":"file:///scene/room.mgf"},"position":{"line":"0","character":0}})"),
      Json::parse(
          R"({"textDocument":{"uri":"file:///scene/room.mgf"},"position":{"line":-1,"character":0}})"),
      Json::parse(R"({"textDocument":{"uri":"file:///scene/room.mgf"}})"),
      Json::parse(R"([1,2])"),
  };
  for (const Json& p : bad)
    EXPECT_EQ(error_of(c.request("textDocument/hover", p)), kInvalidParams) << p.dump();
  EXPECT_EQ(error_of(c.request("textDocument/hover", hover_params("file:///other.mgf", 0, 0))),
            kInvalidParams)
      << "a document that is not open";
  // Notifications with bad parameters are logged, never answered, and change nothing.
  c.clear();
  c.notify("textDocument/didChange",
           Json::parse(R"({"textDocument":{"uri":"file:///scene/room.mgf","version":2},
      "contentChanges":[{"range":{"start":{"line":0,"character":3},"end":{"line":0,"character":1}},"text":"x"}]})"));
  c.notify("textDocument/didOpen", Json::parse(R"({"textDocument":{"uri":1}})"));
  EXPECT_TRUE(c.received().empty() || c.received()[0].value("method", "") == "window/logMessage");
  EXPECT_EQ(c.server().session().documents.at(kUri).text(), "sph a 1\n");
  EXPECT_EQ(c.server().session().documents.at(kUri).version(), 1);
}

TEST(Errors, UnknownNotificationsAreIgnoredAndDollarOnesSilently) {
  TestClient c;
  c.initialize();
  c.clear();
  const std::size_t logs = c.logs().size();
  c.notify("$/setTrace", {{"value", "off"}});
  c.notify("$/progress", {{"token", 1}, {"value", 2}});
  EXPECT_TRUE(c.received().empty());
  EXPECT_EQ(c.logs().size(), logs) << "$/ notifications are not even logged";
  c.notify("custom/thing", Json::object());
  ASSERT_EQ(c.received().size(), 1u);
  EXPECT_EQ(c.received()[0]["method"], "window/logMessage");
  EXPECT_EQ(c.received()[0]["params"]["message"], "unknown notification 'custom/thing' ignored");
}

TEST(Firewall, HandlerExceptionsBecomeErrorsAndAreLogged) {
  // The dispatcher on its own, with handlers that fail in every way.
  std::vector<Json> out;
  std::vector<std::string> logs;
  Outbox outbox(
      [&](std::string_view b) { out.push_back(Json::parse(b.substr(b.find("\r\n\r\n") + 4))); },
      [&](std::string_view l) { logs.emplace_back(l); });
  Inbox inbox;
  MethodTable table;
  table.add_request("initialize",
                    [](Json&, const RequestContext&) -> Json { return Json::object(); });
  table.add_request(
      "boom", [](Json&, const RequestContext&) -> Json { throw std::runtime_error("kaput"); });
  table.add_request("raw", [](Json&, const RequestContext&) -> Json { throw 42; });
  table.add_request("typed",
                    [](Json& p, const RequestContext&) -> Json { return p.at("x").get<int>(); });
  table.add_request("failed", [](Json&, const RequestContext&) -> Json {
    throw ResponseError(kRequestFailed, "could not");
  });
  table.add_request("poll", [](Json&, const RequestContext& ctx) -> Json {
    if (ctx.cancelled()) throw ResponseError(kRequestCancelled, "cancelled while running");
    return "finished";
  });
  table.add_notification("note", [](Json&) { throw std::logic_error("note failed"); });
  Dispatcher d(table, inbox, outbox);
  const auto send = [&](Json m) {
    inbox.receive(Frame{FrameStatus::Message, m.dump(), {}});
    d.handle(*inbox.pop(std::nullopt));
  };
  outbox.set_client_logging(true);
  send({{"jsonrpc", "2.0"}, {"id", 1}, {"method", "initialize"}, {"params", Json::object()}});
  send({{"jsonrpc", "2.0"}, {"id", 2}, {"method", "boom"}});
  ASSERT_EQ(out.back()["error"]["code"], kInternalError);
  EXPECT_EQ(out.back()["error"]["message"], "internal error in 'boom': kaput");
  EXPECT_EQ(out[out.size() - 2]["method"], "window/logMessage") << "logged to the client too";
  send({{"jsonrpc", "2.0"}, {"id", 3}, {"method", "raw"}});
  EXPECT_EQ(out.back()["error"]["code"], kInternalError);
  send({{"jsonrpc", "2.0"}, {"id", 4}, {"method", "typed"}, {"params", {{"x", "no"}}}});
  EXPECT_EQ(out.back()["error"]["code"], kInvalidParams);
  send({{"jsonrpc", "2.0"}, {"id", 5}, {"method", "failed"}});
  EXPECT_EQ(out.back()["error"]["code"], kRequestFailed);
  send({{"jsonrpc", "2.0"}, {"method", "note"}});
  EXPECT_EQ(d.handler_failures(), 3u);
  EXPECT_NE(logs.back().find("internal error in 'note': note failed"), std::string::npos);
  // A running handler that polls its token sees a cancellation that arrived after it was read.
  inbox.receive(Frame{FrameStatus::Message, R"({"jsonrpc":"2.0","id":6,"method":"poll"})", {}});
  inbox.receive(Frame{FrameStatus::Message,
                      R"({"jsonrpc":"2.0","method":"$/cancelRequest","params":{"id":6}})",
                      {}});
  d.handle(*inbox.pop(std::nullopt));
  EXPECT_EQ(out.back()["error"]["code"], kRequestCancelled);
  EXPECT_EQ(out.back()["id"], 6);
  d.handle(*inbox.pop(std::nullopt));  // the cancellation itself: no reply
  send({{"jsonrpc", "2.0"}, {"id", 7}, {"method", "typed"}, {"params", {{"x", 3}}}});
  EXPECT_EQ(out.back()["result"], 3) << "still serving";
  // A callback for the client's answer to one of our requests fails the same way.
  outbox.request("workspace/configuration", Json::object(),
                 [](bool, const Json&) { throw std::runtime_error("settings exploded"); });
  const Json ours = out.back()["id"];
  send({{"jsonrpc", "2.0"}, {"id", ours}, {"result", Json::array()}});
  EXPECT_EQ(d.handler_failures(), 4u);
  EXPECT_NE(logs.back().find("settings exploded"), std::string::npos) << logs.back();
  send({{"jsonrpc", "2.0"}, {"id", 8}, {"method", "typed"}, {"params", {{"x", 4}}}});
  EXPECT_EQ(out.back()["result"], 4) << "still serving";
}

TEST(Cancellation, QueuedRequestCancelledBeforeDispatch) {
  TestClient c;
  c.initialize();
  c.open(kUri, "sph a 1\n");
  c.clear();
  Server& s = c.server();
  s.receive_body(R"({"jsonrpc":"2.0","id":"h1","method":"textDocument/hover","params":)" +
                 hover_params(kUri, 0, 0).dump() + "}");
  s.receive_body(R"({"jsonrpc":"2.0","id":"h2","method":"textDocument/hover","params":)" +
                 hover_params(kUri, 0, 0).dump() + "}");
  s.receive_body(R"({"jsonrpc":"2.0","method":"$/cancelRequest","params":{"id":"h1"}})");
  s.receive_body(R"({"jsonrpc":"2.0","method":"$/cancelRequest","params":{"id":"unknown"}})");
  s.pump();
  ASSERT_EQ(c.received().size(), 2u);
  EXPECT_EQ(c.received()[0]["id"], "h1");
  EXPECT_EQ(error_of(c.received()[0]), kRequestCancelled);
  EXPECT_EQ(c.received()[1]["id"], "h2");
  EXPECT_TRUE(c.received()[1]["result"].is_object());
  // A cancellation for an answered request is harmless, and the id may be reused.
  c.notify("$/cancelRequest", {{"id", "h2"}});
  EXPECT_TRUE(c.request_with_id("h2", "textDocument/hover", hover_params(kUri, 0, 0))["result"]
                  .is_object());
}

TEST(Diagnostics, PublishedOnOpenVersionedAndClearedOnClose) {
  TestClient c;
  c.initialize();
  const std::string text = "v a =\n\tp 0 0\nsph a 1 2\nSph a 1\n";
  c.open(kUri, text, 7);
  c.flush();
  const Json d = c.last_diagnostics(kUri);
  ASSERT_FALSE(d.is_null());
  EXPECT_EQ(d["version"], 7);
  EXPECT_EQ(published(d), expected_for(text));
  // The only line that names the vertex is malformed: its error is reported, and the vertex
  // is not also reported as unused (MGF205) because of it.
  EXPECT_EQ(published(d), (std::vector<std::string>{"MGF102@1:1", "MGF102@2:8", "MGF101@3:0"}));
  const Json& error = d["diagnostics"][0];
  EXPECT_EQ(error["severity"], 1);
  EXPECT_EQ(error["source"], "mgf");
  EXPECT_FALSE(error.contains("codeDescription"));
  EXPECT_EQ(d["diagnostics"][2]["severity"], 2);
  c.notify("textDocument/didClose", {{"textDocument", {{"uri", kUri}}}});
  const Json cleared = c.last_diagnostics(kUri);
  EXPECT_TRUE(cleared["diagnostics"].empty());
  EXPECT_FALSE(cleared.contains("version"));
  EXPECT_TRUE(c.server().session().documents.empty());
  c.flush();
  EXPECT_TRUE(c.last_diagnostics(kUri)["diagnostics"].empty()) << "nothing published after close";
}

TEST(Diagnostics, CodeDescriptionFromConfiguration) {
  TestClient c;
  c.initialize(
      Json::parse(R"({"textDocument":{"publishDiagnostics":{"codeDescriptionSupport":true}}})"),
      Json::parse(
          R"({"diagnostics":{"ruleDocumentationUrl":"https://example.org/RULES.md#{code}"}})"));
  c.open(kUri, "Sph a 1\n");
  c.flush();
  EXPECT_EQ(c.last_diagnostics(kUri)["diagnostics"][0]["codeDescription"]["href"],
            "https://example.org/RULES.md#MGF101");
}

// Eglot-style incremental edits (several changes per notification, delete then insert) and
// ALE-style full-text changes, checked against a full reparse of the expected text.
TEST(Diagnostics, IncrementalEditSequencesMatchAFullReparse) {
  for (std::size_t chunk : {0u, 1u, 5u}) {
    TestClient c(chunk);
    c.initialize();
    std::string text = "v a =\n\tp 0 0 0\nsph a 1\n";
    c.open(kUri, text);
    c.flush();
    EXPECT_EQ(published(c.last_diagnostics(kUri)), expected_for(text));
    // Replace "sph" by "Sph" (delete + insert), and append a line.
    c.notify("textDocument/didChange",
             {{"textDocument", {{"uri", kUri}, {"version", 2}}},
              {"contentChanges",
               {{{"range", range(2, 0, 2, 1)}, {"text", ""}},
                {{"range", range(2, 0, 2, 0)}, {"text", "S"}},
                {{"range", range(3, 0, 3, 0)}, {"text", "p 1 2\ncone a 1 a\n"}}}}});
    text = "v a =\n\tp 0 0 0\nSph a 1\np 1 2\ncone a 1 a\n";
    c.flush();
    EXPECT_EQ(c.server().session().documents.at(kUri).text(), text);
    Json d = c.last_diagnostics(kUri);
    EXPECT_EQ(d["version"], 2);
    EXPECT_EQ(published(d), expected_for(text));
    EXPECT_EQ(published(d), (std::vector<std::string>{"MGF101@2:0", "MGF102@3:0", "MGF102@4:0"}));
    // A multi-line deletion that joins lines, then an edit on the joined line.
    c.notify("textDocument/didChange", {{"textDocument", {{"uri", kUri}, {"version", 3}}},
                                        {"contentChanges",
                                         {{{"range", range(2, 7, 4, 0)}, {"text", " "}},
                                          {{"range", range(2, 0, 2, 1)}, {"text", "s"}}}}});
    text = "v a =\n\tp 0 0 0\nsph a 1 cone a 1 a\n";
    c.flush();
    EXPECT_EQ(c.server().session().documents.at(kUri).text(), text);
    EXPECT_EQ(published(c.last_diagnostics(kUri)), expected_for(text));
    // ALE: the whole text, no range.
    text = "# fixed\nv a =\n\tp 0 0 0\nsph a 1\n";
    c.notify("textDocument/didChange", {{"textDocument", {{"uri", kUri}, {"version", 4}}},
                                        {"contentChanges", {{{"text", text}}}}});
    c.flush();
    d = c.last_diagnostics(kUri);
    EXPECT_EQ(d["version"], 4);
    EXPECT_TRUE(d["diagnostics"].empty());
    EXPECT_EQ(c.server().session().documents.at(kUri).lines().line_count(), 5u);
  }
}

// Counts UTF-16 code units of `s` independently of the server's converter.
std::uint32_t utf16_length(std::string_view s) {
  std::uint32_t units = 0;
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    const std::size_t n = b < 0x80 ? 1 : b < 0xe0 ? 2 : b < 0xf0 ? 3 : 4;
    units += n == 4 ? 2 : 1;
    i += n;
  }
  return units;
}

TEST(Utf16, RangesHoverAndEditsAfterNonAsciiText) {
  // `sph` gets a surplus argument after an accented name and an emoji-bearing comment line.
  const std::string line2 = "sph \xc3\xa9t\xc3\xa9\xf0\x9f\x98\x80 1 2";
  const std::string text =
      "# caf\xc3\xa9 \xf0\x9f\x98\x80\n"
      "v \xc3\xa9t\xc3\xa9\xf0\x9f\x98\x80 =\n" +
      line2 + "\n";
  for (const bool utf8 : {false, true}) {
    TestClient c;
    c.initialize(utf8 ? Json::parse(R"({"general":{"positionEncodings":["utf-8"]}})")
                      : Json::object());
    c.open(kUri, text);
    c.flush();
    const Json d = c.last_diagnostics(kUri);
    const std::size_t two = line2.rfind('2');
    bool found = false;
    for (const Json& x : d["diagnostics"]) {
      if (x["code"] != "MGF102") continue;
      found = true;
      EXPECT_EQ(x["range"]["start"]["line"], 2);
      EXPECT_EQ(x["range"]["start"]["character"], utf8 ? two : utf16_length(line2.substr(0, two)));
    }
    EXPECT_TRUE(found) << d.dump();
    // Hover on "1" (the radius), addressed in client units.
    const std::size_t one = line2.rfind('1');
    const auto col = static_cast<std::uint32_t>(utf8 ? one : utf16_length(line2.substr(0, one)));
    const Json h = c.request("textDocument/hover", hover_params(kUri, 2, col))["result"];
    ASSERT_TRUE(h.is_object());
    EXPECT_EQ(h["contents"]["value"].get<std::string>().substr(0, 19), "`sph` vc **radius**");
    EXPECT_EQ(h["range"]["start"]["character"], col);
    EXPECT_EQ(h["range"]["end"]["character"], col + 1);
    // Delete the surplus " 2" with a range in client units.
    c.notify("textDocument/didChange",
             {{"textDocument", {{"uri", kUri}, {"version", 2}}},
              {"contentChanges", {{{"range", range(2, col + 1, 2, col + 3)}, {"text", ""}}}}});
    c.flush();
    EXPECT_EQ(c.server().session().documents.at(kUri).text(),
              text.substr(0, text.size() - 3) + "\n");
    const Json after = c.last_diagnostics(kUri);
    ASSERT_TRUE(after.is_object());
    for (const Json& x : after["diagnostics"]) EXPECT_NE(x["code"], "MGF102");
  }
}

TEST(Hover, MarkdownOrPlainTextAsTheClientPrefers) {
  TestClient md;
  md.initialize();
  md.open(kUri, "sph a 1\n");
  Json h = md.request("textDocument/hover", hover_params(kUri, 0, 1))["result"];
  EXPECT_EQ(h["contents"]["kind"], "markdown");
  EXPECT_EQ(h["range"], range(0, 0, 0, 3));
  EXPECT_TRUE(md.request("textDocument/hover", hover_params(kUri, 0, 5))["result"].is_object());
  EXPECT_TRUE(md.request("textDocument/hover", hover_params(kUri, 5, 0))["result"].is_null())
      << "past the end: null, not an error";
  TestClient plain;
  plain.initialize(Json::parse(R"({"textDocument":{"hover":{"contentFormat":["plaintext"]}}})"));
  plain.open(kUri, "sph a 1\n");
  h = plain.request("textDocument/hover", hover_params(kUri, 0, 0))["result"];
  EXPECT_EQ(h["contents"]["kind"], "plaintext");
  EXPECT_EQ(h["contents"]["value"].get<std::string>().find('*'), std::string::npos);
  h = plain.request("textDocument/hover", hover_params(kUri, 0, 6))["result"];
  EXPECT_EQ(h["contents"]["value"].get<std::string>().substr(0, 17), "sph vc [radius]\n\n");
}

TEST(Diagnostics, StaleAnalysisIsDroppedWhenANewerChangeIsQueued) {
  TestClient c;
  c.initialize();
  c.open(kUri, "sph a 1\n");
  c.flush();
  const std::size_t published_before = c.notifications("textDocument/publishDiagnostics").size();
  const auto change = [&](int version, const std::string& text) {
    return Json{{"jsonrpc", "2.0"},
                {"method", "textDocument/didChange"},
                {"params",
                 {{"textDocument", {{"uri", kUri}, {"version", version}}},
                  {"contentChanges", {{{"text", text}}}}}}}
        .dump();
  };
  Server& s = c.server();
  s.receive_body(change(2, "Sph a 1\n"));
  s.pump();                                  // version 2 applied, its analysis scheduled
  s.receive_body(change(3, "sph a 1 2\n"));  // read but not yet dispatched
  s.flush();                                 // version 2's analysis is due: stale, dropped
  EXPECT_EQ(c.notifications("textDocument/publishDiagnostics").size(), published_before);
  const Json status = c.request("mgf/serverStatus", nullptr)["result"];  // dispatches version 3
  EXPECT_EQ(status["diagnostics"]["droppedStale"], 1);
  c.flush();
  const Json d = c.last_diagnostics(kUri);
  EXPECT_EQ(d["version"], 3);
  EXPECT_EQ(published(d), (std::vector<std::string>{"MGF102@0:8"}));
}

// The last workspace/configuration request the server sent (null when none).
Json last_pull(TestClient& c) {
  Json ask;
  for (const Json& m : c.received())
    if (m.value("method", "") == "workspace/configuration") ask = m;
  return ask;
}

TEST(Configuration, InitOptionsPullAndPush) {
  TestClient c;
  c.initialize(
      Json::parse(R"({"workspace":{"configuration":true}})"),
      Json::parse(R"({"diagnostics":{"debounce":{"minMs":5,"maxMs":50}},"lint":{"a":1}})"));
  // After `initialized` the server asks for section "mgf".
  const Json ask = last_pull(c);
  ASSERT_TRUE(ask.is_object());
  EXPECT_EQ(ask["params"], Json::parse(R"({"items":[{"section":"mgf"}]})"));
  c.send({{"jsonrpc", "2.0"}, {"id", ask["id"]}, {"result", Json::parse(R"([{"lint":{"b":2}}])")}});
  Json st = c.request("mgf/serverStatus", nullptr)["result"]["settings"];
  EXPECT_EQ(st["pulled"], Json::parse(R"({"lint":{"b":2}})"));
  EXPECT_EQ(st["effective"]["lint"], Json::parse(R"({"a":1,"b":2})"));
  EXPECT_EQ(st["effective"]["diagnostics"]["debounce"]["maxMs"], 50);
  // A push with settings is stored and triggers another pull; a null push only a pull.
  c.clear();
  c.notify(
      "workspace/didChangeConfiguration",
      Json::parse(R"({"settings":{"mgf":{"diagnostics":{"debounce":{"minMs":0,"maxMs":0}}}}})"));
  ASSERT_EQ(c.received().size(), 1u);
  EXPECT_EQ(c.received()[0]["method"], "workspace/configuration");
  c.send({{"jsonrpc", "2.0"}, {"id", c.received()[0]["id"]}, {"result", Json::parse("[null]")}});
  c.notify("workspace/didChangeConfiguration", Json::parse(R"({"settings":null})"));
  c.send({{"jsonrpc", "2.0"},
          {"id", c.received().back()["id"]},
          {"error", {{"code", -32601}, {"message", "no"}}}});
  st = c.request("mgf/serverStatus", nullptr)["result"];
  EXPECT_EQ(st["settings"]["pushed"]["diagnostics"]["debounce"]["minMs"], 0);
  EXPECT_TRUE(st["settings"]["pulled"].is_null());
  EXPECT_EQ(st["settings"]["pullRequests"], 3);
  EXPECT_EQ(st["settings"]["pullResponses"], 2);
  // The pushed debounce bounds are in force.
  c.open(kUri, "sph a 1\n");
  c.flush();
  EXPECT_EQ(c.request("mgf/serverStatus",
                      nullptr)["result"]["diagnostics"]["documents"][kUri]["debounceMs"],
            0.0);
}

// One pull at a time: changes while one is unanswered make one more pull after its answer, so
// pulls do not pile up and an older answer never lands last (found by review).
TEST(Configuration, PullsAreOneAtATime) {
  TestClient c;
  c.initialize(Json::parse(R"({"workspace":{"configuration":true}})"), Json::object());
  const auto pulls = [&c] {
    std::vector<Json> out;
    for (const Json& m : c.received())
      if (m.value("method", "") == "workspace/configuration") out.push_back(m);
    return out;
  };
  ASSERT_EQ(pulls().size(), 1u);
  c.send({{"jsonrpc", "2.0"}, {"id", pulls()[0]["id"]}, {"result", Json::parse("[null]")}});
  c.clear();
  for (int i = 0; i < 100; ++i)
    c.notify("workspace/didChangeConfiguration", Json::parse(R"({"settings":null})"));
  (void)c.request("mgf/serverStatus", nullptr);
  ASSERT_EQ(pulls().size(), 1u) << "one pull in flight";
  const Json first = pulls()[0];
  c.clear();
  c.send({{"jsonrpc", "2.0"},
          {"id", first["id"]},
          {"result", Json::parse(R"([{"diagnostics":{"ruleDocumentationUrl":"OLD"}}])")}});
  (void)c.request("mgf/serverStatus", nullptr);
  ASSERT_EQ(pulls().size(), 1u) << "the changes meanwhile ask once more";
  c.send({{"jsonrpc", "2.0"},
          {"id", pulls()[0]["id"]},
          {"result", Json::parse(R"([{"diagnostics":{"ruleDocumentationUrl":"NEW"}}])")}});
  const Json st = c.request("mgf/serverStatus", nullptr)["result"]["settings"];
  EXPECT_EQ(st["pulled"]["diagnostics"]["ruleDocumentationUrl"], "NEW");
  EXPECT_EQ(st["pullRequests"], 3);
}

TEST(Configuration, TablesOfTheUsersEntriesAreTakenWhole) {
  // An entry removed from `contexts` or `lint.rules` in a later source goes; other objects
  // merge key by key.
  TestClient c;
  c.initialize(Json::parse(R"({"workspace":{"configuration":true}})"),
               Json::parse(R"({"contexts":{"lib.inc":"scene.mgf"},
                               "lint":{"rules":{"MGF205":"off"},"select":["all"]}})"));
  const Json ask = last_pull(c);
  ASSERT_TRUE(ask.is_object());
  c.send({{"jsonrpc", "2.0"},
          {"id", ask["id"]},
          {"result", Json::parse(R"([{"contexts":{},"lint":{"rules":{"MGF201":"warning"}}}])")}});
  const Json effective = c.request("mgf/serverStatus", nullptr)["result"]["settings"]["effective"];
  EXPECT_EQ(effective["contexts"], Json::object());
  EXPECT_EQ(effective["lint"], Json::parse(R"({"rules":{"MGF201":"warning"},"select":["all"]})"));
  // A later `lint` that is not an object stands (and is reported), rather than failing.
  c.notify("workspace/didChangeConfiguration", Json::parse(R"({"settings":{"mgf":{"lint":1}}})"));
  const Json status = c.request("mgf/serverStatus", nullptr);
  ASSERT_TRUE(status.contains("result")) << status.dump();
  EXPECT_TRUE(status["result"]["settings"]["effective"].is_object());
}

// A setting the user clears is sent as null (the VS Code extension sends every key): it replaces
// what initialize said, so the default is in force again, for plain keys and whole tables alike
// (found by review: the extension used to leave cleared keys out, and they kept their old value).
TEST(Configuration, NullsClearWhatOlderSourcesSaid) {
  TestClient c;
  c.initialize(Json::parse(R"({"workspace":{"configuration":true}})"),
               Json::parse(R"({"lint":{"select":["MGF1"],"rules":{"MGF101":"error"}},
                               "includerContext":false,"contexts":{"a.mgf":"b.mgf"},
                               "preload":["/lib.mgf"]})"));
  const Json ask = last_pull(c);
  ASSERT_TRUE(ask.is_object());
  c.send({{"jsonrpc", "2.0"},
          {"id", ask["id"]},
          {"result", Json::parse(R"([{"lint":{"select":null,"extendSelect":null,"ignore":null,
                                              "rules":null},
                                       "includerContext":true,"contexts":null,"preload":null,
                                       "includePath":null}])")}});
  const Json effective = c.request("mgf/serverStatus", nullptr)["result"]["settings"]["effective"];
  EXPECT_FALSE(effective["lint"].contains("select")) << effective.dump();
  EXPECT_TRUE(effective["lint"]["rules"].is_null()) << effective.dump();
  EXPECT_EQ(effective["includerContext"], true);
  EXPECT_TRUE(effective["contexts"].is_null()) << effective.dump();
  EXPECT_FALSE(effective.contains("preload")) << effective.dump();
  // And the analysis runs with the defaults: MGF101 is a warning again, not the error it was.
  c.open(kUri, "Sph a 1\n");
  c.flush();
  bool warned = false;
  for (const Json& m : c.received())
    if (m.value("method", "") == "textDocument/publishDiagnostics")
      for (const Json& d : m["params"]["diagnostics"])
        if (d["code"] == "MGF101") warned = d["severity"] == 2;
  EXPECT_TRUE(warned);
}

TEST(Configuration, NoPullWithoutClientSupport) {
  TestClient c;
  c.initialize(Json::object(), Json::parse(R"({"x":1})"));
  for (const Json& m : c.received())
    EXPECT_FALSE(m.contains("method") && m.contains("id")) << m.dump();
  EXPECT_EQ(c.request("mgf/serverStatus", nullptr)["result"]["settings"]["effective"],
            Json::parse(R"({"x":1})"));
}

TEST(WatchedFiles, RegisteredDynamicallyAndEventsReanalyse) {
  TestClient c;
  c.initialize(
      Json::parse(R"({"workspace":{"didChangeWatchedFiles":{"dynamicRegistration":true}}})"));
  Json reg;
  for (const Json& m : c.received())
    if (m.value("method", "") == "client/registerCapability") reg = m;
  ASSERT_TRUE(reg.is_object());
  const Json& r = reg["params"]["registrations"][0];
  EXPECT_EQ(r["method"], "workspace/didChangeWatchedFiles");
  std::set<std::string> globs;
  for (const Json& w : r["registerOptions"]["watchers"]) globs.insert(w["globPattern"]);
  EXPECT_TRUE(globs.count("**/*.mgf"));
  EXPECT_TRUE(globs.count("**/*.inc")) << "the suffix the specification suggests for includes";
  EXPECT_TRUE(globs.count("**/*.ies"));
  c.send({{"jsonrpc", "2.0"}, {"id", reg["id"]}, {"result", nullptr}});
  c.open(kUri, "sph a 1\n");
  c.flush();
  c.notify(
      "workspace/didChangeWatchedFiles",
      Json::parse(
          R"({"changes":[{"uri":"file:///scene/lib.mgf","type":2},{"uri":"file:///scene/x.mgf","type":3}]})"));
  const Json st = c.request("mgf/serverStatus", nullptr)["result"];
  EXPECT_EQ(st["watchedFiles"]["registered"], true);
  EXPECT_EQ(st["watchedFiles"]["events"], 2);
  EXPECT_EQ(st["watchedFiles"]["recent"][1],
            Json::parse(R"({"uri":"file:///scene/x.mgf","type":3})"));
  EXPECT_EQ(st["diagnostics"]["documents"][kUri]["pending"], true)
      << "open documents are re-analysed";
  TestClient without;
  without.initialize();
  for (const Json& m : without.received())
    EXPECT_NE(m.value("method", ""), "client/registerCapability");
}

// The same session, byte-split in many ways, gives the same replies.
TEST(Framing, WholeSessionIsIndependentOfReadSizes) {
  std::string transcript;
  const auto add = [&](Json m) { transcript += frame_message(dump_compact(m)); };
  add({{"jsonrpc", "2.0"},
       {"id", 1},
       {"method", "initialize"},
       {"params", {{"capabilities", Json::object()}}}});
  add({{"jsonrpc", "2.0"}, {"method", "initialized"}, {"params", Json::object()}});
  add({{"jsonrpc", "2.0"},
       {"method", "textDocument/didOpen"},
       {"params",
        {{"textDocument",
          {{"uri", kUri},
           {"languageId", "mgf"},
           {"version", 1},
           {"text", "sph \xc3\xa9 1 2\n"}}}}}});
  add({{"jsonrpc", "2.0"},
       {"id", 2},
       {"method", "textDocument/hover"},
       {"params", hover_params(kUri, 0, 7)}});
  transcript += "Content-Length: 3\r\n\r\n{x}";
  add({{"jsonrpc", "2.0"}, {"id", 3}, {"method", "shutdown"}});
  std::vector<Json> reference;
  for (std::size_t chunk : {0u, 1u, 2u, 3u, 7u, 16u, 61u}) {
    TestClient c(chunk);
    c.send_bytes(transcript);
    c.flush();
    std::vector<Json> got;
    for (const Json& m : c.received())
      if (m.value("method", "") != "window/logMessage") got.push_back(m);
    if (reference.empty()) {
      reference = got;
      ASSERT_EQ(reference.size(), 5u);
      // The hover needs the document's model: it is analysed first, so its diagnostics are
      // published before the answer (and not again when the debounce would have run).
      EXPECT_EQ(reference[1]["method"], "textDocument/publishDiagnostics");
      EXPECT_TRUE(reference[2].contains("result"));
      EXPECT_EQ(error_of(reference[3]), kParseError);
    } else {
      EXPECT_EQ(got, reference) << "chunk " << chunk;
    }
  }
}

}  // namespace
}  // namespace mgf::lsp::test

namespace mgf::lsp::test {
namespace {

std::vector<std::string> codes_and_severities(const Json& published) {
  std::vector<std::string> out;
  for (const Json& d : published["diagnostics"])
    out.push_back(d["code"].get<std::string>() + "/" + std::to_string(d["severity"].get<int>()));
  return out;
}

// The client's lint settings are mgflint's command line: they select, ignore and re-level rules
// over the configuration file; bad entries are reported to the user once, not silently dropped.
TEST(Analysis, ClientLintSettingsApplyLikeTheCommandLine) {
  const std::string text = "Sph a 1\n#note\n";  // MGF101 (warning), MGF114 (warning)
  {
    TestClient c;
    c.initialize(Json::object(),
                 Json::parse(R"({"lint": {"ignore": ["MGF114"], "rules": {"MGF101": "error"}}})"));
    c.open(kUri, text);
    c.flush();
    EXPECT_EQ(codes_and_severities(c.last_diagnostics(kUri)),
              (std::vector<std::string>{"MGF101/1"}));
  }
  {
    TestClient c;
    c.initialize(Json::object(),
                 Json::parse(R"({"lint": {"select": ["syntax"], "ignore": ["MGF1O1"]}})"));
    c.open(kUri, text);
    c.flush();
    EXPECT_EQ(codes_and_severities(c.last_diagnostics(kUri)),
              (std::vector<std::string>{"MGF101/2", "MGF114/2"}));
    const auto shown = c.notifications("window/showMessage");
    ASSERT_EQ(shown.size(), 1u);
    EXPECT_NE(shown[0]["message"].get<std::string>().find("MGF1O1"), std::string::npos);
    // Another analysis does not show the same problem again.
    c.notify("textDocument/didChange", {{"textDocument", {{"uri", kUri}, {"version", 2}}},
                                        {"contentChanges", {{{"text", text + "\n"}}}}});
    c.flush();
    EXPECT_EQ(c.notifications("window/showMessage").size(), 1u);
  }
  {
    // A rule beside its family singles it out, whatever order JSON keeps the keys in (sorted,
    // here: "comment-needs-space" before "syntax").
    TestClient c;
    c.initialize(
        Json::object(),
        Json::parse(R"({"lint": {"rules": {"syntax": "off", "comment-needs-space": "error"}}})"));
    c.open(kUri, text);
    c.flush();
    EXPECT_EQ(codes_and_severities(c.last_diagnostics(kUri)),
              (std::vector<std::string>{"MGF114/1"}));
  }
  {
    // Two spellings of one rule with different severities cannot be ordered (the keys arrive
    // sorted): neither applies, and the user is told; the same severity twice is no conflict.
    TestClient c;
    c.initialize(Json::object(),
                 Json::parse(R"({"lint": {"rules": {"MGF101": "error", "unknown-entity": "off",
                                 "mgf101": "error", "MGF114": "error",
                                 "comment-needs-space": "error"}}})"));
    c.open(kUri, text);
    c.flush();
    EXPECT_EQ(codes_and_severities(c.last_diagnostics(kUri)),
              (std::vector<std::string>{"MGF101/2", "MGF114/1"}));
    const auto shown = c.notifications("window/showMessage");
    ASSERT_EQ(shown.size(), 1u);
    const auto message = shown[0]["message"].get<std::string>();
    EXPECT_NE(message.find("\"MGF101\", \"mgf101\" and \"unknown-entity\" name the same rule"),
              std::string::npos)
        << message;
    EXPECT_EQ(message.find("MGF114"), std::string::npos) << message;
  }
  {
    // Many bad entries are one message, not one pop-up each (found by review).
    Json select = Json::array();
    for (int i = 0; i < 2000; ++i) select.push_back("junk" + std::to_string(i));
    TestClient c;
    c.initialize(Json::object(), Json{{"lint", {{"select", select}}}});
    c.open(kUri, text);
    c.flush();
    const auto shown = c.notifications("window/showMessage");
    ASSERT_EQ(shown.size(), 1u);
    const auto message = shown[0]["message"].get<std::string>();
    EXPECT_NE(message.find("junk0"), std::string::npos) << message.substr(0, 500);
    EXPECT_NE(message.find("and 1997 more"), std::string::npos) << message.substr(0, 500);
    // Every selector was skipped: the default selection stays (found by review: no rule ran).
    EXPECT_EQ(codes_and_severities(c.last_diagnostics(kUri)),
              (std::vector<std::string>{"MGF101/2", "MGF114/2"}));
  }
  for (const char* bad : {R"({"lint": {"select": "all"}})", R"({"lint": {"select": ["MGF1O1"]}})",
                          R"({"lint": {"select": [7]}})"}) {
    // A string for the list, a typo, a number: the problem is shown and every rule still runs.
    TestClient c;
    c.initialize(Json::object(), Json::parse(bad));
    c.open(kUri, text);
    c.flush();
    EXPECT_EQ(codes_and_severities(c.last_diagnostics(kUri)),
              (std::vector<std::string>{"MGF101/2", "MGF114/2"}))
        << bad;
    EXPECT_EQ(c.notifications("window/showMessage").size(), 1u) << bad;
  }
  {
    // An empty list, as written, selects nothing.
    TestClient c;
    c.initialize(Json::object(), Json::parse(R"({"lint": {"select": []}})"));
    c.open(kUri, text);
    c.flush();
    EXPECT_EQ(c.last_diagnostics(kUri)["diagnostics"], Json::array());
    EXPECT_TRUE(c.notifications("window/showMessage").empty());
  }
}

// A scene on disk: the nearest .mgflint.json applies (as for mgflint), and an include that is
// open in the editor is read from its buffer, not from the disk.
// A preload's include that cannot be read is a problem shown once, however its path and line
// change as the preload is edited (found by review: a pop-up per letter typed).
TEST(Analysis, APreloadsFailingIncludeIsShownOnce) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("mgfls_preload_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string lib = (dir / "lib.mgf").string();
  std::ofstream(lib, std::ios::binary) << "m paint =\n\trd .5\ni missing.mgf\n";
  const std::string scene_uri = analysis::path_to_uri((dir / "scene.mgf").string());
  const std::string lib_uri = analysis::path_to_uri(lib);
  TestClient c;
  c.initialize(Json::object(), Json{{"preload", {lib}}});
  c.open(scene_uri, "m paint\nm typo\n");
  c.flush();
  c.open(lib_uri, "m paint =\n\trd .5\ni missing.mgf\n");
  int version = 1;
  for (const char* typed : {"mi", "mis", "\n\ni miss"}) {
    c.notify("textDocument/didChange",
             {{"textDocument", {{"uri", lib_uri}, {"version", ++version}}},
              {"contentChanges",
               {{{"text", std::string("m paint =\n\trd .5\ni ") + typed + ".mgf\n"}}}}});
    c.flush();
    c.notify("textDocument/didChange",
             {{"textDocument", {{"uri", scene_uri}, {"version", version}}},
              {"contentChanges", {{{"text", "m paint\nm typo\n" + std::string(version, '\n')}}}}});
    c.flush();
  }
  std::string logged;
  for (const Json& m : c.notifications("window/logMessage"))
    logged += m["message"].get<std::string>();
  EXPECT_NE(logged.find("cannot read `mis.mgf`"), std::string::npos) << "analysed as edited";
  const auto shown = c.notifications("window/showMessage");
  ASSERT_EQ(shown.size(), 1u);
  EXPECT_NE(shown[0]["message"].get<std::string>().find("in a preload file"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// Relative preload and include-path settings are the workspace folder's, like the includer
// contexts, not the server's working directory (found by review: Neovim starts the server where
// it was itself started).
TEST(Analysis, RelativePathSettingsAreTheWorkspaces) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("mgfls_relative_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "inc");
  std::ofstream(dir / "pre.mgf", std::ios::binary) << "m paint =\n\trd .5\n";
  std::ofstream(dir / "inc" / "verts.mgf", std::ios::binary) << "v a =\n\tp 0 0 0\n";
  ASSERT_NE(std::filesystem::current_path(), dir);
  const std::string scene_uri = analysis::path_to_uri((dir / "scene.mgf").string());
  TestClient c;
  c.initialize(Json::object(), Json{{"preload", {"pre.mgf"}}, {"includePath", {"inc"}}},
               analysis::path_to_uri(dir.string()));
  c.open(scene_uri, "i verts.mgf\nm paint\nsph a 1\n");
  c.flush();
  EXPECT_EQ(c.last_diagnostics(scene_uri)["diagnostics"], Json::array())
      << c.last_diagnostics(scene_uri).dump();
  EXPECT_TRUE(c.notifications("window/showMessage").empty());
  std::filesystem::remove_all(dir);
}

// An unsaved buffer (no file on disk yet) is found whichever way an include spells its path:
// `./new.mgf` and `sub/../new.mgf` as well as `new.mgf` (found by review: only the last was).
TEST(Analysis, AnUnsavedBufferIsFoundUnderAnySpellingOfItsPath) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("mgfls_unsaved_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "sub");
  const std::string new_uri = analysis::path_to_uri((dir / "new.mgf").string());
  const std::string main_uri = analysis::path_to_uri((dir / "main.mgf").string());
  TestClient c;
  c.initialize();
  c.open(new_uri, "v a =\n\tp 0 0 0\n");
  for (const std::string include : {"new.mgf", "./new.mgf", ".//new.mgf", "sub/../new.mgf"}) {
    c.open(main_uri, "i " + include + "\nsph a 1\n");
    c.flush();
    EXPECT_EQ(published(c.last_diagnostics(main_uri)), std::vector<std::string>{}) << include;
    c.notify("textDocument/didClose", {{"textDocument", {{"uri", main_uri}}}});
  }
  std::filesystem::remove_all(dir);
}

TEST(Analysis, ConfigFileAndOpenIncludesAreUsed) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("mgfls_analysis_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name, std::ios::binary) << text;
  };
  write(".mgflint.json", R"({"ignore": ["unused-definition"]})");
  write("lib.mgf", "v a =\n\tp 0 0 0\n");
  write("main.mgf", "i lib.mgf\nsph a 1\nsph b 1\n");
  const std::string main_uri = analysis::path_to_uri((dir / "main.mgf").string());
  const std::string lib_uri = analysis::path_to_uri((dir / "lib.mgf").string());
  TestClient c;
  c.initialize();
  c.open(main_uri, "i lib.mgf\nsph a 1\nsph b 1\n");
  c.flush();
  EXPECT_EQ(published(c.last_diagnostics(main_uri)), (std::vector<std::string>{"MGF201@2:4"}));
  // The buffer of lib.mgf defines b too (unsaved): main.mgf is analysed again and sees it.
  c.open(lib_uri, "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\n");
  c.notify("textDocument/didChange",
           {{"textDocument", {{"uri", lib_uri}, {"version", 2}}},
            {"contentChanges", {{{"text", "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nsph b 1\n\n"}}}}});
  c.flush();
  EXPECT_EQ(published(c.last_diagnostics(main_uri)), std::vector<std::string>{});
  EXPECT_EQ(published(c.last_diagnostics(lib_uri)), std::vector<std::string>{}) << "configured off";
  // Without the configuration file, the unused-definition rule is back for the library (which
  // has a surface of its own, so its definitions are checked at all). The library is analysed
  // through the open main.mgf that includes it (no workspace folder needed), where `a` is used.
  std::filesystem::remove(dir / ".mgflint.json");
  c.notify("textDocument/didChange",
           {{"textDocument", {{"uri", lib_uri}, {"version", 3}}},
            {"contentChanges",
             {{{"text", "v a =\n\tp 0 0 0\nv c =\n\tp 1 0 0\nv d =\n\tp 0 1 0\nsph d 1\n"}}}}});
  c.flush();
  EXPECT_EQ(published(c.last_diagnostics(main_uri)), (std::vector<std::string>{"MGF201@2:4"}));
  EXPECT_EQ(published(c.last_diagnostics(lib_uri)), (std::vector<std::string>{"MGF205@2:2"}));
  std::filesystem::remove_all(dir);
}

// A folder of scene files under the temporary directory, removed at the end of the test.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / (name + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
  }
  std::string uri(const std::string& name) const {
    return analysis::path_to_uri((path_ / name).string());
  }

 private:
  std::filesystem::path path_;
};

// The hover text at a position of `uri`.
std::string hover_at(TestClient& c, const std::string& uri, std::uint32_t line,
                     std::uint32_t character) {
  const Json r = c.request(
      "textDocument/hover",
      {{"textDocument", {{"uri", uri}}}, {"position", {{"line", line}, {"character", character}}}});
  return r["result"]["contents"]["value"].get<std::string>();
}

// Related locations are client URIs, in the encoding's columns of their own file: the document's
// (open) and an included file's on disk, in a folder whose name needs percent-encoding.
TEST(Diagnostics, RelatedLocationsNameFilesByTheirUris) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("mgfls related " + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string part = "# caf\xc3\xa9\nsph q 1 # \xc3\xa9t\xc3\xa9\n";
  std::ofstream(dir / "part.mgf", std::ios::binary) << part;
  const std::string main_text = "i part.mgf\n";
  std::ofstream(dir / "main.mgf", std::ios::binary) << main_text;
  const std::string main_uri = analysis::path_to_uri((dir / "main.mgf").string());
  const std::string part_uri = analysis::path_to_uri((dir / "part.mgf").string());
  ASSERT_NE(main_uri.find("%20"), std::string::npos);
  TestClient c;
  c.initialize(
      Json::parse(R"({"textDocument":{"publishDiagnostics":{"relatedInformation":true}}})"));
  c.open(main_uri, main_text);
  c.flush();
  const Json in_main = c.last_diagnostics(main_uri);
  ASSERT_EQ(published(in_main), (std::vector<std::string>{"MGF308@0:2"}));
  const Json in_part = c.last_diagnostics(part_uri);
  const Json* error = nullptr;
  for (const Json& d : in_part["diagnostics"])
    if (!error && d["severity"] == 1) error = &d;
  ASSERT_TRUE(error);
  // MGF308 names the included file's first error where that file's own publication has it (in
  // UTF-16 columns after the non-ASCII bytes: the trailing comment `# été` is 5 code units).
  const Json& first_error = in_main["diagnostics"][0]["relatedInformation"][0]["location"];
  EXPECT_EQ(first_error["uri"], part_uri);
  EXPECT_EQ(first_error["range"], (*error)["range"]);
  EXPECT_EQ(first_error["range"]["end"]["character"], 13);
  // ... and the included file's findings point back at the include line, in the open document.
  const Json& from = (*error)["relatedInformation"].back()["location"];
  EXPECT_EQ(from["uri"], main_uri);
  EXPECT_EQ(from["range"]["start"], (Json{{"line", 0}, {"character", 2}}));
}

// Included files that are open, or read by several open documents, keep the diagnostics their
// own analysis (or the remaining readers') gives, through edits and closes of the others.
TEST(Diagnostics, OpenAndSharedIncludedFilesKeepTheirDiagnostics) {
  const ScratchDir dir("mgfls_shared_");
  dir.write("lib.mgf", "m wood =\n\trd .5\nsph q 1\n");
  dir.write("a.mgf", "i lib.mgf\nm wood\n");
  dir.write("b.mgf", "i lib.mgf\n");
  const auto uri = [&](const std::string& name) { return dir.uri(name); };
  TestClient c;
  c.initialize();
  c.open(uri("a.mgf"), "i lib.mgf\nm wood\n");
  c.flush();
  EXPECT_EQ(published(c.last_diagnostics(uri("lib.mgf"))),
            (std::vector<std::string>{"MGF201@2:4"}));
  // Open the library and edit it: its own analysis publishes it, and the includer's analysis
  // that follows must leave that alone (it cleared it).
  c.open(uri("lib.mgf"), "m wood =\n\trd .5\nsph q 1\n");
  c.notify("textDocument/didChange",
           {{"textDocument", {{"uri", uri("lib.mgf")}, {"version", 2}}},
            {"contentChanges", {{{"text", "m oak =\n\trd .5\nsph q 1\n"}}}}});
  c.flush();
  Json lib = c.last_diagnostics(uri("lib.mgf"));
  EXPECT_EQ(lib["version"], 2);
  EXPECT_EQ(published(lib), (std::vector<std::string>{"MGF201@2:4"}));
  EXPECT_EQ(published(c.last_diagnostics(uri("a.mgf"))),
            (std::vector<std::string>{"MGF308@0:2", "MGF203@1:2"}))
      << "the buffer renamed the material";
  // Closing the library without saving: the includer reads the disk again, and publishes the
  // library's findings as an included file's.
  c.notify("textDocument/didClose", {{"textDocument", {{"uri", uri("lib.mgf")}}}});
  c.flush();
  EXPECT_EQ(published(c.last_diagnostics(uri("a.mgf"))), (std::vector<std::string>{"MGF308@0:2"}));
  lib = c.last_diagnostics(uri("lib.mgf"));
  EXPECT_FALSE(lib.contains("version"));
  EXPECT_EQ(published(lib), (std::vector<std::string>{"MGF201@2:4"}));
  // Two open scenes read the library; closing one leaves its findings published.
  c.open(uri("b.mgf"), "i lib.mgf\n");
  c.flush();
  c.notify("textDocument/didClose", {{"textDocument", {{"uri", uri("a.mgf")}}}});
  c.flush();
  EXPECT_EQ(published(c.last_diagnostics(uri("lib.mgf"))),
            (std::vector<std::string>{"MGF201@2:4"}));
  c.notify("textDocument/didClose", {{"textDocument", {{"uri", uri("b.mgf")}}}});
  c.flush();
  EXPECT_TRUE(c.last_diagnostics(uri("lib.mgf"))["diagnostics"].empty()) << "no reader left";
}

// A hover says which version of a name it is, of how many, in the order they were made, also when
// an include read again makes its own version current again (which takes the versions made
// between its reads off the chain from the latest: the hover said "version 3 of 2").
TEST(Hover, VersionsAreCountedInTheOrderMade) {
  const ScratchDir dir("mgfls_versions_");
  dir.write("x.mgf", "v q =\n\tp 2 0 0\n");
  const std::string uri = dir.uri("main.mgf");
  TestClient c;
  c.initialize();
  c.open(uri, "v q =\n\tp 0 0 0\ni x.mgf\nv q =\n\tp 1 0 0\ni x.mgf\nsph q 1\n");
  c.flush();
  EXPECT_NE(hover_at(c, uri, 0, 2).find("(version 1 of 3)"), std::string::npos);
  EXPECT_NE(hover_at(c, uri, 3, 2).find("(version 3 of 3)"), std::string::npos);
}

// An include's hover counts what the file defines through its own includes too.
TEST(Hover, AnIncludeDefinesWhatItsIncludesDefine) {
  const ScratchDir dir("mgfls_nested_");
  dir.write("lamp.mgf", "i bulb.mgf\nm black =\n\trd .1\n");
  dir.write("bulb.mgf", "v a =\n\tp 0 0 0\n");
  dir.write("empty.mgf", "# nothing\n");
  const std::string uri = dir.uri("main.mgf");
  TestClient c;
  c.initialize();
  c.open(uri, "i lamp.mgf\ni empty.mgf\n");
  c.flush();
  EXPECT_NE(hover_at(c, uri, 0, 3)
                .find("defines, with the files it includes, 1 material (`black`); 1 vertex (`a`)"),
            std::string::npos)
      << hover_at(c, uri, 0, 3);
  EXPECT_NE(hover_at(c, uri, 1, 3).find("defines no colours, materials or vertices"),
            std::string::npos);
}

}  // namespace
}  // namespace mgf::lsp::test
