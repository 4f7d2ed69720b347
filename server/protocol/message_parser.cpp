#include "server/protocol/message_parser.hpp"

#include <atomic>
#include <charconv>
#include <cstring>
#include <string_view>
#include <utility>
#include <vector>

#include "grammar/utf8.hpp"

namespace mgf::lsp {
namespace {

// A body containing this can confuse the substitution, so it is parsed the slow way.
constexpr std::string_view kPlaceholder = "\\u0000mgfls-long-string-";
constexpr char kPlaceholderBytes[] = "\0mgfls-long-string-";
constexpr std::string_view kPlaceholderDecoded{kPlaceholderBytes, sizeof kPlaceholderBytes - 1};

std::atomic<std::size_t> fast_paths{0};

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool read_hex4(const char* p, const char* end, unsigned& out) {
  if (end - p < 4) return false;
  out = 0;
  for (int k = 0; k < 4; ++k) {
    const int v = hex_value(p[k]);
    if (v < 0) return false;
    out = out * 16 + static_cast<unsigned>(v);
  }
  return true;
}

char* put_utf8(char* o, unsigned cp) {
  if (cp < 0x80) {
    *o++ = static_cast<char>(cp);
  } else if (cp < 0x800) {
    *o++ = static_cast<char>(0xc0 | (cp >> 6));
    *o++ = static_cast<char>(0x80 | (cp & 0x3f));
  } else if (cp < 0x10000) {
    *o++ = static_cast<char>(0xe0 | (cp >> 12));
    *o++ = static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
    *o++ = static_cast<char>(0x80 | (cp & 0x3f));
  } else {
    *o++ = static_cast<char>(0xf0 | (cp >> 18));
    *o++ = static_cast<char>(0x80 | ((cp >> 12) & 0x3f));
    *o++ = static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
    *o++ = static_cast<char>(0x80 | (cp & 0x3f));
  }
  return o;
}

// The closing quote of the string literal whose content starts at `p`, or null.
const char* find_close(const char* p, const char* end) {
  while (p < end) {
    const char c = *p;
    if (c == '"') return p;
    p += c == '\\' ? 2 : 1;
  }
  return nullptr;
}

// Decodes the content [p, end) of a string literal into `out`. Returns false when anything in it
// is not plainly valid (the caller then falls back to nlohmann, which reports the error).
bool decode_string(const char* p, const char* end, std::string& out) {
  out.resize(static_cast<std::size_t>(end - p));  // decoded text is never longer
  char* o = out.data();
  const auto* u = reinterpret_cast<const unsigned char*>(p);
  const auto* uend = reinterpret_cast<const unsigned char*>(end);
  while (u < uend) {
    // Plain ASCII runs: the bulk of any document.
    const unsigned char* run = u;
    while (u < uend && *u >= 0x20 && *u < 0x80 && *u != '"' && *u != '\\') ++u;
    std::memcpy(o, run, static_cast<std::size_t>(u - run));
    o += u - run;
    if (u == uend) break;
    const unsigned char c = *u;
    if (c < 0x20 || c == '"') return false;
    if (c >= 0x80) {
      const std::size_t n = utf8::sequence_length(
          std::string_view(reinterpret_cast<const char*>(u), static_cast<std::size_t>(uend - u)),
          0);
      if (n == 0) return false;
      std::memcpy(o, u, n);
      o += n;
      u += n;
      continue;
    }
    // An escape.
    if (uend - u < 2) return false;
    const char e = static_cast<char>(u[1]);
    u += 2;
    switch (e) {
      case '"':
        *o++ = '"';
        break;
      case '\\':
        *o++ = '\\';
        break;
      case '/':
        *o++ = '/';
        break;
      case 'b':
        *o++ = '\b';
        break;
      case 'f':
        *o++ = '\f';
        break;
      case 'n':
        *o++ = '\n';
        break;
      case 'r':
        *o++ = '\r';
        break;
      case 't':
        *o++ = '\t';
        break;
      case 'u': {
        unsigned cp;
        if (!read_hex4(reinterpret_cast<const char*>(u), end, cp)) return false;
        u += 4;
        if (cp >= 0xd800 && cp <= 0xdbff) {
          unsigned low;
          if (uend - u < 6 || u[0] != '\\' || u[1] != 'u' ||
              !read_hex4(reinterpret_cast<const char*>(u + 2), end, low) || low < 0xdc00 ||
              low > 0xdfff)
            return false;
          u += 6;
          cp = 0x10000 + ((cp - 0xd800) << 10) + (low - 0xdc00);
        } else if (cp >= 0xdc00 && cp <= 0xdfff) {
          return false;
        }
        o = put_utf8(o, cp);
        break;
      }
      default:
        return false;
    }
  }
  out.resize(static_cast<std::size_t>(o - out.data()));
  return true;
}

// Replaces placeholder strings by the decoded long strings; returns how many it replaced.
std::size_t substitute(Json& j, std::vector<std::string>& strings) {
  std::size_t n = 0;
  if (j.is_string()) {
    std::string& s = j.get_ref<std::string&>();
    if (s.size() > kPlaceholderDecoded.size() &&
        s.compare(0, kPlaceholderDecoded.size(), kPlaceholderDecoded) == 0) {
      std::size_t index = strings.size();
      const char* digits = s.data() + kPlaceholderDecoded.size();
      const auto [last, ec] = std::from_chars(digits, s.data() + s.size(), index);
      if (ec == std::errc() && last == s.data() + s.size() && index < strings.size()) {
        s = std::move(strings[index]);
        return 1;
      }
    }
  } else if (j.is_object() || j.is_array()) {
    for (auto& element : j) n += substitute(element, strings);
  }
  return n;
}

}  // namespace

Json parse_message(std::string body) {
  if (body.size() < kLongStringBytes || body.find(kPlaceholder) != std::string::npos)
    return Json::parse(body, nullptr, false);
  std::string rest;
  std::vector<std::string> strings;
  std::string decoded;
  const char* const begin = body.data();
  const char* const end = begin + body.size();
  const char* copied = begin;
  for (const char* p = begin; p < end;) {
    p = static_cast<const char*>(std::memchr(p, '"', static_cast<std::size_t>(end - p)));
    if (!p) break;
    const char* close = find_close(p + 1, end);
    if (!close) return Json::parse(body, nullptr, false);
    if (static_cast<std::size_t>(close - p - 1) >= kLongStringBytes) {
      if (!decode_string(p + 1, close, decoded)) return Json::parse(body, nullptr, false);
      rest.append(copied, p);
      rest += '"';
      rest += kPlaceholder;
      rest += std::to_string(strings.size());
      rest += '"';
      copied = close + 1;
      strings.push_back(std::move(decoded));
      decoded = std::string();
    }
    p = close + 1;
  }
  if (strings.empty()) return Json::parse(body, nullptr, false);
  rest.append(copied, end);
  Json j = Json::parse(rest, nullptr, false);
  if (j.is_discarded()) return j;
  const std::size_t expected = strings.size();
  // A long object key is not substituted (keys are not values): then the count differs, and the
  // answer must not depend on the fast path.
  if (substitute(j, strings) != expected) return Json::parse(body, nullptr, false);
  ++fast_paths;
  return j;
}

std::size_t parse_message_fast_paths() {
  return fast_paths.load();
}

}  // namespace mgf::lsp
