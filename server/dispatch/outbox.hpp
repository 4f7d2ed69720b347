// Everything the server sends: replies, error replies, notifications, its own requests to the
// client (with their response callbacks), and log messages.
//
// One writer, one lock: every message is framed and written whole under the lock, so bytes of two
// messages never interleave whichever thread writes. Requests to the client get ids of their own
// ("mgfls/1", ...) that cannot collide with the client's; their callbacks run on the dispatch
// thread when the response arrives.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <string_view>

#include "server/protocol/json.hpp"
#include "server/transport/framing.hpp"

namespace mgf::lsp {

enum class LogLevel { Error = 1, Warning = 2, Info = 3, Log = 4 };  // LSP MessageType values

// Called with the response's `result` (ok) or `error` (not ok).
using ResponseCallback = std::function<void(bool ok, const Json& result_or_error)>;

class Outbox {
 public:
  // `write` receives framed messages; `log_sink` receives log lines for stderr (one call per line,
  // without the newline). Both must be callable from any thread.
  Outbox(WriteFunction write, std::function<void(std::string_view)> log_sink);

  // The response to request `id`. Callable from any thread, like notify() and log(): each
  // message is written whole, under a lock. What becomes of a failed write is the injected
  // write function's affair.
  void reply(const Json& id, Json result);
  // An error response; `code` is a JSON-RPC or LSP error code (protocol/types.hpp).
  void reply_error(const Json& id, int code, std::string_view message);
  // A notification to the client.
  void notify(std::string_view method, Json params);
  // Sends a message already serialised as JSON (one the caller built without a Json value).
  void send_serialized(const std::string& message);
  // Sends a request to the client. Not thread-safe with respect to route_response(): call both
  // from the dispatch thread.
  void request(std::string_view method, Json params, ResponseCallback on_response);
  // Delivers a response from the client; returns false when its id matches no request of ours.
  bool route_response(const Json& message);

  // Logs to stderr and, once `window/logMessage` may be sent (after initialize), to the client.
  void log(LogLevel level, std::string_view message);
  void set_client_logging(bool enabled) { client_logging_ = enabled; }

  std::size_t messages_written() const { return written_; }

 private:
  void send(const Json& message);

  WriteFunction write_;
  std::function<void(std::string_view)> log_sink_;
  std::mutex write_mutex_;
  std::map<std::string, ResponseCallback> pending_;  // by serialised id
  std::uint64_t next_id_ = 1;
  bool client_logging_ = false;
  std::size_t written_ = 0;
};

}  // namespace mgf::lsp
