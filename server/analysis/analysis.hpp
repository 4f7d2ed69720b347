// THE SEAM between the language server and the MGF engine: the one function through which the
// server obtains diagnostics. Everything else in server/ is protocol, scheduling and presentation.
//
// Today the body runs the syntax layer (`syntax::check_syntax`) over the document. The context
// model (issue 3) replaces the body of analyze() and nothing else: it may read included files
// through its FileSource (open documents first, then disk), report diagnostics in those files as
// further FileDiagnostics entries, and poll `cancelled` every few hundred lines. The server
// publishes each entry to its file, converts positions to the client's encoding, clears files that
// a later analysis no longer reports, and drops results whose `cancelled` became true.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/diagnostic.hpp"

namespace mgf::lsp::analysis {

struct AnalysisInput {
  std::string_view uri;   // the document's URI, as the client sent it
  std::string_view path;  // its file-system path, or empty when the URI is not a `file:` URI
  std::string_view text;  // the document's current text (valid for the duration of the call)
  std::int64_t version = 0;
};

struct FileDiagnostics {
  std::string uri;  // the file the diagnostics are in (the document itself, or an included file)
  std::vector<Diagnostic> diagnostics;  // engine positions in that file, in source order
  // The bytes the positions refer to, for a file that is not the analysed document (null for the
  // document itself). The server needs them to convert byte columns to the client's encoding.
  std::shared_ptr<const std::string> text;
};

// Returns true when the result is no longer wanted (a newer version of the document has arrived);
// the analysis may then stop early and return anything.
using CancelCheck = std::function<bool()>;

// Analyses one document. The first entry is always the document itself (possibly with no
// diagnostics). Runs on the server's dispatch thread; must not throw for any input text (the
// server's firewall would catch it, but the document would get no diagnostics), must not write to
// stdout, and must not keep references to `input` after returning.
std::vector<FileDiagnostics> analyze(const AnalysisInput& input, const CancelCheck& cancelled);

}  // namespace mgf::lsp::analysis
