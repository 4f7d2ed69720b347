// libFuzzer target for the language server's framing and dispatch: any byte stream a client
// could send, split into reads of any size, must be answered without crashing, hanging or
// leaking, and the server's output and state must keep their invariants:
//   * every message written is one well-formed frame holding a JSON-RPC 2.0 object that is either
//     a notification/request (with a string method) or a response (id + exactly one of
//     result/error);
//   * every open document's line table equals one rebuilt from its text.
// The first input byte chooses the read size and whether an `initialize` handshake is sent first
// (so the fuzzer reaches the features without having to discover the lifecycle).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "server/server.hpp"

namespace {

void require(bool ok) {
  if (!ok) std::abort();
}

void check_frame(std::string_view bytes) {
  std::string copy(bytes);
  std::size_t at = 0;
  mgf::lsp::MessageReader reader([&](char* buffer, std::size_t size) {
    const std::size_t n = std::min(size, copy.size() - at);
    std::copy_n(copy.data() + at, n, buffer);
    at += n;
    return n;
  });
  mgf::lsp::Frame f = reader.next();
  require(f.status == mgf::lsp::FrameStatus::Message);
  require(reader.next().status == mgf::lsp::FrameStatus::EndOfInput);
  const auto j = mgf::lsp::Json::parse(f.body, nullptr, false);
  require(j.is_object() && j.value("jsonrpc", "") == "2.0");
  if (j.contains("method")) {
    require(j["method"].is_string());
  } else {
    require(j.contains("id"));
    require(j.contains("result") != j.contains("error"));
    if (j.contains("error"))
      require(j["error"]["code"].is_number_integer() && j["error"]["message"].is_string());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mgf::lsp;
  if (size == 0) return 0;
  const std::uint8_t control = data[0];
  const std::size_t chunk = control & 0x0f;  // 0: whole reads
  const bool handshake = control & 0x10;
  const bool utf8 = control & 0x20;
  std::string input(reinterpret_cast<const char*>(data + 1), size - 1);
  if (handshake) {
    const std::string caps = utf8 ? R"({"general":{"positionEncodings":["utf-8"]}})" : "{}";
    input =
        frame_message(R"({"jsonrpc":"2.0","id":0,"method":"initialize","params":{"capabilities":)" +
                      caps + "}}") +
        frame_message(R"({"jsonrpc":"2.0","method":"initialized","params":{}})") + input;
  }

  Server server(
      {[](std::string_view b) { check_frame(b); }, {}, /*max_message_bytes=*/1 << 20, {}});
  std::size_t at = 0;
  MessageReader reader(
      [&](char* buffer, std::size_t n) {
        n = std::min(n, input.size() - at);
        if (chunk) n = std::min(n, chunk);
        std::copy_n(input.data() + at, n, buffer);
        at += n;
        return n;
      },
      1 << 20);
  for (;;) {
    Frame f = reader.next();
    if (f.status == FrameStatus::EndOfInput) break;
    const bool last = f.status == FrameStatus::TruncatedInput;
    server.receive(std::move(f));
    server.pump();
    if (last) break;
  }
  server.flush();
  for (const auto& [uri, doc] : server.session().documents)
    require(doc.lines().starts() == LineTable(doc.text()).starts());
  server.end_of_input();
  require(server.lifecycle() == Lifecycle::Exited);
  return 0;
}
