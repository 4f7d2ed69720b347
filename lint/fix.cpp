#include "lint/fix.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <system_error>
#include <vector>

namespace mgf::lint {
namespace {

struct Span {
  std::uint32_t begin, end;
};

}  // namespace

std::size_t apply_fixes(std::string_view text, std::span<const Diagnostic> diagnostics,
                        std::string& out) {
  struct Edit {
    Span span;
    const std::string* replacement;
  };
  std::vector<Edit> taken;
  // Two edits conflict when their ranges overlap or they start at the same place (their order
  // would be ambiguous). The spans taken so far, by begin: they conflict with none of each
  // other, so they are disjoint and their ends rise with their begins, and a new span can only
  // conflict with its neighbours. (A fix of every line of a large file has a million edits:
  // comparing each with all taken before cost minutes.)
  std::map<std::uint32_t, std::uint32_t> spans;
  const auto clashes = [&](Span s) {
    const auto next = spans.lower_bound(s.begin);
    if (next != spans.end() && (next->first == s.begin || next->first < s.end)) return true;
    return next != spans.begin() && std::prev(next)->second > s.begin;
  };
  std::vector<Span> own;
  std::size_t applied = 0;
  for (const Diagnostic& d : diagnostics) {
    if (d.fix.empty()) continue;
    own.clear();
    bool ok = true;
    for (const TextEdit& e : d.fix) {
      const Span s{e.range.start.offset, e.range.end.offset};
      if (s.begin > s.end || s.end > text.size() || clashes(s)) ok = false;
      own.push_back(s);
    }
    // The fix's own edits must not conflict with each other either: sorted by begin, a span
    // conflicts with an earlier one when it starts where that one does or before one ends.
    std::sort(own.begin(), own.end(), [](Span a, Span b) { return a.begin < b.begin; });
    std::uint32_t reach = 0;
    for (std::size_t i = 0; i < own.size() && ok; ++i) {
      if (i > 0 && (own[i].begin == own[i - 1].begin || own[i].begin < reach)) ok = false;
      reach = std::max(reach, own[i].end);
    }
    if (!ok) continue;
    for (const TextEdit& e : d.fix) {
      taken.push_back({{e.range.start.offset, e.range.end.offset}, &e.text});
      spans.emplace(e.range.start.offset, e.range.end.offset);
    }
    ++applied;
  }
  std::sort(taken.begin(), taken.end(),
            [](const Edit& a, const Edit& b) { return a.span.begin < b.span.begin; });
  out.clear();
  out.reserve(text.size() + 16);
  std::size_t at = 0;
  for (const Edit& e : taken) {
    out.append(text.substr(at, e.span.begin - at));
    out.append(*e.replacement);
    at = e.span.end;
  }
  out.append(text.substr(at));
  return applied;
}

FixOutcome fix_text(const std::string& path, std::string_view text, model::FileSource& files,
                    const LintOptions& options) {
  FixOutcome outcome;
  outcome.text.assign(text);
  std::string next;
  for (int round = 0; round < kMaxFixRounds; ++round) {
    const LintResult r = lint_text(path, outcome.text, files, options);
    const std::size_t n = apply_fixes(outcome.text, r.files.front().diagnostics, next);
    if (n == 0) break;
    outcome.fixes += n;
    outcome.text.swap(next);
  }
  outcome.changed = outcome.text != text;
  return outcome;
}

bool write_atomically(const std::string& path, std::string_view text, std::string& error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path target = fs::canonical(path, ec);
  if (ec) {
    error = fmt::format("cannot resolve: {}", ec.message());
    return false;
  }
  struct stat st {};
  if (::stat(target.c_str(), &st) != 0) {
    error = fmt::format("cannot stat: {}", std::strerror(errno));
    return false;
  }
  std::string temp =
      (target.parent_path() / ("." + target.filename().string() + ".mgflint-XXXXXX")).string();
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) {
    error = fmt::format("cannot create a temporary file beside it: {}", std::strerror(errno));
    return false;
  }
  auto fail = [&](std::string_view what) {
    error = fmt::format("{}: {}", what, std::strerror(errno));
    ::close(fd);
    ::unlink(temp.c_str());
    return false;
  };
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail("cannot write the temporary file");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, st.st_mode & 07777) != 0) return fail("cannot set permissions");
  if (::fsync(fd) != 0) return fail("cannot flush the temporary file");
  if (::close(fd) != 0) {
    error = fmt::format("cannot close the temporary file: {}", std::strerror(errno));
    ::unlink(temp.c_str());
    return false;
  }
  if (::rename(temp.c_str(), target.c_str()) != 0) {
    error = fmt::format("cannot replace the file: {}", std::strerror(errno));
    ::unlink(temp.c_str());
    return false;
  }
  return true;
}

