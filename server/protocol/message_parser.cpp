#include "server/protocol/message_parser.hpp"

#include <atomic>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <utility>
#include <vector>

#include "grammar/swar.hpp"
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

// The length of the plain run at p[0..n): the bytes before the first quote, backslash, control
// (below 0x20) or non-ASCII byte. Eight bytes at a time: a long string literal is a document's
// text, and 100 MB of it must not be looked at byte by byte.
std::size_t plain_run(const unsigned char* p, std::size_t n) {
  return swar::find_first(
      p, n,
      [](std::uint64_t x) {
        return swar::equal(x, '"') | swar::equal(x, '\\') | swar::below(x, 0x20) |
               (x & swar::kHigh);
      },
      [](unsigned char c) { return c < 0x20 || c >= 0x80 || c == '"' || c == '\\'; });
}

// Decodes the content [p, end) of a string literal to `o`, which may lie in the same buffer at
// or before `p` (decoding in place: the decoded text is never longer than what it is read from,
// so writing never overtakes reading). Returns the end
// of the output, or null when anything in it is not plainly valid (the caller then falls back to
// nlohmann, which reports the error). With Write false it only validates and writes nothing;
// `o` must still point where the output would go, since it is advanced as if writing.
//
// With FindClose (validation only) the content's end is not known yet: [p, end) runs to the end of
// the body, an unescaped quote ends the content and is stored in `*close`, and reaching `end`
// without one is a failure. `*lookalike` is set when the content holds a NUL, as our
// placeholders do (one in the message could confuse the substitution: the caller then takes the
// slow path; real messages never carry NULs).
template <bool Write, bool FindClose = false>
char* decode_into(const char* p, const char* end, char* o, const char** close = nullptr,
                  bool* lookalike = nullptr) {
  const auto* u = reinterpret_cast<const unsigned char*>(p);
  const auto* uend = reinterpret_cast<const unsigned char*>(end);
  const auto put = [&o](char c) {
    if constexpr (Write) *o = c;
    ++o;
  };
  while (u < uend) {
    // Plain ASCII runs: the bulk of any document.
    const unsigned char* run = u;
    u += plain_run(u, static_cast<std::size_t>(uend - u));
    if constexpr (Write)
      if (o != reinterpret_cast<const char*>(run))
        std::memmove(o, run, static_cast<std::size_t>(u - run));
    o += u - run;
    if (u == uend) break;
    const unsigned char c = *u;
    if constexpr (FindClose) {
      if (c == '"') {
        *close = reinterpret_cast<const char*>(u);
        return o;
      }
    }
    if (c < 0x20 || c == '"') return nullptr;
    if (c >= 0x80) {
      const std::size_t n = utf8::sequence_length(
          std::string_view(reinterpret_cast<const char*>(u), static_cast<std::size_t>(uend - u)),
          0);
      if (n == 0) return nullptr;
      if constexpr (Write) std::memmove(o, u, n);
      o += n;
      u += n;
      continue;
    }
    // An escape.
    if (uend - u < 2) return nullptr;
    const char e = static_cast<char>(u[1]);
    u += 2;
    switch (e) {
      case '"':
        put('"');
        break;
      case '\\':
        put('\\');
        break;
      case '/':
        put('/');
        break;
      case 'b':
        put('\b');
        break;
      case 'f':
        put('\f');
        break;
      case 'n':
        put('\n');
        break;
      case 'r':
        put('\r');
        break;
      case 't':
        put('\t');
        break;
      case 'u': {
        unsigned cp;
        if (!read_hex4(reinterpret_cast<const char*>(u), end, cp)) return nullptr;
        u += 4;
        // A NUL is what our placeholders begin with, and JSON can only write one as an escape
        // (in any spelling: \u0000, \u0000 followed by escaped letters, ...).
        if constexpr (FindClose)
          if (cp == 0) *lookalike = true;
        if (cp >= 0xd800 && cp <= 0xdbff) {
          unsigned low;
          if (uend - u < 6 || u[0] != '\\' || u[1] != 'u' ||
              !read_hex4(reinterpret_cast<const char*>(u + 2), end, low) || low < 0xdc00 ||
              low > 0xdfff)
            return nullptr;
          u += 6;
          cp = 0x10000 + ((cp - 0xd800) << 10) + (low - 0xdc00);
        } else if (cp >= 0xdc00 && cp <= 0xdfff) {
          return nullptr;
        }
        char bytes[4];
        const char* last = put_utf8(bytes, cp);
        for (const char* b = bytes; b < last; ++b) put(*b);
        break;
      }
      default:
        return nullptr;
    }
  }
  if constexpr (FindClose) return nullptr;  // no closing quote
  return o;
}

