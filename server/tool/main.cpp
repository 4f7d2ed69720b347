// mgfls: the MGF language server. Speaks LSP over standard input and output.
#include <fmt/format.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "server/server.hpp"
#include "server/tool/check.hpp"
#include "server/transport/stdio.hpp"

namespace {

constexpr std::string_view kHelp =
    "usage: mgfls [--stdio]\n"
    "       mgfls --check FILE\n"
    "       mgfls --version | --help\n"
    "\n"
    "The MGF language server. It speaks the Language Server Protocol on standard input and\n"
    "output (the only transport; --stdio is accepted for clients that pass it) and logs to\n"
    "standard error. Editors start it themselves: see editors/ for Neovim, Emacs, Vim and Helix.\n"
    "\n"
    "  --check FILE   run a whole session against FILE in-process (open, diagnostics, hover on\n"
    "                 every word, edits) and report; exit 0 if every step behaved, 1 if not\n"
    "  --version      print the version\n"
    "  -h, --help     print this help\n"
    "\n"
    "Exit status in server mode: 0 after 'shutdown' then 'exit', 1 when the client exits or\n"
    "closes the input without 'shutdown' (as the LSP specification prescribes).\n";

}  // namespace

int main(int argc, char** argv) {
  std::string check_file;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      std::fwrite(kHelp.data(), 1, kHelp.size(), stdout);
      return 0;
    }
    if (arg == "--version") {
      fmt::print("mgfls {}\n", MGF_VERSION);
      return 0;
    }
    if (arg == "--stdio" || arg.rfind("--clientProcessId", 0) == 0)
      continue;  // vscode-languageclient
    if (arg == "--check" && i + 1 < argc) {
      check_file = argv[++i];
      continue;
    }
    if (arg.rfind("--check=", 0) == 0) {
      check_file = std::string(arg.substr(8));
      continue;
    }
    fmt::print(stderr, "mgfls: unknown argument '{}'\nTry 'mgfls --help'.\n", arg);
    return 2;
  }
  if (!check_file.empty()) return mgf::lsp::run_check(check_file);

  // A client that disappears must not kill us with SIGPIPE in the middle of a write.
  std::signal(SIGPIPE, SIG_IGN);
  mgf::lsp::Server server({mgf::lsp::stdout_writer(),
                           [](std::string_view line) {
                             const std::string l = std::string(line) + "\n";
                             [[maybe_unused]] auto n = ::write(STDERR_FILENO, l.data(), l.size());
                           },
                           mgf::lsp::kDefaultMaxMessageBytes,
                           // The reader thread may be blocked in read(2): end the process here.
                           [](int code) { std::_Exit(code); }});
  return server.run(mgf::lsp::stdin_reader());
}