namespace {

std::vector<std::string_view> split_lines(std::string_view s) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < s.size()) {
    const std::size_t nl = s.find('\n', start);
    const std::size_t end = nl == std::string_view::npos ? s.size() : nl + 1;
    lines.push_back(s.substr(start, end - start));
    start = end;
  }
  return lines;
}

enum class Op : char { Same = ' ', Delete = '-', Insert = '+' };

struct Step {
  Op op;
  std::size_t line;  // index into before (Same, Delete) or after (Insert)
};

// An edit script from a to b. Fixes change lines in place, so after the common head and tail
// the two middles usually have the same number of lines: those are compared pair by pair, each
// run of changed pairs becoming its deletions followed by its insertions. Otherwise (a CR-only
// file gaining LF line ends) a longest-common-subsequence table is used when it is small, and a
// plain replacement of the middle when it is not. Always a correct script.
std::vector<Step> edit_script(const std::vector<std::string_view>& a,
                              const std::vector<std::string_view>& b) {
  std::vector<Step> steps;
  std::size_t head = 0;
  while (head < a.size() && head < b.size() && a[head] == b[head]) ++head;
  std::size_t tail = 0;
  while (tail < a.size() - head && tail < b.size() - head &&
         a[a.size() - 1 - tail] == b[b.size() - 1 - tail])
    ++tail;
  for (std::size_t k = 0; k < head; ++k) steps.push_back({Op::Same, k});
  const std::size_t n = a.size() - head - tail, m = b.size() - head - tail;
  auto changed_run = [&](std::size_t ai, std::size_t an, std::size_t bi, std::size_t bn) {
    for (std::size_t k = 0; k < an; ++k) steps.push_back({Op::Delete, ai + k});
    for (std::size_t k = 0; k < bn; ++k) steps.push_back({Op::Insert, bi + k});
  };
  if (n == m) {
    std::size_t k = 0;
    while (k < n) {
      if (a[head + k] == b[head + k]) {
        steps.push_back({Op::Same, head + k});
        ++k;
        continue;
      }
      std::size_t run = k;
      while (run < n && a[head + run] != b[head + run]) ++run;
      changed_run(head + k, run - k, head + k, run - k);
      k = run;
    }
  } else if (n * m <= (std::size_t{1} << 22)) {
    // lcs[x][y]: longest common subsequence of a[head+x..] and b[head+y..].
    std::vector<std::uint32_t> lcs((n + 1) * (m + 1), 0);
    auto at = [&](std::size_t x, std::size_t y) -> std::uint32_t& { return lcs[x * (m + 1) + y]; };
    for (std::size_t x = n; x-- > 0;)
      for (std::size_t y = m; y-- > 0;)
        at(x, y) = a[head + x] == b[head + y] ? at(x + 1, y + 1) + 1
                                              : std::max(at(x + 1, y), at(x, y + 1));
    std::size_t x = 0, y = 0;
    while (x < n || y < m) {
      if (x < n && y < m && a[head + x] == b[head + y]) {
        steps.push_back({Op::Same, head + x});
        ++x;
        ++y;
      } else {
        const std::size_t x0 = x, y0 = y;
        while ((x < n || y < m) && !(x < n && y < m && a[head + x] == b[head + y])) {
          if (y == m || (x < n && at(x + 1, y) >= at(x, y + 1)))
            ++x;
          else
            ++y;
        }
        changed_run(head + x0, x - x0, head + y0, y - y0);
      }
    }
  } else {
    changed_run(head, n, head, m);
  }
  for (std::size_t k = 0; k < tail; ++k) steps.push_back({Op::Same, a.size() - tail + k});
  return steps;
}

