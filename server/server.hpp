// The language server assembled: transport → inbox → dispatcher → features, plus the loop that
// drives them. Two threads in production: a reader that frames and parses messages (and records
// cancellations the moment they arrive), and the dispatch thread that handles them in order and
// runs debounced analyses when the queue is idle. Handlers never run concurrently, so features
// need no locks.
//
// Tests drive the same object without threads: receive() what a client would send, pump() to
// dispatch everything queued, and flush() to run pending analyses without waiting for debounce.
#pragma once

#include <functional>
#include <memory>
#include <string_view>
#include <thread>

#include "server/dispatch/dispatcher.hpp"
#include "server/dispatch/inbox.hpp"
#include "server/dispatch/method_table.hpp"
#include "server/dispatch/outbox.hpp"
#include "server/features/diagnostics.hpp"
#include "server/features/session.hpp"
#include "server/transport/framing.hpp"

namespace mgf::lsp {

struct ServerOptions {
  WriteFunction write;                             // framed messages to the client
  std::function<void(std::string_view)> log_sink;  // log lines (stderr in production); may be empty
  std::size_t max_message_bytes = kDefaultMaxMessageBytes;
  // Called on the dispatch thread as soon as `exit` has been handled, before run() returns. The
  // executable passes a function that ends the process, since the reader may be blocked in
  // read(2) on a pipe the client keeps open. When empty, run() returns and the reader thread is
  // joined by ~Server(), which therefore waits for the input to end (tests close their pipe).
  std::function<void(int exit_code)> on_exit;
};

class Server {
 public:
  explicit Server(ServerOptions options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  // Production loop: reads through `read` until `exit` or end of input. Returns the exit code
  // (0 after shutdown + exit, 1 otherwise). Call at most once; `read` must stay callable until
  // it returns 0 or the Server is destroyed.
  int run(ReadFunction read);

  // Test interface (single thread). receive() is the reader's half, pump() the dispatcher's.
  void receive(Frame frame);
  void receive_body(std::string body) { receive(Frame{FrameStatus::Message, std::move(body), {}}); }
  void pump();   // dispatches every queued item and runs the analyses that are due
  void flush();  // runs every pending analysis now
  void end_of_input() { dispatcher_.end_of_input(); }

  Lifecycle lifecycle() const { return dispatcher_.lifecycle(); }
  int exit_code() const { return dispatcher_.exit_code(); }
  const Session& session() const { return session_; }
  const Dispatcher& dispatcher() const { return dispatcher_; }
  const DiagnosticsScheduler& diagnostics() const { return diagnostics_; }
  const MethodTable& methods() const { return table_; }

 private:
  void dispatch(Incoming item);

  std::thread reader_thread_;
  ServerOptions options_;
  Outbox outbox_;
  Inbox inbox_;
  Session session_;
  DiagnosticsScheduler diagnostics_;
  MethodTable table_;
  Dispatcher dispatcher_;
};

}  // namespace mgf::lsp
