#include "grammar/model/face_check_thread.hpp"

#include <utility>

namespace mgf::model {
namespace {

// A face in a batch: begin, first line, flags, number of points, number of contour sizes (0: one
// contour of all the points), the world transform's address when kWorld (two words), the
// sizes, then each point as its offset (kSameFile: in the face's file; kNone: no `p` line) or
// as file and offset.
constexpr std::uint32_t kHoles = 1, kNormals = 2, kWorld = 4, kSameFile = 8;

}  // namespace

std::uint32_t& CappedFindings::kept(RuleId rule) {
  const auto i = static_cast<std::size_t>(rule);
  if (i >= kept_.size()) kept_.resize(i + 1, 0);
  return kept_[i];
}

void CappedFindings::add(std::uint32_t face, FileId file, RuleId rule, Range range,
                         std::string message) {
  std::uint32_t& n = kept(rule);
  if (cap_ != 0 && n > cap_) {
    if (keep_counted_) {
      findings.push_back({face, file, rule, range, std::string()});
      return;
    }
    const auto i = static_cast<std::size_t>(rule);
    if (i >= more.size()) more.resize(i + 1, 0);
    ++more[i];
    return;
  }
  ++n;
  findings.push_back({face, file, rule, range, std::move(message)});
}

// The thread's sink: collects findings with their face's number. No include is being recorded on
// the top level, so the world notes have nothing to do.
class FaceCheckThread::Sink final : public FindingSink {
 public:
  Sink(const std::vector<std::string_view>& texts, CappedFindings& findings)
      : texts_(texts), findings_(findings) {}
  std::uint32_t face = 0;

  std::string_view file_text(FileId f) override { return texts_[f]; }
  bool wants_finding(FileId, RuleId rule) override { return findings_.wants(rule); }
  void report_finding(FileId f, RuleId rule, Range range, std::string message) override {
    findings_.add(face, f, rule, range, std::move(message));
  }
  void note_world(double, double) override {}
  void note_sensitive() override {}

