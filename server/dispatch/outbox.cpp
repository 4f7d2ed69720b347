#include "server/dispatch/outbox.hpp"

#include <utility>

namespace mgf::lsp {

Outbox::Outbox(WriteFunction write, std::function<void(std::string_view)> log_sink)
    : write_(std::move(write)), log_sink_(std::move(log_sink)) {}

void Outbox::send(const Json& message) {
  const std::string framed = frame_message(dump_compact(message));
  std::lock_guard lock(write_mutex_);
  write_(framed);
  ++written_;
}

void Outbox::send_serialized(const std::string& message) {
  const std::string framed = frame_message(message);
  std::lock_guard lock(write_mutex_);
  write_(framed);
  ++written_;
}

void Outbox::reply(const Json& id, Json result) {
  send({{"jsonrpc", "2.0"}, {"id", id}, {"result", std::move(result)}});
}

void Outbox::reply_error(const Json& id, int code, std::string_view message) {
  send({{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", message}}}});
}

void Outbox::notify(std::string_view method, Json params) {
  send({{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}});
}

void Outbox::request(std::string_view method, Json params, ResponseCallback on_response) {
  const Json id = "mgfls/" + std::to_string(next_id_++);
  pending_.emplace(id.dump(), std::move(on_response));
  send({{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", std::move(params)}});
}

bool Outbox::route_response(const Json& message) {
  const auto it = pending_.find(message["id"].dump());
  if (it == pending_.end()) return false;
  ResponseCallback callback = std::move(it->second);
  pending_.erase(it);
  if (const Json* result = member(message, "result"); result || message.contains("result")) {
    callback(true, message["result"]);
  } else {
    callback(false, message.contains("error") ? message["error"] : Json());
  }
  return true;
}

void Outbox::log(LogLevel level, std::string_view message) {
  static constexpr std::string_view kNames[] = {"", "error", "warning", "info", "log"};
  if (log_sink_) {
    std::string line = "mgfls: ";
    line += kNames[static_cast<int>(level)];
    line += ": ";
    line += message;
    log_sink_(line);
  }
  if (client_logging_)
    notify("window/logMessage", {{"type", static_cast<int>(level)}, {"message", message}});
}

}  // namespace mgf::lsp
