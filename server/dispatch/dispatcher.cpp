#include "server/dispatch/dispatcher.hpp"

#include <exception>
#include <string>
#include <utility>

#include "server/protocol/types.hpp"

namespace mgf::lsp {
namespace {

using namespace error_code;

bool valid_id(const Json& id) {
  return id.is_string() || id.is_number_integer();
}

}  // namespace

Dispatcher::Dispatcher(const MethodTable& table, Inbox& inbox, Outbox& outbox)
    : table_(table), inbox_(inbox), out_(outbox) {}

void Dispatcher::end_of_input() {
  if (lifecycle_ == Lifecycle::Exited) return;
  out_.log(LogLevel::Info, lifecycle_ == Lifecycle::ShutDown
                               ? "input closed after shutdown"
                               : "input closed without shutdown/exit; exiting with status 1");
  exit_code_ = lifecycle_ == Lifecycle::ShutDown ? 0 : 1;
  lifecycle_ = Lifecycle::Exited;
}

void Dispatcher::client_gone(long process_id) {
  if (lifecycle_ == Lifecycle::Exited) return;
  out_.log(LogLevel::Info, "the client process " + std::to_string(process_id) +
                               " has exited; exiting with status 1");
  exit_code_ = 1;
  lifecycle_ = Lifecycle::Exited;
}

void Dispatcher::handle(Incoming item) {
  if (lifecycle_ == Lifecycle::Exited) return;
  switch (item.status) {
    case FrameStatus::Message:
      break;
    case FrameStatus::BadHeader:
    case FrameStatus::TooLarge:
      // No id can be known: JSON-RPC answers such errors with id null.
      out_.log(LogLevel::Error, item.parse_error);
      out_.reply_error(nullptr, kInvalidRequest, item.parse_error);
      return;
    case FrameStatus::TruncatedInput:
      out_.log(LogLevel::Error, item.parse_error);
      return;
    case FrameStatus::EndOfInput:
      return;
  }
  if (!item.parse_error.empty()) {
    out_.log(LogLevel::Error, item.parse_error);
    out_.reply_error(nullptr, kParseError, item.parse_error);
    return;
  }

  Json& m = item.message;
  const Json* id = m.is_object() && m.contains("id") ? &m["id"] : nullptr;
  const bool id_ok = id && valid_id(*id);
  const auto invalid = [&](std::string_view why) {
    out_.log(LogLevel::Error, std::string("invalid message: ") + std::string(why));
    out_.reply_error(id_ok ? *id : Json(nullptr), kInvalidRequest, why);
    if (id_ok) inbox_.finished(*id);
  };

  if (!m.is_object())
    return invalid(m.is_array() ? "batch messages are not supported by LSP"
                                : "a message must be a JSON object");
  const Json* version = member(m, "jsonrpc");
  if (!version || *version != "2.0") return invalid("'jsonrpc' must be \"2.0\"");
  const Json* method = m.contains("method") ? &m["method"] : nullptr;
  if (!method) {
    // A response to one of our requests.
    if (id && (m.contains("result") || m.contains("error"))) {
      // The callback is a feature's (the configuration pull applies settings): its failure is
      // logged like a notification handler's, and the session goes on.
      try {
        if (!out_.route_response(m))
          out_.log(LogLevel::Warning, "response to an unknown request " + id->dump());
      } catch (const std::exception& e) {
        ++handler_failures_;
        out_.log(LogLevel::Error, std::string("internal error handling a response: ") + e.what());
      } catch (...) {
        ++handler_failures_;
        out_.log(LogLevel::Error, "internal error handling a response: unknown exception");
      }
      return;
    }
    // Nothing to answer to: a malformed response gets no reply (it would have no id to go to).
    out_.log(LogLevel::Error, "invalid message: neither a request, a notification nor a response");
    return;
  }
  if (!method->is_string()) return invalid("'method' must be a string");
  if (id && !id_ok) return invalid("'id' must be an integer or a string");
  // `"params": null` is not JSON-RPC, but clients send it for parameterless methods (shutdown).
  if (m.contains("params") && !m["params"].is_object() && !m["params"].is_array() &&
      !m["params"].is_null())
    return invalid("'params' must be an object or an array");

  const std::string name = method->get<std::string>();
  Json params = m.contains("params") ? std::move(m["params"]) : Json();
  if (id) {
    const Json request_id = *id;
    handle_request(request_id, name, params);
    inbox_.finished(request_id);
  } else {
    handle_notification(name, params);
  }
}

void Dispatcher::handle_request(const Json& id, const std::string& method, Json& params) {
  if (lifecycle_ == Lifecycle::Uninitialized && method != "initialize")
    return out_.reply_error(id, kServerNotInitialized,
                            "the server is not initialized: '" + method + "' before 'initialize'");
  if (lifecycle_ == Lifecycle::Running && method == "initialize")
    return out_.reply_error(id, kInvalidRequest, "'initialize' may be sent only once");
  if (lifecycle_ == Lifecycle::ShutDown)
    return out_.reply_error(id, kInvalidRequest, "'" + method + "' after 'shutdown'");
  const MethodEntry* entry = table_.find(method);
  if (!entry || !entry->request)
    return out_.reply_error(id, kMethodNotFound, "unknown method '" + method + "'");
  if (inbox_.cancelled(id)) return out_.reply_error(id, kRequestCancelled, "request cancelled");

  const RequestContext context{id, [this, &id] { return inbox_.cancelled(id); }};
  try {
    Json result = entry->request(params, context);
    if (method == "initialize") lifecycle_ = Lifecycle::Running;
    if (method == "shutdown") lifecycle_ = Lifecycle::ShutDown;
    out_.reply(id, std::move(result));
  } catch (const InvalidParamsError& e) {
    out_.reply_error(id, kInvalidParams, "invalid parameters for '" + method + "': " + e.what());
  } catch (const nlohmann::json::exception& e) {
    out_.reply_error(id, kInvalidParams, "invalid parameters for '" + method + "': " + e.what());
  } catch (const ResponseError& e) {
    out_.reply_error(id, e.code(), e.what());
  } catch (const std::exception& e) {
    ++handler_failures_;
    out_.log(LogLevel::Error, "internal error in '" + method + "': " + e.what());
    out_.reply_error(id, kInternalError, "internal error in '" + method + "': " + e.what());
  } catch (...) {
    ++handler_failures_;
    out_.log(LogLevel::Error, "internal error in '" + method + "': unknown exception");
    out_.reply_error(id, kInternalError, "internal error in '" + method + "'");
  }
}

void Dispatcher::handle_notification(const std::string& method, Json& params) {
  if (method == "exit") {
    exit_code_ = lifecycle_ == Lifecycle::ShutDown ? 0 : 1;
    lifecycle_ = Lifecycle::Exited;
    return;
  }
  if (lifecycle_ != Lifecycle::Running) {
    out_.log(LogLevel::Log, "notification '" + method + "' dropped: " +
                                (lifecycle_ == Lifecycle::Uninitialized ? "before 'initialize'"
                                                                        : "after 'shutdown'"));
    return;
  }
  const MethodEntry* entry = table_.find(method);
  if (!entry || !entry->notification) {
    if (method.rfind("$/", 0) != 0)
      out_.log(LogLevel::Warning, "unknown notification '" + method + "' ignored");
    return;
  }
  try {
    entry->notification(params);
  } catch (const InvalidParamsError& e) {
    out_.log(LogLevel::Error, "invalid parameters for '" + method + "': " + e.what());
  } catch (const nlohmann::json::exception& e) {
    out_.log(LogLevel::Error, "invalid parameters for '" + method + "': " + e.what());
  } catch (const std::exception& e) {
    ++handler_failures_;
    out_.log(LogLevel::Error, "internal error in '" + method + "': " + e.what());
  } catch (...) {
    ++handler_failures_;
    out_.log(LogLevel::Error, "internal error in '" + method + "': unknown exception");
  }
}

}  // namespace mgf::lsp
