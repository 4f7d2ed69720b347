// The hand-over between the thread that reads messages and the thread that dispatches them, and
// the bookkeeping that must happen at read time rather than at dispatch time:
//
// * `$/cancelRequest` is recorded the moment it is read, so a request still waiting in the queue
//   (or polling its token while it runs) sees the cancellation before it is processed;
// * document changes are counted per URI while they wait, so diagnostics work for a document that
//   already has a newer change queued is recognised as stale and dropped.
//
// Both threads may call every method; all state is under one mutex.
#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>

#include "server/protocol/json.hpp"
#include "server/transport/framing.hpp"

namespace mgf::lsp {

struct Incoming {
  FrameStatus status = FrameStatus::Message;  // Message, or the framing problem to answer
  Json message;                               // with Message: the parsed body (discarded on a
                                              // JSON parse error, see parse_error)
  std::string parse_error;  // non-empty: the body was not valid JSON (or the frame's error text)
  std::string change_uri;   // non-empty for didChange/didClose: counted as pending for that URI
};

class Inbox {
 public:
  using Clock = std::chrono::steady_clock;

  // Parses a frame into an Incoming item, records cancellations, requests in flight and pending
  // changes, and queues it. Called by the reader thread.
  void receive(Frame frame);
  // No more input will arrive; pop() returns nullopt once the queue is empty.
  void close();

  // Waits for the next item until `deadline` (no deadline: until an item arrives or the inbox is
  // closed). Returns nullopt on timeout or when closed and empty.
  std::optional<Incoming> pop(std::optional<Clock::time_point> deadline);
  bool closed_and_empty() const;

  // Request bookkeeping (ids compare by their JSON serialisation, so 1 and "1" differ).
  bool cancelled(const Json& id) const;
  void finished(const Json& id);  // the request has been answered
  // Records a cancellation for a request in flight; ignores ids that are not (answered or unknown).
  void cancel(const Json& id);

  // Changes for `uri` read but not yet dispatched.
  std::size_t pending_changes(const std::string& uri) const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Incoming> queue_;
  bool closed_ = false;
  std::set<std::string> in_flight_;
  std::set<std::string> cancelled_;
  std::map<std::string, std::size_t> pending_changes_;
};

}  // namespace mgf::lsp
