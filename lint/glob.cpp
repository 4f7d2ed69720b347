#include "lint/glob.hpp"

#include <filesystem>
#include <system_error>
#include <vector>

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

// A backtracking matcher over the whole of `s`; `**` may cross '/'. Each `**` tries the rest of
// the pattern at every position after it, and these tries nest: without memory, a pattern with
// several `**` took time exponential in their number (found by review: `**/d/**/d/**/d/**/zz`
// against a path 80 folders deep, 37 s). So each `**` remembers the first position from which
// every continuation failed, and no continuation is tried twice (the same answers, in a number
// of steps polynomial in the lengths).
class Matcher {
 public:
  Matcher(std::string_view p, std::string_view s, std::size_t& steps)
      : p_(p), s_(s), steps_(steps) {}

  // Whether p_ from `pi` matches s_ from `si`, with no `*` before to backtrack to.
  bool from(std::size_t pi, std::size_t si) {
    const std::string_view p = p_, s = s_;
    // Backtrack point for the last single `*` (which stays within a segment).
    std::size_t star_p = std::string_view::npos, star_s = 0;
    while (si < s.size() || pi < p.size()) {
      ++steps_;
      if (pi < p.size()) {
        const char c = p[pi];
        if (c == '*') {
          if (pi + 1 >= p.size() || p[pi + 1] != '*') {
            star_p = pi++;
            star_s = si;
            continue;
          }
          // A `**` that fails from here may match once an earlier single `*` takes more (`*a**/b`
          // and `aab`; found by review): that is the mismatch below.
          if (globstar(pi, si)) return true;
        } else if (si < s.size()) {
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

 private:
  // The `**` at p_[pi], reached at s_[si]: the rest of the pattern from each position k >= si,
  // and after `**/` also the rest past the '/' (zero folders) where k starts a segment (or is
  // si). Once that failed from some position f, the tries from k >= f are known to fail but one:
  // past the '/' at k == si itself, which a start at f tried only if si == f or si starts a
  // segment.
  bool globstar(std::size_t pi, std::size_t si) {
    const std::size_t rest = pi + 2;
    const bool slash = rest < p_.size() && p_[rest] == '/';
    if (failed_from_.empty()) failed_from_.assign(p_.size(), s_.size() + 1);
    const std::size_t failed = failed_from_[pi];
    if (si >= failed) {
      ++steps_;
      return slash && si != failed && s_[si - 1] != '/' && from(rest + 1, si);
    }
    for (std::size_t k = si; k < failed && k <= s_.size(); ++k) {
      ++steps_;
      if (from(rest, k)) return true;
      if (slash && (k == si || s_[k - 1] == '/') && from(rest + 1, k)) return true;
    }
    failed_from_[pi] = si;
    return false;
  }

  std::string_view p_, s_;
  // Per position of a `**` in p_: the first position of s_ from which it failed (s_.size() + 1
  // while none is known). Empty until a `**` is reached.
  std::vector<std::size_t> failed_from_;
  std::size_t& steps_;
};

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

bool glob_match(std::string_view pattern, std::string_view path, std::size_t& steps) {
  const Normalized p = normalized(pattern);
  if (!p.anchored) {
    const auto slash = path.rfind('/');
    if (slash != std::string_view::npos) path.remove_prefix(slash + 1);
  }
  return Matcher(p.body, path, steps).from(0, 0);
}

bool glob_match(std::string_view pattern, std::string_view path) {
  std::size_t steps = 0;
  return glob_match(pattern, path, steps);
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
