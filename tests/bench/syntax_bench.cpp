// Syntax-layer throughput on a large file, next to `wc -l` on the same file in the same run.
// Prints MB/s for both and their ratio; exits non-zero if the ratio misses the target (1/8 of
// wc -l), so the benchmark states its own verdict. Timing is the minimum of several runs, which
// is the most repeatable statistic on a shared machine.
//   usage: syntax_bench FILE [RUNS]
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "grammar/syntax/line_check.hpp"
#include "lint/source_file.hpp"

extern char** environ;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Runs `wc -l FILE` with its output sent to /dev/null; returns the wall time.
double time_wc(const std::string& file) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", 1 /*O_WRONLY*/, 0);
  std::string prog = "wc", flag = "-l", path = file;
  char* argv[] = {prog.data(), flag.data(), path.data(), nullptr};
  const auto t0 = Clock::now();
  pid_t pid;
  if (posix_spawnp(&pid, "wc", &actions, nullptr, argv, environ) != 0) {
    std::perror("wc");
    std::exit(2);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  const double t = seconds_since(t0);
  posix_spawn_file_actions_destroy(&actions);
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: syntax_bench FILE [RUNS]\n");
    return 2;
  }
  const std::string path = argv[1];
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 7;
  mgf::lint::SourceFile file;
  std::string error;
  if (!file.open(path, error)) {
    std::fprintf(stderr, "%s: %s\n", path.c_str(), error.c_str());
    return 2;
  }
  const double mb = static_cast<double>(file.text().size()) / 1e6;

  std::vector<mgf::Diagnostic> diagnostics;
  double best_syntax = 1e300, best_wc = 1e300;
  std::size_t lines = 0;
  for (int r = 0; r < runs; ++r) {  // alternate, so both see the same machine conditions
    best_wc = std::min(best_wc, time_wc(path));
    diagnostics.clear();
    const auto t0 = Clock::now();
    mgf::syntax::check_syntax(file.text(), diagnostics);
    best_syntax = std::min(best_syntax, seconds_since(t0));
  }
  {
    mgf::syntax::Scanner s(file.text());
    mgf::syntax::LogicalLine l;
    while (s.next(l)) ++lines;
  }
  const double ratio = best_wc / best_syntax;  // syntax throughput as a fraction of wc's
  fmt::print("file: {} ({:.1f} MB, {} logical lines, {} findings)\n", path, mb, lines,
             diagnostics.size());
  fmt::print("| pass | best of {} (s) | MB/s |\n|---|---|---|\n", runs);
  fmt::print("| wc -l | {:.4f} | {:.0f} |\n", best_wc, mb / best_wc);
  fmt::print("| mgf syntax (scan + check, 1 thread) | {:.4f} | {:.0f} |\n", best_syntax,
             mb / best_syntax);
  fmt::print("ratio syntax/wc: {:.3f} (target >= 0.125)\n", ratio);
  return ratio >= 0.125 ? 0 : 1;
}
