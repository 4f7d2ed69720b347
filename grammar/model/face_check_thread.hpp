// Runs the numeric checks of a large file's faces (face_checks.hpp) on a second thread while the
// fold goes on.
//
// For a converter's mesh these checks were about two fifths of the model's time (the 100 MB
// mesh: 0.25 of 0.66 s), and they need nothing of the fold's state that cannot be copied in a
// few words: the `p` lines the face's vertices refer to (immutable text), the world transform
// (built by the fold before the hand-off, immutable, kept by the model's transform records)
// and the contour sizes. The thread re-reads the face's words from the text itself, so a face
// costs the fold a few words in a batch (reused, so no fresh memory is touched); batches go
// over under a lock, a bounded number in flight.
//
// The thread's findings come back with the number of the face they belong to. The fold keeps
// its own findings of the same rules in that file in the same numbering (in the order the checks
// would have run inline) and merges both at the end, so caps, summaries and the order of the
// diagnostics are exactly those of an inline run.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "grammar/model/face_checks.hpp"
#include "grammar/numerics/work_counters.hpp"

namespace mgf::model {

// The numeric findings of one side of a split run (the face thread, or the fold while the thread
// runs), numbered by face, kept as the merge needs them to reproduce a run on one thread: of each
// rule the first `cap` + 1 (Options::max_findings_per_rule; 0 keeps all), with messages for the
// first `cap`, and the rest only counted. That is enough: whatever the other side found, the
// first `cap` stored of a rule are among the first `cap` of each side, and the summary goes at
// the first one left out, which is at the latest either side's next. (Findings are counted where
// the model's cap counts stored ones: the same, because no finding of the main file is a repeat:
// it is read once, and each check reports a rule at most once per line.)
class CappedFindings {
 public:
  struct Finding {
    std::uint32_t face;  // the number of the face (FaceCheckThread::add() calls before it)
    FileId file;
    RuleId rule;
    Range range;
    std::string message;  // empty past the first `cap` of its rule
  };

  // With `keep_counted`, the findings past the cap are kept too (without messages), so that the
  // merge can ask Options::filter about each.
  explicit CappedFindings(std::uint32_t cap, bool keep_counted = false)
      : cap_(cap), keep_counted_(keep_counted) {}
  // Whether a finding of `rule` added now gets its message (so it is worth formatting).
  bool wants(RuleId rule) { return cap_ == 0 || kept(rule) < cap_; }
  void add(std::uint32_t face, FileId file, RuleId rule, Range range, std::string message);

  std::vector<Finding> findings;    // in the order added
  std::vector<std::uint64_t> more;  // by rule: findings only counted

 private:
  std::uint32_t& kept(RuleId rule);
  std::uint32_t cap_;
  bool keep_counted_;
  std::vector<std::uint32_t> kept_;  // by rule: in `findings`
};

class FaceCheckThread {
 public:
  struct Result {
    CappedFindings findings;      // in face order, then in the order the checks made them
    numerics::WorkCounters work;  // what the thread's checks did
    std::uint64_t numbers_parsed = 0;
  };

  // Checks faces of file `file`, whose vertices may refer to any of `texts` (FileId -> text;
  // the views must outlive the thread), keeping the findings as CappedFindings(`max_formatted`,
  // `keep_counted`) does. Throws
  // std::system_error when no thread can be made.
  FaceCheckThread(std::vector<std::string_view> texts, FileId file, std::uint32_t max_formatted,
                  bool keep_counted, bool eager);
  // Stops the thread and joins it (findings not taken are dropped).
  ~FaceCheckThread();
  FaceCheckThread(const FaceCheckThread&) = delete;
  FaceCheckThread& operator=(const FaceCheckThread&) = delete;

  // Whether a position in file `f` can be handed over.
  bool knows(FileId f) const { return f < files_known_; }
  // Hands over a face for FaceChecker::check_face: its logical line starts at byte `begin` of the
  // file, on physical line `first_line`; `points` must all be in files knows() accepts, `world`
  // must stay alive until finish(). Waits while the thread is several batches behind.
  void add(std::uint32_t begin, std::uint32_t first_line, bool holes, bool has_normals,
           const geometry::Transform* world, std::span<const std::uint32_t> sizes,
           std::span<const PointRef> points);
  // Faces handed over so far.
  std::uint32_t faces() const { return faces_; }
  // Waits for every face to be checked and returns the findings. Rethrows what the thread
  // threw (such as std::bad_alloc). Call once.
  Result finish();

 private:
  using Batch = std::vector<std::uint32_t>;
  static constexpr std::size_t kBatchWords = std::size_t{16} << 10;  // 64 KiB: stays in cache
  static constexpr std::size_t kMaxQueued = 4;

  class Sink;
  void submit();
  void run() noexcept;
  void check_until_done();
  bool take(Batch& b);
  void give_back(Batch& b);
  void check_batch(const Batch& batch, FaceChecker& checker, Sink& sink);

  // Three groups on their own cache lines: what only the fold touches, what both do under the
  // lock, and what only the thread touches (sharing a line made each side wait for the other's
  // writes: the 100 MB mesh's fold was no faster with the thread than without).
  alignas(64) std::uint32_t faces_ = 0;  // the fold's side
  std::size_t files_known_;
  const FileId file_;
  Batch filling_;

  alignas(64) std::mutex mutex_;
  std::condition_variable work_;   // a batch is queued, or done_
  std::condition_variable space_;  // a batch was taken
  std::deque<Batch> queued_;
  std::vector<Batch> spare_;
  bool done_ = false;
  std::exception_ptr failure_;

  alignas(64) const std::vector<std::string_view> texts_;  // the thread's side
  const FileId checked_file_;
  const bool eager_;
  Result result_;  // until the thread ends

  std::thread thread_;
};

}  // namespace mgf::model
