// The one table of methods the server implements. Features register their handlers here, each
// with the piece of `ServerCapabilities` it stands for; `initialize` answers with the capabilities
// built from this table, so what is advertised and what is implemented cannot drift apart.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "server/protocol/json.hpp"

namespace mgf::lsp {

// Lets a long-running request notice `$/cancelRequest`; handlers that poll it throw
// ResponseError(kRequestCancelled) when it returns true.
struct RequestContext {
  const Json& id;
  std::function<bool()> cancelled;
};

// Thrown by a handler to answer with a specific JSON-RPC error.
class ResponseError : public std::runtime_error {
 public:
  ResponseError(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

// Handlers receive `params` by reference and may move parts out of it (document text). A missing
// `params` member arrives as null. Handlers may throw: InvalidParamsError or a json exception
// (wrong parameter types) become InvalidParams, ResponseError its code, anything else
// InternalError; the server keeps running in every case.
using RequestHandler = std::function<Json(Json& params, const RequestContext& context)>;
using NotificationHandler = std::function<void(Json& params)>;
// Adds this method's part to the `capabilities` object of the initialize result.
using Advertiser = std::function<void(Json& capabilities)>;

struct MethodEntry {
  std::string method;
  RequestHandler request;            // set for requests
  NotificationHandler notification;  // set for notifications
  Advertiser advertise;              // may be empty
};

class MethodTable {
 public:
  // Registration happens once, before the first message; a method may be registered only once.
  void add_request(std::string method, RequestHandler handler, Advertiser advertise = {});
  void add_notification(std::string method, NotificationHandler handler, Advertiser advertise = {});

  const MethodEntry* find(std::string_view method) const;
  // Applies every advertiser, in registration order, to an empty object.
  Json capabilities() const;
  std::vector<std::string> methods() const;

 private:
  void add(MethodEntry entry);
  std::vector<MethodEntry> entries_;
  std::map<std::string, std::size_t, std::less<>> index_;
};

}  // namespace mgf::lsp