// Decodes into a new string; false when the content is not plainly valid.
bool decode_string(const char* p, const char* end, std::string& out) {
  out.resize(static_cast<std::size_t>(end - p));  // decoded text is never longer
  char* o = decode_into<true>(p, end, out.data());
  if (!o) return false;
  out.resize(static_cast<std::size_t>(o - out.data()));
  return true;
}

bool is_placeholder(const std::string& s) {
  return s.size() > kPlaceholderDecoded.size() &&
         s.compare(0, kPlaceholderDecoded.size(), kPlaceholderDecoded) == 0;
}

// How many values in `j` look like placeholders, or SIZE_MAX when a key does. Every long literal
// became a placeholder; when none of them is a key and the values hold exactly as many as were
// made, each is one of ours (an escaped lookalike in the body would add one).
std::size_t count_placeholders(const Json& j) {
  if (j.is_string()) return is_placeholder(j.get_ref<const std::string&>());
  std::size_t n = 0;
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (is_placeholder(it.key())) return SIZE_MAX;
      const std::size_t inner = count_placeholders(it.value());
      if (inner == SIZE_MAX) return SIZE_MAX;
      n += inner;
    }
  } else if (j.is_array()) {
    for (const auto& element : j) {
      const std::size_t inner = count_placeholders(element);
      if (inner == SIZE_MAX) return SIZE_MAX;
      n += inner;
    }
  }
  return n;
}

// Replaces placeholder strings by the decoded long strings; returns how many it replaced.
std::size_t substitute(Json& j, std::vector<std::string>& strings) {
  std::size_t n = 0;
  if (j.is_string()) {
    std::string& s = j.get_ref<std::string&>();
    if (is_placeholder(s)) {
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
  if (body.size() < kLongStringBytes) return Json::parse(body, nullptr, false);
  // The first long string (a document's text, as a rule the only one) is decoded in place, and
  // the body's buffer becomes that string: a 100 MB didOpen then needs no second 100 MB buffer.
  // In place destroys the body, which the fallbacks need, so it happens last, after the string
  // has been validated, the rest parsed and the placeholders counted.
  std::string rest;
  std::vector<std::string> strings(1);
  const char* in_place = nullptr;  // content of the first long string
  const char* in_place_end = nullptr;
  const char* const begin = body.data();
  const char* const end = begin + body.size();
  const char* copied = begin;
  for (const char* p = begin; p < end;) {
    p = static_cast<const char*>(std::memchr(p, '"', static_cast<std::size_t>(end - p)));
    if (!p) break;
    // One pass finds the literal's end and validates it (anything not plainly valid, short or
    // long, is left to nlohmann, which reports it), and looks out for our placeholder's text.
    const char* close = nullptr;
    bool lookalike = false;
    if (!decode_into<false, true>(p + 1, end, body.data() + (p + 1 - begin), &close, &lookalike) ||
        lookalike)
      return Json::parse(body, nullptr, false);
    if (static_cast<std::size_t>(close - p - 1) >= kLongStringBytes) {
      if (!in_place) {
        in_place = p + 1;
        in_place_end = close;
      } else {
        std::string decoded;
        if (!decode_string(p + 1, close, decoded)) return Json::parse(body, nullptr, false);
        strings.push_back(std::move(decoded));
      }
      rest.append(copied, p);
      rest += '"';
      rest += kPlaceholder;
      rest += std::to_string(strings.size() - 1);  // the in-place one is 0
      rest += '"';
      copied = close + 1;
    }
    p = close + 1;
  }
  if (!in_place) return Json::parse(body, nullptr, false);
  rest.append(copied, end);
  Json j = Json::parse(rest, nullptr, false);
  if (j.is_discarded()) return j;
  // A long object key is not substituted (keys are not values): then the count differs, and the
  // answer must not depend on the fast path.
  if (count_placeholders(j) != strings.size()) return Json::parse(body, nullptr, false);
  // Decoded to the start of the buffer, where it ends up: the output stays behind the input
  // all the same, and no 100 MB shift follows.
  char* const o = decode_into<true>(in_place, in_place_end, body.data());
  body.resize(static_cast<std::size_t>(o - body.data()));
  strings[0] = std::move(body);
  substitute(j, strings);
  ++fast_paths;
  return j;
}

std::size_t parse_message_fast_paths() {
  return fast_paths.load();
}

}  // namespace mgf::lsp
