#include "lint/run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <exception>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <system_error>
#include <thread>
#include <unordered_set>

#include "grammar/model/file_source.hpp"
#include "lint/engine.hpp"
#include "lint/fix.hpp"

namespace mgf::lint {

std::size_t distinct_paths(const std::vector<ReportedFile>& files) {
  std::unordered_set<std::string_view> paths;
  for (const ReportedFile& f : files) paths.insert(f.path);
  return paths.size();
}

unsigned effective_jobs(unsigned jobs) {
  if (jobs > 0) return jobs;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : hw;
}

void parallel_for(const std::vector<std::size_t>& order, unsigned jobs,
                  const std::function<void(std::size_t)>& f) {
  const unsigned n = std::min<unsigned>(effective_jobs(jobs), static_cast<unsigned>(order.size()));
  if (n <= 1) {
    for (std::size_t i : order) f(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < order.size();) {
      try {
        f(order[k]);
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = order.size();  // stop handing out work
      }
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(n - 1);
  // A thread the system refuses (a process or memory limit) only means fewer workers: the ones
  // started and this one share the work.
  try {
    for (unsigned t = 1; t < n; ++t) threads.emplace_back(worker);
  } catch (const std::system_error&) {
  }
  worker();
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
}

bool unseekable_stdin(const InputFile& in) {
  return in.path == "-" && !in.stands_for_file;
}

// (Standard input named by --stdin-filename is that file: an include of it is a cycle.)
std::string main_key_of(const InputFile& in) {
  return unseekable_stdin(in) ? in.shown
         : in.stands_for_file ? DiskFileSource::key_for(in.shown)
                              : DiskFileSource::key_for(in.path);
}

namespace {

LintOptions options_for(const InputFile& in, const RunOptions& options) {
  LintOptions lo;
  lo.config = in.config;
  lo.command_line = options.command_line;
  lo.from_stdin = unseekable_stdin(in);
  lo.main_key = main_key_of(in);
  lo.capped_fix_edits = options.capped_fix_edits;
  lo.paths_from_working_directory = true;
  return lo;
}

// Standard input without --stdin-filename resolves its includes against the current
// directory, as the reference does for a file given without a directory.
std::string analysis_name(const InputFile& in) {
  if (in.path != "-") return in.path;  // as given (InputFile::shown may be tidied)
  return in.stands_for_file ? in.shown : std::string();
}

// Names the input of `r`, analysed as `name`, as reports show it (InputFile::shown), in its own
// findings and wherever a finding refers to it (an included file's "included from here").
void rename_input(LintResult& r, const std::string& name, const std::string& shown) {
  if (r.files.empty() || name == shown) return;
  r.files.front().path = shown;
  if (name.empty()) return;  // standard input: related locations in it name no file
  for (FileFindings& f : r.files)
    for (Diagnostic& d : f.diagnostics)
      for (RelatedLocation& l : d.related)
        if (l.file == name) l.file = shown;
}

// A guess at how long an input takes, only to schedule the costly ones first: a costly input
// started last leaves the other threads idle at the end of the run. The model's work grows with
// the text it reads, and a scene that includes a file a hundred times reads it a hundred times
// (with transforms), including what that file includes. So: the size of the text plus the cost
// of each file an `i` line names, counted once per line, recursively (memoised per file, with a
// depth limit against cycles). The included files are loaded through the run's DiskFileSource,
// which the analyses then reuse, so this reads nothing twice.
class CostEstimator {
 public:
  explicit CostEstimator(DiskFileSource& disk) : disk_(disk) {}

  std::uint64_t of_text(std::string_view text, const std::string& path, int depth = 0) {
    std::uint64_t cost = text.size();
    if (depth >= kMaxDepth) return cost;
    const std::string dir(model::directory_of(path));
    std::size_t i = 0;
    while (i < text.size()) {
      while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
      if (i + 2 < text.size() && text[i] == 'i' && (text[i + 1] == ' ' || text[i + 1] == '\t')) {
        std::size_t b = i + 2;
        while (b < text.size() && (text[b] == ' ' || text[b] == '\t')) ++b;
        std::size_t e = b;
        while (e < text.size() && !std::isspace(static_cast<unsigned char>(text[e]))) ++e;
        if (e > b) {
          const std::string word(text.substr(b, e - b));
          cost = saturating_add(cost, of_file(word[0] == '/' ? word : dir + word, depth + 1));
        }
      }
      // A plain loop: find_first_of("\n\r") calls memchr once per byte of the text, which
      // made this estimate a third of the time of a single large input.
      while (i < text.size() && text[i] != '\n' && text[i] != '\r') ++i;
      ++i;
    }
    return cost;
  }

 private:
  static constexpr int kMaxDepth = 8;

  static std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) {
    return a > UINT64_MAX - b ? UINT64_MAX : a + b;
  }

  std::uint64_t of_file(const std::string& path, int depth) {
    if (const auto it = memo_.find(path); it != memo_.end()) return it->second;
    memo_[path] = 0;  // in progress: a cycle counts nothing
    std::string error;
    const model::LoadedFile* f = disk_.load(path, error);
    const std::uint64_t cost = f ? of_text(f->text, path, depth) : 0;
    memo_[path] = cost;
    return cost;
  }

  DiskFileSource& disk_;
  std::map<std::string, std::uint64_t> memo_;
};

std::string changed_message(const std::string& shown) {
  return fmt::format(
      "{}: changed while it was read (another program truncated it): the findings made from it "
      "are not reliable, and nothing was fixed in it; run again",
      shown);
}

// Opens every input (cheap: files are mapped, not read) and returns the readable ones in the
// order to start them: the costliest first.
std::vector<std::size_t> open_inputs(const std::vector<InputFile>& inputs, DiskFileSource& disk,
                                     std::vector<std::unique_ptr<SourceFile>>& sources,
                                     std::vector<std::string>& errors) {
  std::vector<std::size_t> order;
  sources.resize(inputs.size());
  errors.resize(inputs.size());
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    auto source = std::make_unique<SourceFile>();
    std::string problem;
    if (inputs[i].content) {
      source->assign(*inputs[i].content);
    } else if (!source->open(inputs[i].path, problem)) {
      errors[i] = fmt::format("{}: {}", inputs[i].shown, problem);
      continue;
    }
    sources[i] = std::move(source);
    order.push_back(i);
  }
  if (order.size() < 2) return order;  // nothing to schedule
  std::vector<std::uint64_t> cost(inputs.size(), 0);
  CostEstimator estimate(disk);
  for (std::size_t i : order)
    cost[i] = estimate.of_text(sources[i]->text(),
                               inputs[i].path == "-" ? std::string() : inputs[i].path);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  return order;
}

}  // namespace

std::vector<FixedInput> fix_inputs(const std::vector<InputFile>& inputs, DiskFileSource& disk,
                                   const RunOptions& options) {
  std::vector<FixedInput> out(inputs.size());
  std::vector<std::unique_ptr<SourceFile>> sources;
  std::vector<std::string> errors;
  const std::vector<std::size_t> order = open_inputs(inputs, disk, sources, errors);
  for (std::size_t i = 0; i < inputs.size(); ++i) out[i].error = std::move(errors[i]);
  parallel_for(order, options.jobs, [&](std::size_t i) {
    const FixOutcome f = fix_text(analysis_name(inputs[i]), sources[i]->text(), disk,
                                  options_for(inputs[i], options));
    out[i].read = true;
    out[i].before = sources[i]->text();
    out[i].after = f.text;
    out[i].fixes = f.fixes;
  });
  // Never write back what was made from a file that changed while it was read: its text has
  // zeros where another program cut it.
  for (std::size_t i : order)
    if (sources[i]->changed()) {
      out[i] = FixedInput{};
      out[i].error = changed_message(inputs[i].shown);
    }
  return out;
}

RunResult lint_inputs(const std::vector<InputFile>& inputs, DiskFileSource& disk,
                      const RunOptions& options) {
  RunResult run;
  struct Slot {
    std::string error;
    bool read = false;
    LintResult result;
    numerics::WorkCounters work;  // (counters are per thread: each task measures its own)
  };
  std::vector<Slot> slots(inputs.size());
  std::vector<std::string> errors;
  const std::vector<std::size_t> order = open_inputs(inputs, disk, run.sources, errors);
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    slots[i].error = std::move(errors[i]);
    slots[i].read = run.sources[i] != nullptr;
  }

