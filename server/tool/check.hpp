// `mgfls --check FILE`: runs one whole session against FILE in-process, through the real framing,
// JSON and dispatch (clangd's crash-hunting mode): initialize, open, diagnostics, a hover on
// every word, an edit and its undo on every line, shutdown and exit. Prints what it did and
// returns 0 when every step behaved, 1 when one did not (with the reason), 2 when FILE cannot be
// read.
#pragma once

#include <string>

namespace mgf::lsp {

int run_check(const std::string& path);

}  // namespace mgf::lsp
