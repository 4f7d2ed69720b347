#include "server/protocol/json.hpp"

#include <limits>

namespace mgf::lsp {
namespace {

[[noreturn]] void fail(std::string_view key, std::string_view what) {
  throw InvalidParamsError("'" + std::string(key) + "' " + std::string(what));
}

}  // namespace

const Json* member(const Json& j, std::string_view key) {
  if (!j.is_object()) return nullptr;
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return nullptr;
  return &*it;
}

const Json* member_path(const Json& j, std::initializer_list<std::string_view> path) {
  const Json* at = &j;
  for (std::string_view key : path) {
    at = member(*at, key);
    if (!at) return nullptr;
  }
  return at;
}

const Json& require_member(const Json& j, std::string_view key) {
  if (!j.is_object())
    throw InvalidParamsError("expected an object with '" + std::string(key) + "'");
  const Json* m = member(j, key);
  if (!m) fail(key, "is missing");
  return *m;
}

std::string require_string(const Json& j, std::string_view key) {
  const Json& m = require_member(j, key);
  if (!m.is_string()) fail(key, "must be a string");
  return m.get<std::string>();
}

std::uint32_t require_uint32(const Json& j, std::string_view key) {
  const Json& m = require_member(j, key);
  // Non-negative integers parse as number_unsigned; a negative one would wrap in get<unsigned>.
  if (!m.is_number_unsigned() || m.get<std::uint64_t>() > std::numeric_limits<std::uint32_t>::max())
    fail(key, "must be an integer from 0 to 2^32-1");
  return static_cast<std::uint32_t>(m.get<std::uint64_t>());
}

std::int64_t require_int(const Json& j, std::string_view key) {
  const Json& m = require_member(j, key);
  if (!m.is_number_integer() ||
      (m.is_number_unsigned() &&
       m.get<std::uint64_t>() >
           static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())))
    fail(key, "must be an integer");
  return m.get<std::int64_t>();
}

std::optional<std::string> optional_string(const Json& j, std::string_view key) {
  const Json* m = member(j, key);
  if (!m) return std::nullopt;
  if (!m->is_string()) fail(key, "must be a string");
  return m->get<std::string>();
}

std::optional<std::int64_t> optional_int(const Json& j, std::string_view key) {
  if (!member(j, key)) return std::nullopt;
  return require_int(j, key);
}

bool flag(const Json& j, std::initializer_list<std::string_view> path) {
  const Json* m = member_path(j, path);
  return m && m->is_boolean() && m->get<bool>();
}

std::string dump_compact(const Json& j) {
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace mgf::lsp
