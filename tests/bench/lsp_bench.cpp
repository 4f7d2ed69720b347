// Language-server benchmark: the mgfls executable as a child process over pipes, driven like an
// editor would drive it. Opens FILE, waits for its first diagnostics, then applies single-character
// edits at random lines, each time waiting for the diagnostics of that version. Reports time to
// first diagnostics, the median / 99th percentile / maximum edit-to-diagnostics latency, and the
// server's memory (VmRSS / VmHWM from /proc) against the document size. Three sessions: layout
// edits (a blank inserted at the start of a line, which the server answers by reusing its model)
// with the default adaptive debounce (what a user sees) and with debounce 0 (the processing cost
// alone), and word edits (a digit appended to a line's last word: a full analysis each time).
//   usage: lsp_bench MGFLS FILE [EDITS] [EDITS_WITHOUT_DEBOUNCE] [WORD_EDITS]
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "lint/source_file.hpp"
#include "server/protocol/json.hpp"
#include "server/transport/framing.hpp"

extern char** environ;

namespace {

using Clock = std::chrono::steady_clock;
using mgf::lsp::Json;

double ms(Clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

// kB value of `key` in /proc/PID/status.
long proc_status_kb(pid_t pid, const std::string& key) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key + ":", 0) == 0)
      return std::strtol(line.c_str() + key.size() + 1, nullptr, 10);
  return -1;
}

class Child {
 public:
  explicit Child(const std::string& exe) {
    int in[2], out[2];
    if (pipe(in) != 0 || pipe(out) != 0) std::exit(2);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in[0], 0);
    posix_spawn_file_actions_adddup2(&actions, out[1], 1);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", 1, 0);
    posix_spawn_file_actions_addclose(&actions, in[1]);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    std::string prog = exe;
    char* argv[] = {prog.data(), nullptr};
    if (posix_spawn(&pid_, exe.c_str(), &actions, nullptr, argv, environ) != 0) {
      std::perror("posix_spawn");
      std::exit(2);
    }
    posix_spawn_file_actions_destroy(&actions);
    ::close(in[0]);
    ::close(out[1]);
    to_child_ = in[1];
    from_child_ = out[0];
    reader_ = std::thread([this] { read_loop(); });
  }
  ~Child() {
    ::close(to_child_);
    int status = 0;
    waitpid(pid_, &status, 0);
    reader_.join();
    ::close(from_child_);
  }

  void send(const Json& m) { send_framed(mgf::lsp::frame_message(m.dump())); }
  void send_framed(std::string_view rest) {
    while (!rest.empty()) {
      const ssize_t n = ::write(to_child_, rest.data(), rest.size());
      if (n <= 0) std::exit(3);
      rest.remove_prefix(static_cast<std::size_t>(n));
    }
  }
  // Waits for publishDiagnostics of `version`; returns when it arrived.
  Clock::time_point wait_diagnostics(std::int64_t version) {
    std::unique_lock lock(mutex_);
    arrived_.wait(lock, [&] { return latest_version_ >= version; });
    return latest_at_;
  }
  pid_t pid() const { return pid_; }
  std::size_t last_count() {
    std::lock_guard lock(mutex_);
    return latest_count_;
  }

 private:
  void read_loop() {
    mgf::lsp::MessageReader reader([this](char* b, std::size_t n) -> std::size_t {
      const ssize_t got = ::read(from_child_, b, n);
      return got > 0 ? static_cast<std::size_t>(got) : 0;
    });
    for (;;) {
      mgf::lsp::Frame f = reader.next();
      if (f.status != mgf::lsp::FrameStatus::Message) break;
      const auto now = Clock::now();
      const Json m = Json::parse(f.body, nullptr, false);
      if (m.is_object() && m.value("method", "") == "textDocument/publishDiagnostics" &&
          m["params"].contains("version")) {
        std::lock_guard lock(mutex_);
        latest_version_ = m["params"]["version"].get<std::int64_t>();
        latest_count_ = m["params"]["diagnostics"].size();
        latest_at_ = now;
        arrived_.notify_all();
      }
    }
  }

  pid_t pid_ = 0;
  int to_child_ = -1, from_child_ = -1;
  std::thread reader_;
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::int64_t latest_version_ = 0;
  std::size_t latest_count_ = 0;
  Clock::time_point latest_at_;
};

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const std::size_t i =
      std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5));
  return v[i];
}

