// The one place the server includes nlohmann-json, plus the few helpers its LSP mapping needs.
//
// nlohmann-json 3.11 (Debian 12) has no std::optional support, and LSP distinguishes an absent
// field from `null` (clients reject `"range": null` where the schema says `range?: Range`). The
// helpers here write optional fields only when they have a value and read them as absent when
// missing or null. Readers are strict about types: a present field of the wrong type throws
// InvalidParamsError, which the dispatcher answers with the JSON-RPC InvalidParams error.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mgf::lsp {

using Json = nlohmann::json;

// Thrown while decoding parameters that do not match the schema.
class InvalidParamsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The member `key` of object `j`, or null when `j` is not an object or lacks a non-null `key`.
const Json* member(const Json& j, std::string_view key);

// Follows a path of object members ("capabilities", "general", ...); null when any step is missing.
const Json* member_path(const Json& j, std::initializer_list<std::string_view> path);

// Required members; throw InvalidParamsError when missing or of the wrong type.
const Json& require_member(const Json& j, std::string_view key);
std::string require_string(const Json& j, std::string_view key);
std::uint32_t require_uint32(const Json& j, std::string_view key);
std::int64_t require_int(const Json& j, std::string_view key);

// Optional members: nullopt when absent or null; InvalidParamsError when of the wrong type.
std::optional<std::string> optional_string(const Json& j, std::string_view key);
std::optional<std::int64_t> optional_int(const Json& j, std::string_view key);
// A boolean capability flag: false when absent, null or not a boolean (capabilities are advisory,
// so a malformed flag means "not supported" rather than an error).
bool flag(const Json& j, std::initializer_list<std::string_view> path);

// Writes `j[key] = *value` only when `value` holds one.
template <typename T>
void set_optional(Json& j, const char* key, const std::optional<T>& value) {
  if (value) j[key] = *value;
}

// Serialises for the wire: compact, and invalid UTF-8 in strings replaced by U+FFFD instead of
// throwing (document text and file names may be arbitrary bytes).
std::string dump_compact(const Json& j);

}  // namespace mgf::lsp
