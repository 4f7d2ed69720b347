#include "server/dispatch/inbox.hpp"

#include <utility>

#include "server/protocol/message_parser.hpp"

namespace mgf::lsp {
namespace {

bool valid_id(const Json& id) {
  return id.is_string() || id.is_number_integer();
}

}  // namespace

void Inbox::receive(Frame frame) {
  Incoming item;
  item.status = frame.status;
  if (frame.status != FrameStatus::Message) {
    item.parse_error = std::move(frame.error);
  } else {
    // parse_message consumes the body, so a large didOpen is not held twice while queued.
    try {
      item.message = parse_message(std::move(frame.body));
    } catch (const std::bad_alloc&) {
      // On the reader thread, where nothing else would catch it: the message is lost, the
      // session is not (the dispatcher answers it as it answers invalid JSON).
      item.message = Json(Json::value_t::discarded);
      frame.error = "the message is too large to decode in the memory available";
    }
    if (item.message.is_discarded()) {
      item.parse_error = frame.error.empty() ? "the message is not valid JSON" : frame.error;
      item.message = Json();
    }
  }
  {
    std::lock_guard lock(mutex_);
    if (const Json* method = member(item.message, "method"); method && method->is_string()) {
      const std::string& name = method->get_ref<const std::string&>();
      const Json* id = member(item.message, "id");
      if (name == "$/cancelRequest") {
        if (const Json* target = member_path(item.message, {"params", "id"});
            target && valid_id(*target) && in_flight_.count(target->dump()))
          cancelled_.insert(target->dump());
      } else if (id && valid_id(*id)) {
        in_flight_.insert(id->dump());
      } else if (name == "textDocument/didChange" || name == "textDocument/didClose") {
        if (const Json* uri = member_path(item.message, {"params", "textDocument", "uri"});
            uri && uri->is_string()) {
          item.change_uri = uri->get<std::string>();
          ++pending_changes_[item.change_uri];
        }
      }
    }
    queue_.push_back(std::move(item));
  }
  ready_.notify_one();
}

void Inbox::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  ready_.notify_all();
}

std::optional<Incoming> Inbox::pop(std::optional<Clock::time_point> deadline) {
  std::unique_lock lock(mutex_);
  const auto has_work = [&] { return !queue_.empty() || closed_; };
  if (deadline) {
    if (!ready_.wait_until(lock, *deadline, has_work)) return std::nullopt;
  } else {
    ready_.wait(lock, has_work);
  }
  if (queue_.empty()) return std::nullopt;
  Incoming item = std::move(queue_.front());
  queue_.pop_front();
  if (!item.change_uri.empty()) {
    const auto it = pending_changes_.find(item.change_uri);
    if (it != pending_changes_.end() && --it->second == 0) pending_changes_.erase(it);
  }
  return item;
}

bool Inbox::closed_and_empty() const {
  std::lock_guard lock(mutex_);
  return closed_ && queue_.empty();
}

bool Inbox::cancelled(const Json& id) const {
  std::lock_guard lock(mutex_);
  return cancelled_.count(id.dump()) > 0;
}

void Inbox::finished(const Json& id) {
  std::lock_guard lock(mutex_);
  const std::string key = id.dump();
  in_flight_.erase(key);
  cancelled_.erase(key);
}

void Inbox::cancel(const Json& id) {
  if (!valid_id(id)) return;
  std::lock_guard lock(mutex_);
  if (in_flight_.count(id.dump())) cancelled_.insert(id.dump());
}

std::size_t Inbox::pending_changes(const std::string& uri) const {
  std::lock_guard lock(mutex_);
  const auto it = pending_changes_.find(uri);
  return it == pending_changes_.end() ? 0 : it->second;
}

}  // namespace mgf::lsp
