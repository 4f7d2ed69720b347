// Parallel linting benchmark: the whole corpus with 1 and with 2 worker threads, in one process,
// alternating the two so that both see the same machine load, many rounds, and the best time of
// each. Checks that both produce identical output, prints the speedup and how much of the run is
// serial (opening inputs, merging, rendering), and the costliest inputs (a single input is never
// split across threads, so the largest one bounds the speedup).
//
//   usage: lint_bench CORPUS_DIR [ROUNDS] [TARGET]
//   exit status: 0 when the best-time speedup reaches TARGET (default 1.7), 1 otherwise.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include "lint/disk_file_source.hpp"
#include "lint/inputs.hpp"
#include "lint/report.hpp"
#include "lint/run.hpp"

namespace {

using namespace mgf::lint;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

struct Timing {
  double total = 0, lint = 0;
  std::string output;
};

// One run as mgflint does it: a fresh file source (includes are read once per run), the
// parallel analyses, the merge, and the gcc rendering.
Timing run_once(const std::vector<InputFile>& inputs, unsigned jobs) {
  Timing t;
  const auto start = Clock::now();
  DiskFileSource disk;
  RunOptions ro;
  ro.jobs = jobs;
  const RunResult r = lint_inputs(inputs, disk, ro);
  t.lint = seconds_since(start);
  for (const ReportedFile& f : r.files)
    append_report(t.output, f.path, f.text, f.diagnostics, {OutputFormat::Gcc, false});
  t.total = seconds_since(start);
  return t;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    fmt::print(stderr, "usage: lint_bench CORPUS_DIR [ROUNDS] [TARGET]\n");
    return 2;
  }
  const int rounds = argc > 2 ? std::max(1, std::atoi(argv[2])) : 15;
  const double target = argc > 3 ? std::atof(argv[3]) : 1.7;
  ConfigResolver configs(ConfigResolver::Mode::None);
  const ExpandedInputs in = expand_inputs({argv[1]}, {}, configs);
  if (in.files.empty()) {
    fmt::print(stderr, "no MGF files under {}\n", argv[1]);
    return 2;
  }

  // Each input alone, single-threaded: the costliest ones.
  std::vector<std::pair<double, std::string>> costs;
  double sum = 0;
  for (const InputFile& f : in.files) {
    double best = 1e9;
    for (int k = 0; k < 3; ++k) best = std::min(best, run_once({f}, 1).lint);
    costs.emplace_back(best, f.shown);
    sum += best;
  }
  std::sort(costs.rbegin(), costs.rend());

  const std::string reference = run_once(in.files, 1).output;  // also warms the page cache
  std::vector<double> one, two, paired;
  double lint_one = 1e9, lint_two = 1e9;
  bool identical = true;
  for (int r = 0; r < rounds; ++r) {
    // Alternate which goes first, so that neither always meets the other's leftovers.
    Timing a, b;
    if (r % 2 == 0) {
      a = run_once(in.files, 1);
      b = run_once(in.files, 2);
    } else {
      b = run_once(in.files, 2);
      a = run_once(in.files, 1);
    }
    identical = identical && a.output == reference && b.output == reference;
    one.push_back(a.total);
    two.push_back(b.total);
    paired.push_back(a.total / b.total);
    lint_one = std::min(lint_one, a.lint);
    lint_two = std::min(lint_two, b.lint);
  }
  const double best_one = *std::min_element(one.begin(), one.end());
  const double best_two = *std::min_element(two.begin(), two.end());
  const double speedup = best_one / best_two;

  fmt::print("mgflint over {} ({} inputs, {} rounds, best of each)\n\n", argv[1], in.files.size(),
             rounds);
  fmt::print("| jobs | best s | median s | lint phase s |\n|---|---|---|---|\n");
  fmt::print("| 1 | {:.3f} | {:.3f} | {:.3f} |\n", best_one, median(one), lint_one);
  fmt::print("| 2 | {:.3f} | {:.3f} | {:.3f} |\n\n", best_two, median(two), lint_two);
  fmt::print("speedup (best times): {:.2f}x; median of paired rounds: {:.2f}x; target {:.2f}x\n",
             speedup, median(paired), target);
  fmt::print("output of --jobs 2 identical to --jobs 1 in every round: {}\n",
             identical ? "yes" : "NO");
  fmt::print("inputs alone, single-threaded: {:.3f} s in all; costliest:\n", sum);
  for (std::size_t i = 0; i < std::min<std::size_t>(5, costs.size()); ++i)
    fmt::print("  {:.3f} s  {}\n", costs[i].first, costs[i].second);
  fmt::print("serial part of a 1-job run (merge and rendering): {:.3f} s\n", best_one - lint_one);
  return identical && speedup >= target ? 0 : 1;
}
