#include "server/analysis/analysis.hpp"

#include "grammar/syntax/line_check.hpp"
#include "grammar/syntax/scanner.hpp"

namespace mgf::lsp::analysis {

std::vector<FileDiagnostics> analyze(const AnalysisInput& input, const CancelCheck& cancelled) {
  std::vector<FileDiagnostics> out(1);
  out[0].uri = std::string(input.uri);
  if (cancelled && cancelled()) return out;
  // The syntax layer's buffers are bounded by 32-bit offsets; documents are bounded well below.
  if (input.text.size() < syntax::kMaxBufferBytes)
    syntax::check_syntax(input.text, out[0].diagnostics);
  return out;
}

}  // namespace mgf::lsp::analysis