std::string range_text(std::size_t start, std::size_t count) {
  // diff's convention: "l" for one line, "l,n" otherwise, and the line before for none.
  if (count == 1) return fmt::format("{}", start + 1);
  return fmt::format("{},{}", count == 0 ? start : start + 1, count);
}

// A file name as a diff header writes it for `patch -p0`, as git does: a name with a blank gets
// a tab after it (GNU patch reads a name up to a tab, else up to a blank), and one with a tab,
// line end, quote, backslash or other control character is C-quoted (which GNU patch reads).
std::string header_name(std::string_view name) {
  const bool quote = std::any_of(name.begin(), name.end(), [](char c) {
    return c == '"' || c == '\\' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
  });
  if (!quote)
    return name.find(' ') == std::string_view::npos ? std::string(name) : std::string(name) + '\t';
  std::string out = "\"";
  for (char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\')
      out += {'\\', c};
    else if (c == '\t')
      out += "\\t";
    else if (c == '\n')
      out += "\\n";
    else if (u < 0x20 || u == 0x7f)
      out += fmt::format("\\{:03o}", u);
    else
      out += c;
  }
  return out + '"';
}

}  // namespace

std::string unified_diff(std::string_view before, std::string_view after, std::string_view name) {
  if (before == after) return "";
  const auto a = split_lines(before), b = split_lines(after);
  const std::vector<Step> steps = edit_script(a, b);
  constexpr std::size_t kContext = 3;
  // Lines of each side before each step, for the hunk headers.
  std::vector<std::size_t> before_a(steps.size() + 1, 0), before_b(steps.size() + 1, 0);
  for (std::size_t m = 0; m < steps.size(); ++m) {
    before_a[m + 1] = before_a[m] + (steps[m].op != Op::Insert);
    before_b[m + 1] = before_b[m] + (steps[m].op != Op::Delete);
  }
  const std::string shown = header_name(name);
  std::string out = fmt::format("--- {}\n+++ {}\n", shown, shown);
  std::size_t k = 0;
  while (k < steps.size()) {
    // Next change.
    while (k < steps.size() && steps[k].op == Op::Same) ++k;
    if (k == steps.size()) break;
    std::size_t first = k >= kContext ? k - kContext : 0;
    // Extend while the gap between changes is at most twice the context.
    std::size_t last = k;
    for (std::size_t m = k; m < steps.size(); ++m) {
      if (steps[m].op != Op::Same) {
        last = m;
        continue;
      }
      if (m - last > 2 * kContext) break;
    }
    const std::size_t end = std::min(steps.size(), last + 1 + kContext);
    const std::size_t a_start = before_a[first], b_start = before_b[first];
    const std::size_t a_count = before_a[end] - a_start, b_count = before_b[end] - b_start;
    fmt::format_to(std::back_inserter(out), "@@ -{} +{} @@\n", range_text(a_start, a_count),
                   range_text(b_start, b_count));
    for (std::size_t m = first; m < end; ++m) {
      const std::string_view line = steps[m].op == Op::Insert ? b[steps[m].line] : a[steps[m].line];
      out += static_cast<char>(steps[m].op);
      out += line;
      if (!line.ends_with('\n')) out += "\n\\ No newline at end of file\n";
    }
    k = end;
  }
  return out;
}

}  // namespace mgf::lint