 private:
  const std::vector<std::string_view>& texts_;
  CappedFindings& findings_;
};

FaceCheckThread::FaceCheckThread(std::vector<std::string_view> texts, FileId file,
                                 std::uint32_t max_formatted, bool keep_counted, bool eager)
    : files_known_(texts.size()),
      file_(file),
      texts_(std::move(texts)),
      checked_file_(file),
      eager_(eager),
      result_{CappedFindings(max_formatted, keep_counted), {}, 0} {
  filling_.reserve(kBatchWords + 64);
  spare_.reserve(kMaxQueued + 1);
  thread_ = std::thread([this] { run(); });
}

FaceCheckThread::~FaceCheckThread() {
  {
    std::lock_guard lock(mutex_);
    done_ = true;
  }
  work_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void FaceCheckThread::add(std::uint32_t begin, std::uint32_t first_line, bool holes,
                          bool has_normals, const geometry::Transform* world,
                          std::span<const std::uint32_t> sizes, std::span<const PointRef> points) {
  bool same_file = true;
  for (const PointRef& p : points) same_file &= !p.point.valid() || p.point.file == file_;
  const bool one_contour = sizes.size() == 1 && sizes[0] == points.size();
  Batch& b = filling_;
  b.push_back(begin);
  b.push_back(first_line);
  b.push_back((holes ? kHoles : 0) | (has_normals ? kNormals : 0) | (world ? kWorld : 0) |
              (same_file ? kSameFile : 0));
  b.push_back(static_cast<std::uint32_t>(points.size()));
  b.push_back(one_contour ? 0 : static_cast<std::uint32_t>(sizes.size()));
  if (world) {
    const auto address = reinterpret_cast<std::uintptr_t>(world);
    b.push_back(static_cast<std::uint32_t>(address));
    b.push_back(static_cast<std::uint32_t>(static_cast<std::uint64_t>(address) >> 32));
  }
  if (!one_contour) b.insert(b.end(), sizes.begin(), sizes.end());
  for (const PointRef& p : points) {
    if (!same_file) b.push_back(p.point.valid() ? p.point.file : kNone);
    b.push_back(p.point.valid() ? p.point.offset : kNone);
  }
  ++faces_;
  if (b.size() >= kBatchWords) submit();
}

void FaceCheckThread::submit() {
  if (filling_.empty()) return;
  Batch next;
  {
    std::unique_lock lock(mutex_);
    space_.wait(lock, [this] { return queued_.size() < kMaxQueued; });
    queued_.push_back(std::move(filling_));
    if (!spare_.empty()) {
      next = std::move(spare_.back());
      spare_.pop_back();
    }
  }
  work_.notify_one();
  filling_ = std::move(next);
  filling_.clear();
  filling_.reserve(kBatchWords + 64);
}

FaceCheckThread::Result FaceCheckThread::finish() {
  submit();
  {
    std::lock_guard lock(mutex_);
    done_ = true;
  }
  work_.notify_one();
  if (thread_.joinable()) thread_.join();
  if (failure_) std::rethrow_exception(failure_);
  return std::move(result_);
}

void FaceCheckThread::run() noexcept {
  try {
    check_until_done();
  } catch (...) {
    // Nothing more is checked; the fold's batches are still taken (it never waits on a thread
    // that stopped), and finish() rethrows.
    {
      std::lock_guard lock(mutex_);
      failure_ = std::current_exception();
    }
    for (Batch b; take(b);) give_back(b);
  }
  result_.work = numerics::work_counters();
}

void FaceCheckThread::check_until_done() {
  // The thread's own copy, in memory it allocates: the fold's small allocations sit next to the
  // original, and their writes made every read of it a miss.
  const std::vector<std::string_view> texts = texts_;
  Sink sink(texts, result_.findings);
  FaceChecker checker(sink, result_.numbers_parsed, eager_);
  for (Batch b; take(b);) {
    check_batch(b, checker, sink);
    give_back(b);
  }
}

bool FaceCheckThread::take(Batch& b) {
  {
    std::unique_lock lock(mutex_);
    work_.wait(lock, [this] { return !queued_.empty() || done_; });
    if (queued_.empty()) return false;  // done, and nothing left
    b = std::move(queued_.front());
    queued_.pop_front();
  }
  space_.notify_one();
  return true;
}

// Never throws: spare_ has room for every batch there can be (reserved at the start).
void FaceCheckThread::give_back(Batch& b) {
  b.clear();
  std::lock_guard lock(mutex_);
  if (spare_.size() < spare_.capacity()) spare_.push_back(std::move(b));
  b = Batch();
}

void FaceCheckThread::check_batch(const Batch& b, FaceChecker& checker, Sink& sink) {
  syntax::Scanner scanner(sink.file_text(checked_file_));
  syntax::LogicalLine line;
  std::vector<PointRef> points;
  for (std::size_t i = 0; i < b.size(); ++sink.face) {
    const std::uint32_t begin = b[i], first_line = b[i + 1], flags = b[i + 2], n = b[i + 3],
                        contours = b[i + 4];
    i += 5;
    const geometry::Transform* world = nullptr;
    if (flags & kWorld) {
      const std::uint64_t address = b[i] | (static_cast<std::uint64_t>(b[i + 1]) << 32);
      world = reinterpret_cast<const geometry::Transform*>(static_cast<std::uintptr_t>(address));
      i += 2;
    }
    const std::uint32_t all[1] = {n};
    const std::span<const std::uint32_t> sizes =
        contours == 0 ? std::span<const std::uint32_t>(all) : std::span(b).subspan(i, contours);
    i += contours;
    points.clear();
    for (std::uint32_t k = 0; k < n; ++k) {
      const FileId f = flags & kSameFile ? checked_file_ : b[i++];
      const std::uint32_t offset = b[i++];
      // The slot key only spreads positions over the cache: `p` lines are 8 bytes or more, and
      // another file's are moved away from the same offsets in this one.
      points.push_back(
          {offset == kNone ? TextRef{} : TextRef{f, offset}, (offset >> 3) + f * 0x9e3779b1u});
    }
    scanner.seek(begin, first_line);
    if (!scanner.next(line)) continue;  // cannot happen: the fold read a face there
    checker.check_face(checked_file_, line.tokens, (flags & kHoles) != 0, sizes, points, world,
                       (flags & kNormals) != 0);
  }
}

}  // namespace mgf::model
