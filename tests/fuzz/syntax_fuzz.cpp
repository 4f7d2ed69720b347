// libFuzzer target for the syntax layer. Any byte string must scan and check without crashing,
// hanging or reading out of bounds, and the results must keep the layer's invariants:
// logical lines tile the buffer, tokens lie inside their line in increasing order and are
// classified exactly as classify_word() classifies them in isolation, the shortcut for clean
// lines agrees with the full check, and every diagnostic has a sane range and a printable,
// non-empty message.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "grammar/syntax/line_check.hpp"
#include "grammar/syntax/scanner.hpp"
#include "lint/report.hpp"

namespace {

void require(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mgf;
  const std::string_view text(reinterpret_cast<const char*>(data), size);

  syntax::Scanner scanner(text);
  syntax::LogicalLine line;
  std::uint32_t expected_begin = 0;
  std::vector<Diagnostic> per_line;
  while (scanner.next(line)) {
    require(line.begin == expected_begin);
    require(line.begin <= line.end && line.end <= line.next && line.next <= size);
    require(line.first_line <= line.last_line);
    std::uint32_t previous_end = line.begin;
    for (const syntax::Token& t : line.tokens) {
      require(t.length > 0);
      require(t.offset >= previous_end && t.offset + t.length <= line.end);
      require(t.line >= line.first_line && t.line <= line.last_line);
      // The scanner's inline classification must agree with the reference function.
      const syntax::WordClass wc = syntax::classify_word(t.text(text));
      require(wc.cls == t.cls && wc.flags == t.flags);
      previous_end = t.offset + t.length;
    }
    expected_begin = line.next;
    per_line.clear();
    const auto verdict = syntax::check_line(line, text, &per_line);
    std::size_t errors = 0;
    for (const Diagnostic& d : per_line) errors += d.severity == Severity::Error;
    require(errors == verdict.errors);
    require(syntax::check_line(line, text, nullptr).errors == verdict.errors);
    // The shortcut for clean lines decides only lines the full check finds nothing in.
    if (const auto clean = syntax::detail::clean_verdict(line, text)) {
      std::vector<Diagnostic> full;
      const auto in_full = syntax::detail::check_line_in_full(line, text, &full);
      require(full.empty() && in_full.errors == 0 && in_full.entity == *clean);
    }
  }
  require(expected_begin == size);

  std::vector<Diagnostic> all;
  syntax::check_syntax(text, all);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Diagnostic& d = all[i];
    require(d.range.start.offset <= d.range.end.offset && d.range.end.offset <= size);
    require(!d.message.empty());
    for (char c : d.message) require(c != '\0' && c != '\n');
    if (i > 0) require(all[i - 1].range.start.offset <= d.range.start.offset);
  }
  std::string rendered;
  lint::append_report(rendered, "fuzz.mgf", text, all, {lint::OutputFormat::Text, false});
  return 0;
}