struct Result {
  double first_ms = 0;
  std::vector<double> latencies;
  std::vector<std::uint32_t> lines;  // the line each edit was made on
  long rss_idle_kb = 0, rss_open_kb = 0, hwm_kb = 0;
  std::size_t diagnostics = 0;
};

// What each edit does: a blank inserted at the start of a random line (a layout edit: the words
// stay, so the server reuses its model), or a digit appended to the last word of a random line
// (the words change: a full analysis).
enum class EditKind { Blank, Digit };

Result run_session(const std::string& exe, const std::string& text,
                   const std::vector<std::uint32_t>& line_lengths, int edits,
                   const Json& init_options, EditKind kind = EditKind::Blank) {
  const auto lines = static_cast<std::uint32_t>(line_lengths.size());
  Result r;
  Child child(exe);
  const std::string uri = "file:///bench/mesh.mgf";
  child.send({{"jsonrpc", "2.0"},
              {"id", 1},
              {"method", "initialize"},
              {"params",
               {{"processId", nullptr},
                {"capabilities", Json::object()},
                {"initializationOptions", init_options}}}});
  child.send({{"jsonrpc", "2.0"}, {"method", "initialized"}, {"params", Json::object()}});
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  r.rss_idle_kb = proc_status_kb(child.pid(), "VmRSS");
  // The message is encoded before the clock starts: we time the server, not our JSON encoder.
  const Json open = {
      {"jsonrpc", "2.0"},
      {"method", "textDocument/didOpen"},
      {"params",
       {{"textDocument", {{"uri", uri}, {"languageId", "mgf"}, {"version", 1}, {"text", text}}}}}};
  const std::string framed = mgf::lsp::frame_message(open.dump());
  const auto t0 = Clock::now();
  child.send_framed(framed);
  r.first_ms = ms(child.wait_diagnostics(1) - t0);
  r.diagnostics = child.last_count();
  r.rss_open_kb = proc_status_kb(child.pid(), "VmRSS");

  std::mt19937 rng(12345);
  for (int i = 0; i < edits; ++i) {
    const std::uint32_t line = static_cast<std::uint32_t>(rng() % lines);
    const Json at = {{"line", line},
                     {"character", kind == EditKind::Blank ? 0 : line_lengths[line]}};
    const Json change = {{"jsonrpc", "2.0"},
                         {"method", "textDocument/didChange"},
                         {"params",
                          {{"textDocument", {{"uri", uri}, {"version", i + 2}}},
                           {"contentChanges",
                            {{{"range", {{"start", at}, {"end", at}}},
                              {"text", kind == EditKind::Blank ? " " : "7"}}}}}}};
    const auto sent = Clock::now();
    child.send(change);
    r.latencies.push_back(ms(child.wait_diagnostics(i + 2) - sent));
    r.lines.push_back(line);
  }
  r.hwm_kb = proc_status_kb(child.pid(), "VmHWM");
  child.send({{"jsonrpc", "2.0"}, {"id", 2}, {"method", "shutdown"}});
  child.send({{"jsonrpc", "2.0"}, {"method", "exit"}});
  return r;
}

// With MGF_BENCH_SLOWEST=N, the N slowest edits of a session on standard error: line, latency.
void print_slowest(const Result& r, const std::vector<std::string>& text_lines) {
  const char* n = std::getenv("MGF_BENCH_SLOWEST");
  if (!n) return;
  std::vector<std::size_t> order(r.latencies.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return r.latencies[a] > r.latencies[b]; });
  for (std::size_t k = 0; k < order.size() && k < static_cast<std::size_t>(std::atoi(n)); ++k)
    fmt::print(stderr, "{:8.1f} ms  edit {:4}  line {:7}  {:40}  (edit before: {:.1f} ms)\n",
               r.latencies[order[k]], order[k], r.lines[order[k]],
               text_lines[r.lines[order[k]]].substr(0, 40),
               order[k] > 0 ? r.latencies[order[k] - 1] : 0.0);
}

