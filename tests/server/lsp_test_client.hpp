// An in-process LSP client for transcript tests: it frames what it sends, pushes the bytes
// through the server's real MessageReader (in chunks of a chosen size, to exercise every byte
// split), dispatches synchronously, and parses the server's framed output back into messages.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "server/server.hpp"

namespace mgf::lsp::test {

class TestClient {
 public:
  // `chunk` is how many bytes each read returns (0: everything at once).
  explicit TestClient(std::size_t chunk = 0,
                      std::size_t max_message_bytes = kDefaultMaxMessageBytes);

  // Frames `body` and feeds it (and anything else given) through the reader, then dispatches.
  void send_bytes(const std::string& bytes);
  void send(const Json& message) { send_bytes(frame_message(dump_compact(message))); }

  // Sends a request and returns the server's response to it (fails the test if none).
  Json request(std::string_view method, Json params);
  Json request_with_id(const Json& id, std::string_view method, Json params);
  void notify(std::string_view method, Json params);

  // initialize + initialized with `capabilities`; returns the initialize result.
  // `root_uri` is the workspace folder (none when empty).
  Json initialize(Json capabilities = Json::object(), Json init_options = nullptr,
                  const std::string& root_uri = "");
  void open(const std::string& uri, const std::string& text, std::int64_t version = 1);
  // Runs every pending analysis now.
  void flush() { server_.flush(); }

  // Every message the server sent, in order; and filters over them.
  const std::vector<Json>& received() const { return received_; }
  std::vector<Json> notifications(std::string_view method) const;
  // The params of the last publishDiagnostics for `uri`; null if none.
  Json last_diagnostics(const std::string& uri) const;
  const std::vector<std::string>& logs() const { return logs_; }
  std::size_t bad_frames() const { return bad_frames_; }
  void clear() { received_.clear(); }

  Server& server() { return server_; }

 private:
  void on_write(std::string_view bytes);

  std::size_t chunk_;
  std::vector<Json> received_;
  std::vector<std::string> logs_;
  std::size_t bad_frames_ = 0;
  std::size_t max_message_bytes_;
  int next_id_ = 1;
  Server server_;
};

// An LSP range literal.
Json range(std::uint32_t l0, std::uint32_t c0, std::uint32_t l1, std::uint32_t c1);

}  // namespace mgf::lsp::test
