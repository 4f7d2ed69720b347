#include "server/dispatch/method_table.hpp"

#include <stdexcept>
#include <utility>

namespace mgf::lsp {

void MethodTable::add(MethodEntry entry) {
  if (index_.count(entry.method))
    throw std::logic_error("method registered twice: " + entry.method);
  index_.emplace(entry.method, entries_.size());
  entries_.push_back(std::move(entry));
}

void MethodTable::add_request(std::string method, RequestHandler handler, Advertiser advertise) {
  add({std::move(method), std::move(handler), {}, std::move(advertise)});
}

void MethodTable::add_notification(std::string method, NotificationHandler handler,
                                   Advertiser advertise) {
  add({std::move(method), {}, std::move(handler), std::move(advertise)});
}

const MethodEntry* MethodTable::find(std::string_view method) const {
  const auto it = index_.find(method);
  return it == index_.end() ? nullptr : &entries_[it->second];
}

Json MethodTable::capabilities() const {
  Json caps = Json::object();
  for (const MethodEntry& e : entries_)
    if (e.advertise) e.advertise(caps);
  return caps;
}

std::vector<std::string> MethodTable::methods() const {
  std::vector<std::string> out;
  for (const MethodEntry& e : entries_) out.push_back(e.method);
  return out;
}

}  // namespace mgf::lsp