  parallel_for(order, options.jobs, [&](std::size_t i) {
    const numerics::WorkScope scope;
    const std::string name = analysis_name(inputs[i]);
    slots[i].result =
        lint_text(name, run.sources[i]->text(), disk, options_for(inputs[i], options));
    rename_input(slots[i].result, name, inputs[i].shown);
    slots[i].work = scope.delta();
  });
  for (const Slot& s : slots) run.work += s.work;

  // Suppressions of files seen by several analyses: used if any analysis used them.
  std::map<std::string, std::vector<bool>> used;
  for (const Slot& s : slots)
    for (const FileFindings& f : s.result.files) {
      const auto& entries = f.suppressions.entries;
      if (entries.empty()) continue;
      auto [it, fresh] = used.try_emplace(f.key, entries.size(), false);
      if (it->second.size() != entries.size()) continue;  // the file changed between reads
      for (std::size_t k = 0; k < entries.size(); ++k)
        if (entries[k].used) it->second[k] = true;
    }

  std::unordered_set<std::string> reported;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    Slot& s = slots[i];
    if (!s.error.empty()) run.errors.push_back(std::move(s.error));
    if (!s.read) continue;
    run.checked.push_back(inputs[i].shown);
    for (const std::string& p : s.result.problems) run.errors.push_back(p);
    for (FileFindings& f : s.result.files) {
      if (const auto it = used.find(f.key);
          it != used.end() && it->second.size() == f.suppressions.entries.size())
        finish_suppressions(f, &it->second);
      else
        finish_suppressions(f);
      ReportedFile out{f.path, f.text, {}};
      for (Diagnostic& d : f.diagnostics)
        if (reported
                .insert(fmt::format("{}\x1f{}\x1f{}\x1f{}", f.key, d.range.start.offset,
                                    rule_info(d.rule).code, d.message))
                .second)
          out.diagnostics.push_back(std::move(d));
      if (!out.diagnostics.empty()) run.files.push_back(std::move(out));
    }
  }
  // A file truncated by another program while it was read was read with zeros for what it lost:
  // a problem of the run (exit 2), whatever was found in it.
  for (std::size_t i = 0; i < inputs.size(); ++i)
    if (run.sources[i] && run.sources[i]->changed())
      run.errors.push_back(changed_message(inputs[i].shown));
  for (const std::string& key : disk.changed_while_read())
    run.errors.push_back(changed_message(key));
  return run;
}

}  // namespace mgf::lint
