#include "tests/support/diagnostics_matchers.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "grammar/syntax/line_check.hpp"

namespace mgf::test {

std::vector<Diagnostic> syntax_diagnostics(std::string_view text) {
  std::vector<Diagnostic> out;
  syntax::check_syntax(text, out);
  return out;
}

std::vector<std::string> findings(std::span<const Diagnostic> diagnostics) {
  std::vector<std::string> out;
  for (const Diagnostic& d : diagnostics)
    out.push_back(fmt::format("{}@{}:{}", rule_info(d.rule).code, d.range.start.line + 1,
                              d.range.start.column + 1));
  return out;
}

std::vector<std::string> syntax_findings(std::string_view text) {
  return findings(syntax_diagnostics(text));
}

std::string message_of(std::span<const Diagnostic> diagnostics, std::string_view code) {
  std::string found;
  int n = 0;
  for (const Diagnostic& d : diagnostics)
    if (rule_info(d.rule).code == code) {
      found = d.message;
      ++n;
    }
  EXPECT_EQ(n, 1) << "expected exactly one " << code;
  return found;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace mgf::test
