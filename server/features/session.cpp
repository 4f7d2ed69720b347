#include "server/features/session.hpp"

#include <string>
#include <vector>

namespace mgf::lsp {

Json Settings::effective() const {
  Json merged = initialization_options.is_object() ? initialization_options : Json::object();
  if (pushed.is_object()) merged.merge_patch(pushed);
  if (pulled.is_object()) merged.merge_patch(pulled);
  // Settings that are tables of the user's own entries are taken whole from the latest source
  // that has them: merged key by key, an entry deleted from the settings could never go.
  static const std::vector<std::vector<std::string>> kWhole = {{"contexts"}, {"lint", "rules"}};
  for (const auto& path : kWhole) {
    for (const Json* source : {&pulled, &pushed, &initialization_options}) {
      const Json* v = source;
      for (const std::string& key : path) {
        v = v->is_object() && v->contains(key) ? &(*v)[key] : nullptr;
        if (!v) break;
      }
      if (!v) continue;
      // Where the merge left something other than an object on the way (a later `"lint": 1`),
      // that stands, and the configuration reports it.
      Json* target = &merged;
      for (const std::string& key : path) {
        if (!target->is_object()) {
          target = nullptr;
          break;
        }
        target = &(*target)[key];
      }
      if (target) *target = *v;
      break;
    }
  }
  return merged;
}

std::string uri_to_path(std::string_view uri) {
  constexpr std::string_view kScheme = "file://";
  if (uri.substr(0, kScheme.size()) != kScheme) return {};
  uri.remove_prefix(kScheme.size());
  // file://host/path: only the empty host and localhost name this machine.
  if (!uri.empty() && uri[0] != '/') {
    const std::size_t slash = uri.find('/');
    if (uri.substr(0, slash) != "localhost") return {};
    uri.remove_prefix(slash == std::string_view::npos ? uri.size() : slash);
  }
  std::string path;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    const auto hex = [](char c) -> int {
      if (c >= '0' && c <= '9') return c - '0';
      if ((c | 0x20) >= 'a' && (c | 0x20) <= 'f') return (c | 0x20) - 'a' + 10;
      return -1;
    };
    if (uri[i] == '%' && i + 2 < uri.size() && hex(uri[i + 1]) >= 0 && hex(uri[i + 2]) >= 0) {
      path += static_cast<char>(hex(uri[i + 1]) * 16 + hex(uri[i + 2]));
      i += 2;
    } else {
      path += uri[i];
    }
  }
  return path;
}

}  // namespace mgf::lsp
