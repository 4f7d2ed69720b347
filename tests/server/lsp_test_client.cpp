#include "tests/server/lsp_test_client.hpp"

#include <algorithm>

namespace mgf::lsp::test {

TestClient::TestClient(std::size_t chunk, std::size_t max_message_bytes)
    : chunk_(chunk),
      max_message_bytes_(max_message_bytes),
      server_(ServerOptions{[this](std::string_view b) { on_write(b); },
                            [this](std::string_view l) { logs_.emplace_back(l); },
                            max_message_bytes,
                            {}}) {}

void TestClient::on_write(std::string_view bytes) {
  std::string copy(bytes);
  std::size_t at = 0;
  MessageReader reader([&](char* buffer, std::size_t size) {
    const std::size_t n = std::min(size, copy.size() - at);
    std::copy_n(copy.data() + at, n, buffer);
    at += n;
    return n;
  });
  Frame f = reader.next();
  Json j = f.status == FrameStatus::Message ? Json::parse(f.body, nullptr, false) : Json();
  if (f.status != FrameStatus::Message || j.is_discarded() ||
      reader.next().status != FrameStatus::EndOfInput) {
    ++bad_frames_;
    ADD_FAILURE() << "the server wrote a malformed frame: " << copy.substr(0, 200);
    return;
  }
  received_.push_back(std::move(j));
}

void TestClient::send_bytes(const std::string& bytes) {
  std::size_t at = 0;
  MessageReader reader(
      [&](char* buffer, std::size_t size) {
        std::size_t n = std::min(size, bytes.size() - at);
        if (chunk_) n = std::min(n, chunk_);
        std::copy_n(bytes.data() + at, n, buffer);
        at += n;
        return n;
      },
      max_message_bytes_);
  for (;;) {
    Frame f = reader.next();
    if (f.status == FrameStatus::EndOfInput) break;
    const bool last = f.status == FrameStatus::TruncatedInput;
    server_.receive(std::move(f));
    if (last) break;
  }
  server_.pump();
}

Json TestClient::request_with_id(const Json& id, std::string_view method, Json params) {
  send({{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", std::move(params)}});
  for (auto it = received_.rbegin(); it != received_.rend(); ++it)
    if (it->contains("id") && (*it)["id"] == id && !it->contains("method")) return *it;
  ADD_FAILURE() << "no response to " << method << " id " << id.dump();
  return Json();
}

Json TestClient::request(std::string_view method, Json params) {
  return request_with_id(next_id_++, method, std::move(params));
}

void TestClient::notify(std::string_view method, Json params) {
  send({{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}});
}

Json TestClient::initialize(Json capabilities, Json init_options, const std::string& root_uri) {
  Json params = {{"processId", nullptr},
                 {"rootUri", root_uri.empty() ? Json(nullptr) : Json(root_uri)},
                 {"capabilities", std::move(capabilities)}};
  if (!init_options.is_null()) params["initializationOptions"] = std::move(init_options);
  Json response = request("initialize", std::move(params));
  notify("initialized", Json::object());
  return response.value("result", Json());
}

void TestClient::open(const std::string& uri, const std::string& text, std::int64_t version) {
  notify("textDocument/didOpen",
         {{"textDocument",
           {{"uri", uri}, {"languageId", "mgf"}, {"version", version}, {"text", text}}}});
}

std::vector<Json> TestClient::notifications(std::string_view method) const {
  std::vector<Json> out;
  for (const Json& m : received_)
    if (m.contains("method") && m["method"] == method && !m.contains("id"))
      out.push_back(m["params"]);
  return out;
}

Json TestClient::last_diagnostics(const std::string& uri) const {
  for (auto it = received_.rbegin(); it != received_.rend(); ++it)
    if (it->value("method", "") == "textDocument/publishDiagnostics" &&
        (*it)["params"]["uri"] == uri)
      return (*it)["params"];
  return nullptr;
}

Json range(std::uint32_t l0, std::uint32_t c0, std::uint32_t l1, std::uint32_t c1) {
  return {{"start", {{"line", l0}, {"character", c0}}}, {"end", {{"line", l1}, {"character", c1}}}};
}

}  // namespace mgf::lsp::test
