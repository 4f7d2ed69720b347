#include "server/server.hpp"

#include <signal.h>

#include <cerrno>
#include <chrono>
#include <thread>
#include <utility>

#include "server/features/features.hpp"

#ifndef MGF_VERSION
#define MGF_VERSION "0"
#endif

namespace mgf::lsp {

Server::Server(ServerOptions options)
    : options_(std::move(options)),
      outbox_(options_.write, options_.log_sink),
      session_(outbox_, inbox_),
      diagnostics_(session_),
      dispatcher_(table_, inbox_, outbox_) {
  session_.diagnostics = &diagnostics_;
  register_lifecycle(table_, session_, {"mgfls", MGF_VERSION});
  register_text_sync(table_, session_);
  register_hover(table_, session_);
  register_definition(table_, session_);
  register_references(table_, session_);
  register_document_highlight(table_, session_);
  register_document_symbol(table_, session_);
  register_document_link(table_, session_);
  register_folding_range(table_, session_);
  register_completion(table_, session_);
  register_signature_help(table_, session_);
  register_code_action(table_, session_);
  register_rename(table_, session_);
  register_workspace_symbol(table_, session_);
  register_configuration(table_, session_);
  register_watched_files(table_, session_);
  register_server_status(table_, session_);
}

Server::~Server() {
  if (reader_thread_.joinable()) reader_thread_.join();
}

void Server::receive(Frame frame) {
  inbox_.receive(std::move(frame));
}

void Server::dispatch(Incoming item) {
  dispatcher_.handle(std::move(item));
}

void Server::pump() {
  while (dispatcher_.lifecycle() != Lifecycle::Exited) {
    auto item = inbox_.pop(DiagnosticsScheduler::Clock::now());
    if (!item) break;
    dispatch(std::move(*item));
  }
  if (dispatcher_.lifecycle() != Lifecycle::Exited)
    diagnostics_.run_due(DiagnosticsScheduler::Clock::now());
}

void Server::flush() {
  if (dispatcher_.lifecycle() != Lifecycle::Exited)
    diagnostics_.run_due(DiagnosticsScheduler::Clock::now(), /*all=*/true);
}

int Server::run(ReadFunction read) {
  reader_thread_ = std::thread(
      [this, reader = MessageReader(std::move(read), options_.max_message_bytes)]() mutable {
        for (;;) {
          Frame frame = reader.next();
          if (frame.status == FrameStatus::EndOfInput) break;
          const bool last = frame.status == FrameStatus::TruncatedInput;
          inbox_.receive(std::move(frame));
          if (last) break;
        }
        inbox_.close();
      });

  // The client process, when initialize named one, is looked for every few seconds.
  constexpr auto kClientCheck = std::chrono::seconds(2);
  auto next_client_check = DiagnosticsScheduler::Clock::now() + kClientCheck;
  while (dispatcher_.lifecycle() != Lifecycle::Exited) {
    auto deadline = diagnostics_.next_deadline();
    if (session_.client_process && (!deadline || next_client_check < *deadline))
      deadline = next_client_check;
    auto item = inbox_.pop(deadline);
    if (item) {
      dispatch(std::move(*item));
    } else if (inbox_.closed_and_empty()) {
      dispatcher_.end_of_input();
      break;
    }
    const auto now = DiagnosticsScheduler::Clock::now();
    if (session_.client_process && now >= next_client_check) {
      next_client_check = now + kClientCheck;
      // (EPERM: it exists, as another user's process.)
      if (::kill(static_cast<pid_t>(*session_.client_process), 0) != 0 && errno == ESRCH) {
        dispatcher_.client_gone(*session_.client_process);
        break;
      }
    }
    if (dispatcher_.lifecycle() != Lifecycle::Exited) diagnostics_.run_due(now);
  }
  if (options_.on_exit) options_.on_exit(dispatcher_.exit_code());
  return dispatcher_.exit_code();
}

}  // namespace mgf::lsp
