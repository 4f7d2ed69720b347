// Full analysis (syntax and the context model, as mgflint runs it) of large files, next to
// `wc -l` on the same file in the same run: MB/s and peak memory. Each analysis runs in a forked
// child so that its peak resident memory is its own; the child reports what the memory is:
// anonymous (the model) or file-backed (the mapped input, which the page cache owns).
//   usage: model_bench FILE... [--runs N] [--references]
//          model_bench --nesting [--runs N]
// --references keeps every use, as the language server's analysis does (mgflint does not); the
// targets are not applied then.
// Exits non-zero when a target is missed: at least 450 MB/s, and model memory below the input.
// --nesting times deep nests (transforms, objects, arrays that redefine names, each scope
// around a surface; and objects opened and closed one after another inside a deep nest of
// transforms; objects closed under the transforms opened inside them) 10,000 and 100,000 deep: ten
// times the depth must cost about ten times the time (target: below 20; a cost per scope that grows
// with the depth gives 100).
#include <fmt/format.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "grammar/model/file_source.hpp"
#include "grammar/model/model.hpp"
#include "lint/disk_file_source.hpp"

extern char** environ;

namespace {

using Clock = std::chrono::steady_clock;

double time_wc(const std::string& file) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", 1, 0);
  std::string prog = "wc", flag = "-l", path = file;
  char* argv[] = {prog.data(), flag.data(), path.data(), nullptr};
  const auto t0 = Clock::now();
  pid_t pid;
  if (posix_spawnp(&pid, "wc", &actions, nullptr, argv, environ) != 0) std::exit(2);
  int status = 0;
  waitpid(pid, &status, 0);
  posix_spawn_file_actions_destroy(&actions);
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

long status_kb(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field, 0) == 0) return std::atol(line.c_str() + std::string(field).size());
  return -1;
}

struct Run {
  double seconds;
  long peak_kb, anon_kb, file_kb;
  std::uint64_t lines;
};

// Analyses `path` in a child process; the child writes its figures into a pipe.
Run analyse_in_child(const std::string& path, bool references) {
  int fds[2];
  if (pipe(fds) != 0) std::exit(2);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    mgf::lint::DiskFileSource disk;
    std::string error;
    const auto t0 = Clock::now();
    const mgf::model::LoadedFile* f = disk.load(path, error);
    if (!f) _exit(3);
    mgf::model::Options o;
    o.record_references = references;  // off as mgflint runs it, on as the server does
    o.main_key = f->key;
    const mgf::model::Model m = mgf::model::analyze(path, f->text, disk, o);
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    const std::string out =
        fmt::format("{} {} {} {} {}", s, status_kb("VmHWM:"), status_kb("RssAnon:"),
                    status_kb("RssFile:"), m.stats.logical_lines);
    if (write(fds[1], out.data(), out.size()) < 0) _exit(4);
    _exit(0);
  }
  close(fds[1]);
  char buf[256] = {};
  const ssize_t n = read(fds[0], buf, sizeof buf - 1);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  Run r{};
  if (n <= 0 || std::sscanf(buf, "%lf %ld %ld %ld %lu", &r.seconds, &r.peak_kb, &r.anon_kb,
                            &r.file_kb, reinterpret_cast<unsigned long*>(&r.lines)) != 5) {
    std::fprintf(stderr, "analysis of %s failed\n", path.c_str());
    std::exit(2);
  }
  return r;
}

// A nest `depth` deep of `kind`: each level opens a scope around a sphere (arrays also redefine
// the vertex after using it, which the next instance reads), and all close at the end.
std::string nest(const std::string& kind, int depth) {
  std::string s = "v a =\n\tp 0 0 0\n";
  for (int i = 0; i < depth; ++i) {
    if (kind == "xf") s += "xf -t 1 0 0\nsph a 1\n";
    if (kind == "o") s += fmt::format("o part{}\nsph a 1\n", i);
    if (kind == "xf -a") s += "xf -a 2 -t 1 0 0\nsph a 1\nv a =\n\tp 0 0 0\n";
    if (kind == "o + xf") s += fmt::format("o part{}\nxf -s 1.0001\nsph a 1\n", i);
    if (kind == "xf, then objects") s += "xf -t 1 0 0\n";
    if (kind == "objects, then xf") s += fmt::format("o part{}\n", i);
    if (kind == "o, xf, closed overlapping") s += fmt::format("o part{}\nxf -t 1 0 0\n", i);
  }
  // Each `o` closes its object under the transforms opened inside it (an error, MGF304, each).
  if (kind == "o, xf, closed overlapping")
    for (int i = 0; i < depth; ++i) s += "o\n";
  if (kind == "xf, then objects")
    for (int i = 0; i < depth; ++i) s += fmt::format("o part{}\nsph a 1\no\n", i);
  if (kind == "objects, then xf")  // (each transform's world was found past every object)
    for (int i = 0; i < depth; ++i) s += "xf -t 1 0 0\nsph a 1\nxf\n";
  const char* close = kind == "o" || kind == "objects, then xf" ? "o\n"
                      : kind == "o + xf"                        ? "xf\no\n"
                                                                : "xf\n";
  for (int i = 0; i < depth; ++i) s += close;
  return s;
}

