#include "server/tool/check.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <vector>

#include "grammar/syntax/scanner.hpp"
#include "lint/source_file.hpp"
#include "server/server.hpp"

namespace mgf::lsp {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Captures the server's messages and parses them back.
struct Capture {
  std::vector<Json> messages;
  std::size_t bad_frames = 0;
  void write(std::string_view bytes) {
    std::string copy(bytes);
    std::size_t at = 0;
    MessageReader reader([&](char* buffer, std::size_t size) {
      const std::size_t n = std::min(size, copy.size() - at);
      std::copy_n(copy.data() + at, n, buffer);
      at += n;
      return n;
    });
    Frame f = reader.next();
    Json j = f.status == FrameStatus::Message ? Json::parse(f.body, nullptr, false) : Json();
    if (f.status != FrameStatus::Message || j.is_discarded() ||
        reader.next().status != FrameStatus::EndOfInput)
      ++bad_frames;
    else
      messages.push_back(std::move(j));
  }
};

}  // namespace

int run_check(const std::string& path) {
  lint::SourceFile file;
  std::string problem;
  if (!file.open(path, problem)) {
    fmt::print(stderr, "mgfls: {}: {}\n", path, problem);
    return 2;
  }
  const std::string text(file.text());
  std::error_code ec;
  const std::string uri = "file://" + std::filesystem::absolute(path, ec).string();

  Capture capture;
  std::vector<std::string> logs;
  Server server({[&](std::string_view b) { capture.write(b); },
                 [&](std::string_view line) { logs.emplace_back(line); },
                 kDefaultMaxMessageBytes,
                 {}});
  int id = 0;
  const auto send = [&](Json message) {
    server.receive_body(dump_compact(message));
    server.pump();
  };
  const auto request = [&](std::string_view method, Json params) {
    send({{"jsonrpc", "2.0"}, {"id", ++id}, {"method", method}, {"params", std::move(params)}});
  };
  const auto notify = [&](std::string_view method, Json params) {
    send({{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}});
  };
  std::vector<std::string> failures;
  const auto count_errors = [&](std::size_t from) {
    std::size_t errors = 0;
    for (std::size_t i = from; i < capture.messages.size(); ++i)
      if (capture.messages[i].contains("error")) {
        ++errors;
        if (failures.size() < 10) failures.push_back(capture.messages[i].dump());
      }
    return errors;
  };

  fmt::print("mgfls --check {}: {} bytes\n", path, text.size());
  auto t0 = Clock::now();
  request("initialize",
          {{"processId", nullptr}, {"rootUri", nullptr}, {"capabilities", Json::object()}});
  notify("initialized", Json::object());
  notify("textDocument/didOpen",
         {{"textDocument", {{"uri", uri}, {"languageId", "mgf"}, {"version", 1}, {"text", text}}}});
  server.flush();
  std::size_t diagnostics = 0;
  for (const Json& m : capture.messages)
    if (m.value("method", "") == "textDocument/publishDiagnostics")
      diagnostics = m["params"]["diagnostics"].size();
  fmt::print("open + diagnostics: {:.1f} ms, {} diagnostics\n", ms_since(t0), diagnostics);

  // A hover on every word (bounded, so huge files finish): positions from the server's own line
  // table, in UTF-16 as the session negotiated.
  const Document& doc = server.session().documents.begin()->second;
  t0 = Clock::now();
  std::size_t hovers = 0, answered = 0;
  const std::size_t before_hovers = capture.messages.size();
  syntax::Scanner scanner(doc.text());
  syntax::LogicalLine line;
  while (scanner.next(line) && hovers < 50000) {
    for (const auto& token : line.tokens) {
      const ClientPosition p = doc.client_position(token.start(), PositionEncoding::Utf16);
      request("textDocument/hover", {{"textDocument", {{"uri", uri}}},
                                     {"position", {{"line", p.line}, {"character", p.character}}}});
      ++hovers;
      answered += !capture.messages.back().value("result", Json()).is_null();
    }
  }
  const std::size_t hover_errors = count_errors(before_hovers);
  fmt::print("hover: {} words, {} with documentation, {} errors, {:.1f} ms\n", hovers, answered,
             hover_errors, ms_since(t0));

  // An insertion and its deletion at the start of lines spread over the file (at most 2000, since
  // each edit of a huge buffer moves its tail), then the text must be the original again.
  t0 = Clock::now();
  const std::uint32_t total_lines = doc.lines().line_count();
  const std::uint32_t lines = std::min<std::uint32_t>(total_lines, 2000);
  std::int64_t version = 1;
  for (std::uint32_t k = 0; k < lines; ++k) {
    const std::uint32_t l = static_cast<std::uint32_t>(std::uint64_t{k} * total_lines / lines);
    const Json at = {{"line", l}, {"character", 0}};
    const Json after = {{"line", l}, {"character", 1}};
    notify("textDocument/didChange",
           {{"textDocument", {{"uri", uri}, {"version", ++version}}},
            {"contentChanges",
             {{{"range", {{"start", at}, {"end", at}}}, {"text", "x"}},
              {{"range", {{"start", at}, {"end", after}}}, {"text", ""}}}}});
  }
  server.flush();
  const bool same = server.session().documents.begin()->second.text() == text;
  fmt::print("edits: {} lines edited and restored, text {}, {:.1f} ms\n", lines,
             same ? "identical" : "DIFFERENT", ms_since(t0));
  if (!same) failures.push_back("the text after edit + undo differs from the file");

  request("shutdown", nullptr);
  notify("exit", nullptr);
  if (server.exit_code() != 0)
    failures.push_back("exit code " + std::to_string(server.exit_code()));
  if (capture.bad_frames)
    failures.push_back(std::to_string(capture.bad_frames) + " malformed frames");
  if (server.dispatcher().handler_failures())
    failures.push_back(std::to_string(server.dispatcher().handler_failures()) +
                       " handler failures");
  for (const std::string& l : logs)
    if (l.find(": error: ") != std::string::npos && failures.size() < 20) failures.push_back(l);
  if (failures.empty()) {
    fmt::print("ok\n");
    return 0;
  }
  for (const std::string& f : failures) fmt::print("FAILED: {}\n", f);
  return 1;
}

}  // namespace mgf::lsp
