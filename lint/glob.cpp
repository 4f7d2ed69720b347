#include "lint/glob.hpp"

#include <filesystem>
#include <system_error>

namespace mgf::lint {
namespace {

// Matches a bracket expression at pattern[i] ('[' ... ']') against `c`. Sets `end` past it.
// Returns false with end == i when the bracket is not closed (then '[' is literal).
bool bracket(std::string_view p, std::size_t i, char c, std::size_t& end, bool& matched) {
  std::size_t j = i + 1;
  bool negate = false;
  if (j < p.size() && (p[j] == '!' || p[j] == '^')) {
    negate = true;
    ++j;
  }
  bool hit = false, first = true;
  while (j < p.size() && (p[j] != ']' || first)) {
    first = false;
    char lo = p[j];
    if (lo == '\\' && j + 1 < p.size()) lo = p[++j];
    char hi = lo;
    if (j + 2 < p.size() && p[j + 1] == '-' && p[j + 2] != ']') {
      hi = p[j + 2];
      if (hi == '\\' && j + 3 < p.size()) hi = p[++j + 2];
      j += 2;
    }
    if (c >= lo && c <= hi) hit = true;
    ++j;
  }
  if (j >= p.size()) {
    end = i;
    return false;
  }
  end = j + 1;
  matched = (hit != negate) && c != '/';
  return true;
}

// Classic backtracking matcher over the whole of `s`; `**` may cross '/'.
bool match(std::string_view p, std::string_view s) {
  std::size_t pi = 0, si = 0;
  // Backtrack points for the last `*` (single segment) and `**` (any depth).
  std::size_t star_p = std::string_view::npos, star_s = 0;
  while (si < s.size() || pi < p.size()) {
    if (pi < p.size()) {
      const char c = p[pi];
      if (c == '*') {
        const bool globstar = pi + 1 < p.size() && p[pi + 1] == '*';
        if (globstar) {
          // `**/` may match zero directories: try the rest first, then consume characters.
          std::size_t rest = pi + 2;
          const bool slash = rest < p.size() && p[rest] == '/';
          for (std::size_t k = si; k <= s.size(); ++k) {
            if (match(p.substr(rest), s.substr(k))) return true;
            if (slash && (k == si || s[k - 1] == '/') && match(p.substr(rest + 1), s.substr(k)))
              return true;
          }
          return false;
        }
        star_p = pi++;
        star_s = si;
        continue;
      }
      if (si < s.size()) {
        if (c == '?' && s[si] != '/') {
          ++pi;
          ++si;
          continue;
        }
        if (c == '[') {
          std::size_t end = pi;
          bool ok = false;
          if (bracket(p, pi, s[si], end, ok)) {
            if (ok) {
              pi = end;
              ++si;
              continue;
            }
          } else if (s[si] == '[') {
            ++pi;
            ++si;
            continue;
          }
        } else if (c == '\\' && pi + 1 < p.size()) {
          if (p[pi + 1] == s[si]) {
            pi += 2;
            ++si;
            continue;
          }
        } else if (c != '?' && c == s[si]) {
          ++pi;
          ++si;
          continue;
        }
      }
    }
    // Mismatch: let the last single `*` swallow one more character, unless that is a '/'.
    if (star_p != std::string_view::npos && star_s < s.size() && s[star_s] != '/') {
      pi = star_p + 1;
      si = ++star_s;
      continue;
    }
    return false;
  }
  return true;
}

// A pattern without its trailing '/' and its leading "./" or '/', and whether it is anchored:
// whether it had a '/' before its end (so `./lib` and `/lib` are, as `lib/` is not).
struct Normalized {
  std::string_view body;
  bool anchored;
};
Normalized normalized(std::string_view pattern) {
  while (pattern.size() > 1 && pattern.back() == '/') pattern.remove_suffix(1);
  const bool anchored = pattern.find('/') != std::string_view::npos;
  while (pattern.starts_with("./")) pattern.remove_prefix(2);
  if (pattern.starts_with('/')) pattern.remove_prefix(1);
  return {pattern, anchored};
}

}  // namespace

bool glob_match(std::string_view pattern, std::string_view path) {
  const Normalized p = normalized(pattern);
  if (!p.anchored) {
    const auto slash = path.rfind('/');
    return match(p.body, slash == std::string_view::npos ? path : path.substr(slash + 1));
  }
  return match(p.body, path);
}

bool glob_anchored(std::string_view pattern) {
  return normalized(pattern).anchored;
}

std::string relative_to(const std::string& base, const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path b = fs::absolute(base, ec).lexically_normal();
  const fs::path p = fs::absolute(path, ec).lexically_normal();
  const fs::path rel = p.lexically_relative(b);
  const std::string r = rel.generic_string();
  if (rel.empty() || r == ".." || r.starts_with("../")) return "";
  return r == "." ? "" : r;
}

}  // namespace mgf::lint