void report(const char* title, const Result& r, double mb, const char* edit = "blank") {
  fmt::print("\n### {}\n\n", title);
  fmt::print("| measure | value |\n|---|---|\n");
  fmt::print("| didOpen → first publishDiagnostics | {:.0f} ms ({} diagnostics) |\n", r.first_ms,
             r.diagnostics);
  if (!r.latencies.empty()) {
    fmt::print("| edits | {} single-character insertions ({}) at random lines |\n",
               r.latencies.size(), edit);
    fmt::print("| edit → diagnostics, median | {:.1f} ms |\n", percentile(r.latencies, 0.5));
    fmt::print("| edit → diagnostics, p90 | {:.1f} ms |\n", percentile(r.latencies, 0.90));
    fmt::print("| edit → diagnostics, p99 | {:.1f} ms |\n", percentile(r.latencies, 0.99));
    fmt::print("| edit → diagnostics, max | {:.1f} ms |\n",
               *std::max_element(r.latencies.begin(), r.latencies.end()));
  }
  const auto mib = [](long kb) { return static_cast<double>(kb) / 1024.0; };
  fmt::print("| server RSS idle / with the document | {:.0f} MiB / {:.0f} MiB |\n",
             mib(r.rss_idle_kb), mib(r.rss_open_kb));
  fmt::print("| server RSS with the document / document size | {:.2f} |\n",
             mib(r.rss_open_kb) / (mb / 1.048576));
  fmt::print("| server peak RSS (VmHWM) | {:.0f} MiB = {:.2f} × the document ({:.1f} MB) |\n",
             mib(r.hwm_kb), mib(r.hwm_kb) / (mb / 1.048576), mb);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: lsp_bench MGFLS FILE [EDITS] [EDITS_WITHOUT_DEBOUNCE] [WORD_EDITS]\n");
    return 2;
  }
  signal(SIGPIPE, SIG_IGN);
  const std::string exe = argv[1], path = argv[2];
  const int edits = argc > 3 ? std::atoi(argv[3]) : 1000;
  const int raw_edits = argc > 4 ? std::atoi(argv[4]) : 200;
  const int word_edits = argc > 5 ? std::atoi(argv[5]) : 50;
  mgf::lint::SourceFile file;
  std::string error;
  if (!file.open(path, error)) {
    std::fprintf(stderr, "%s: %s\n", path.c_str(), error.c_str());
    return 2;
  }
  const std::string text(file.text());
  std::vector<std::uint32_t> line_lengths{0};
  for (char c : text)
    if (c == '\n')
      line_lengths.push_back(0);
    else
      ++line_lengths.back();
  const auto lines = static_cast<std::uint32_t>(line_lengths.size());
  std::vector<std::string> text_lines;  // for MGF_BENCH_SLOWEST only
  for (std::size_t b = 0; std::getenv("MGF_BENCH_SLOWEST") && b <= text.size();) {
    const std::size_t e = std::min(text.find('\n', b), text.size());
    text_lines.push_back(text.substr(b, e - b));
    b = e + 1;
  }
  const double mb = static_cast<double>(text.size()) / 1e6;
  fmt::print("mgfls benchmark: {} ({:.1f} MB, {} lines)\n", path, mb, lines);
  const Json no_debounce = Json::parse(R"({"diagnostics":{"debounce":{"minMs":0,"maxMs":0}}})");
  const Result adaptive = run_session(exe, text, line_lengths, edits, Json::object());
  report("layout edits, default adaptive debounce (30–300 ms)", adaptive, mb);
  const Result raw = run_session(exe, text, line_lengths, raw_edits, no_debounce);
  report("layout edits, debounce 0 (processing only)", raw, mb);
  if (word_edits > 0) {
    const Result words =
        run_session(exe, text, line_lengths, word_edits, no_debounce, EditKind::Digit);
    report("word edits, debounce 0 (processing only)", words, mb, "a digit appended to a word");
    print_slowest(words, text_lines);
  }
  return 0;
}
