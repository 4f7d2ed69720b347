// Parsing message bodies, fast for the one case that is large: document text.
//
// nlohmann-json decodes strings one byte at a time through its lexer (about 30 MB/s here), so a
// `didOpen` of a 100 MB scene took seconds before any analysis began. parse_message() first cuts
// every long string literal out of the body, decoding it with a tight loop straight into its final
// buffer, lets nlohmann parse the small remainder, and moves the decoded strings into their
// places. The result is exactly what Json::parse(body) gives: any body the fast path is not sure
// about (an unusual escape, invalid UTF-8, a control character, a long object key, text that
// looks like our placeholder) is parsed by nlohmann alone, which also produces its errors.
#pragma once

#include <string>

#include "server/protocol/json.hpp"

namespace mgf::lsp {

// String literals at least this long (in body bytes) take the fast path.
inline constexpr std::size_t kLongStringBytes = 4096;

// Parses `body` (which it may consume). Returns a discarded value when `body` is not valid JSON,
// like Json::parse(body, nullptr, false). Throws only std::bad_alloc, when the decoded message
// does not fit in memory.
Json parse_message(std::string body);

// How many bodies have taken the fast path so far (all threads); tests check it engages.
std::size_t parse_message_fast_paths();

}  // namespace mgf::lsp
