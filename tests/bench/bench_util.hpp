// Shared helpers for the accuracy/time benchmarks: timing by the minimum over interleaved runs
// (the machine is shared and noisy, so methods compared in one table are timed in the same run,
// alternately, and the ratios are what the document quotes), and table/CSV output.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace mgf::bench {

// Keeps a value alive so the optimiser cannot delete the computation that produced it.
template <typename T>
inline void keep(const T& v) {
  asm volatile("" : : "g"(&v) : "memory");
}

inline double seconds(std::chrono::steady_clock::time_point a,
                      std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Times each job (which performs `calls[i]` operations) `rounds` times, interleaved, and returns
// the minimum nanoseconds per operation for each.
inline std::vector<double> min_ns_per_call(const std::vector<std::function<void()>>& jobs,
                                           const std::vector<double>& calls, int rounds) {
  std::vector<double> best(jobs.size(), 1e300);
  for (int r = 0; r < rounds; ++r)
    for (std::size_t j = 0; j < jobs.size(); ++j) {
      const auto t0 = std::chrono::steady_clock::now();
      jobs[j]();
      const auto t1 = std::chrono::steady_clock::now();
      best[j] = std::min(best[j], seconds(t0, t1) * 1e9 / calls[j]);
    }
  return best;
}

// A CSV file next to the tables; gnuplot reads these.
class Csv {
 public:
  Csv(const std::string& path, const std::string& header) : f_(std::fopen(path.c_str(), "w")) {
    if (!f_) {
      std::perror(path.c_str());
      std::exit(2);
    }
    std::fprintf(f_, "%s\n", header.c_str());
  }
  ~Csv() { std::fclose(f_); }
  Csv(const Csv&) = delete;
  Csv& operator=(const Csv&) = delete;
  template <typename... Args>
  void row(fmt::format_string<Args...> format, Args&&... args) {
    const std::string s = fmt::format(format, std::forward<Args>(args)...);
    std::fprintf(f_, "%s\n", s.c_str());
  }

 private:
  std::FILE* f_;
};

// A Markdown table written both to stdout and to OUT_DIR/name.md (spliced into ACCURACY.md).
class Table {
 public:
  Table(std::string dir, std::string name, std::vector<std::string> header)
      : path_(dir + "/" + name + ".md"), header_(std::move(header)) {}
  void row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }
  void note(std::string text) { notes_.push_back(std::move(text)); }
  ~Table() {
    std::string s = "|";
    for (const auto& h : header_) s += " " + h + " |";
    s += "\n|";
    for (std::size_t i = 0; i < header_.size(); ++i) s += " --- |";
    s += "\n";
    for (const auto& r : rows_) {
      s += "|";
      for (const auto& c : r) s += " " + c + " |";
      s += "\n";
    }
    for (const auto& n : notes_) s += "\n" + n + "\n";
    std::fputs(s.c_str(), stdout);
    std::fputs("\n", stdout);
    if (std::FILE* f = std::fopen(path_.c_str(), "w")) {
      std::fputs(s.c_str(), f);
      std::fclose(f);
    }
  }
  Table(const Table&) = delete;
  Table& operator=(const Table&) = delete;

 private:
  std::string path_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<std::string> notes_;
};

// Compact number formats for tables.
inline std::string sci(double v, int digits = 2) {
  return fmt::format("{:.{}e}", v, digits);
}
inline std::string fixed(double v, int digits = 1) {
  return fmt::format("{:.{}f}", v, digits);
}
inline std::string percent(double v) {
  return fmt::format("{:.3g} %", v);
}

inline std::string out_dir(int argc, char** argv) {
  return argc > 1 ? argv[1] : ".";
}

}  // namespace mgf::bench
