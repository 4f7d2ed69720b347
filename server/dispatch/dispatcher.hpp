// JSON-RPC 2.0 validation, the LSP lifecycle, method lookup and the exception firewall: the
// dispatcher turns one incoming item into handler calls and replies, and never lets anything a
// client sends escape as an exception or end the process.
//
// Lifecycle (LSP 3.17 "Lifecycle Messages"):
//   before `initialize`   requests get ServerNotInitialized, notifications are dropped (`exit`
//                         excepted);
//   `initialize`          at most once (a second one gets InvalidRequest);
//   after `shutdown`      requests get InvalidRequest, notifications other than `exit` are dropped;
//   `exit`                ends the session with exit code 0 after `shutdown`, 1 without.
// Unknown requests get MethodNotFound; unknown notifications are logged, `$/` ones ignored
// silently (the specification allows servers to ignore them).
#pragma once

#include "server/dispatch/inbox.hpp"
#include "server/dispatch/method_table.hpp"
#include "server/dispatch/outbox.hpp"

namespace mgf::lsp {

enum class Lifecycle { Uninitialized, Running, ShutDown, Exited };

class Dispatcher {
 public:
  // The table, inbox and outbox must outlive the dispatcher. Single-threaded: call handle() from
  // the dispatch thread only.
  Dispatcher(const MethodTable& table, Inbox& inbox, Outbox& outbox);

  // Validates one message and runs its handler or routes its response, replying as needed.
  // Nothing a handler throws escapes (it becomes an error reply or a log line); only a failure
  // of the outbox's own write function can.
  void handle(Incoming item);

  Lifecycle lifecycle() const { return lifecycle_; }
  // Valid once lifecycle() is Exited.
  int exit_code() const { return exit_code_; }
  // End of input without `exit`: the session ends as an `exit` would end it now.
  void end_of_input();
  // The client process is gone (initialize's processId): exits with status 1, as a client that
  // closed the input without shutdown would have it.
  void client_gone(long process_id);

  // Counters for tests and `mgf/serverStatus`.
  std::size_t handler_failures() const { return handler_failures_; }

 private:
  void handle_request(const Json& id, const std::string& method, Json& params);
  void handle_notification(const std::string& method, Json& params);

  const MethodTable& table_;
  Inbox& inbox_;
  Outbox& out_;
  Lifecycle lifecycle_ = Lifecycle::Uninitialized;
  int exit_code_ = 1;
  std::size_t handler_failures_ = 0;
};

}  // namespace mgf::lsp