double time_analysis(const std::string& text, int runs) {
  mgf::model::MemoryFileSource none;
  double best = 1e300;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = Clock::now();
    const mgf::model::Model m = mgf::model::analyze("nest.mgf", text, none, {});
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
    if (m.stats.logical_lines == 0) std::exit(2);
  }
  return best;
}

int nesting(int runs) {
  bool ok = true;
  fmt::print("| nest | 10,000 deep (s) | 100,000 deep (s) | ratio |\n|---|---|---|---|\n");
  for (const std::string kind : {"xf", "o", "xf -a", "o + xf", "xf, then objects",
                                 "objects, then xf", "o, xf, closed overlapping"}) {
    const double small = time_analysis(nest(kind, 10'000), runs);
    const double big = time_analysis(nest(kind, 100'000), runs);
    fmt::print("| `{}` | {:.3f} | {:.3f} | {:.1f} |\n", kind, small, big, big / small);
    ok &= big / small < 20;
  }
  fmt::print("target: ten times as deep costs below 20 times the time: {}\n",
             ok ? "met" : "MISSED");
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files;
  int runs = 5;
  bool references = false, nests = false;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--runs" && i + 1 < argc)
      runs = std::max(1, std::atoi(argv[++i]));
    else if (std::string(argv[i]) == "--references")
      references = true;
    else if (std::string(argv[i]) == "--nesting")
      nests = true;
    else
      files.emplace_back(argv[i]);
  }
  if (nests) return nesting(runs);
  if (files.empty()) {
    std::fprintf(stderr, "usage: model_bench FILE... [--runs N] [--references] | --nesting\n");
    return 2;
  }
  bool speed_ok = true, memory_ok = true;
  fmt::print(
      "| input | MB | wc -l MB/s | analysis MB/s | ratio to wc | peak RSS MiB | model (anon) MiB | "
      "mapped input MiB |\n|---|---|---|---|---|---|---|---|\n");
  for (const std::string& path : files) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    const double mb = static_cast<double>(in.tellg()) / 1e6;
    double best_wc = 1e300;
    Run best{1e300, 0, 0, 0, 0};
    for (int r = 0; r < runs; ++r) {  // alternating, so both see the same machine conditions
      best_wc = std::min(best_wc, time_wc(path));
      const Run x = analyse_in_child(path, references);
      if (x.seconds < best.seconds) best = x;
    }
    const double rate = mb / best.seconds;
    const double anon_mib = static_cast<double>(best.anon_kb) / 1024.0;
    fmt::print("| {} | {:.1f} | {:.0f} | {:.0f} | {:.3f} | {:.1f} | {:.1f} | {:.1f} |\n", path, mb,
               mb / best_wc, rate, best_wc / best.seconds,
               static_cast<double>(best.peak_kb) / 1024.0, anon_mib,
               static_cast<double>(best.file_kb) / 1024.0);
    speed_ok &= rate >= 450;
    memory_ok &= anon_mib * 1.048576 < mb;
  }
  if (references) {
    // The targets are for the analysis as mgflint runs it; this is the server's cost.
    fmt::print("every use kept, as the language server runs it: the targets apply without it\n");
    return 0;
  }
  fmt::print("target analysis >= 450 MB/s: {}; target model memory below the input size: {}\n",
             speed_ok ? "met" : "MISSED", memory_ok ? "met" : "MISSED");
  const bool ok = speed_ok && memory_ok;
  return ok ? 0 : 1;
}
