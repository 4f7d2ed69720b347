// Faults fresh memory in on a second core, just ahead of a writer that fills it front to back.
//
// On the virtual machines editors and CI run on, the first touch of fresh memory is dear: a
// 2 MiB huge page costs a few milliseconds to fault in and clear (the host backs the guest's
// memory lazily), and the server's first analysis of the 100 MB mesh spent ~130 ms there, with
// the second core idle. A PageWarmer's thread asks the kernel to populate the pages a little
// ahead of where the writer is (madvise MADV_POPULATE_WRITE), so the writer finds them present.
// Populating never changes what memory holds (present pages are left alone, absent ones become
// the zeros a first touch would have found), so it cannot race with the writer's data. The
// ranges are the writer's buffers, published under a lock (never torn). When a buffer moves,
// the thread may go on populating the old one until it sees the report of the new: pages of
// memory the writer has given back, faulted in for nothing (a failure of the advice just skips
// the range).
//
// The writer reports progress now and then (advance); the thread keeps each track populated up
// to `lead` bytes beyond it, rounded up to the huge page. At the end, trim() gives back every
// page past the writer's last one, which leaves a track with no more resident than a writer
// without a warmer would have (less, where a huge page held the last byte).
//
// Where the platform cannot populate pages (not Linux, a kernel before 5.14) or there is no
// second core, a warmer does nothing and costs nothing.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>

namespace mgf::model {

class PageWarmer {
 public:
  // A warmer for `tracks` independent ranges, each kept populated `lead_bytes` beyond what its
  // writer has used. Starts its thread at once when warming is possible. Never throws: when the
  // thread cannot be made, the warmer is inactive.
  PageWarmer(std::size_t tracks, std::size_t lead_bytes) noexcept;
  // Stops the thread and joins it, as stop() does.
  ~PageWarmer() { stop(); }
  PageWarmer(const PageWarmer&) = delete;
  PageWarmer& operator=(const PageWarmer&) = delete;

  // Stops the thread (after the huge page it is populating, if any) and joins it; the warmer is
  // then inactive. Idempotent.
  void stop() noexcept;

  // Whether a thread is warming.
  bool active() const { return thread_.joinable(); }

  // Track `i` is now [base, base + capacity) with its first `used` bytes written; one writer
  // thread reports all tracks. A new base or capacity (the writer's buffer moved) starts the
  // track over. Cheap unless the writer is half the lead past its last report: then a lock and
  // a wake-up. Ignored when inactive or when `i` is not below `tracks`.
  void advance(std::size_t i, const void* base, std::size_t capacity, std::size_t used) noexcept;

  // After stop(): gives back the pages of [base + used, base + capacity) from the first one
  // wholly past `used`, up to the end of what the thread populated or of the huge page holding
  // the last byte used, whichever is further (MADV_DONTNEED: that part of the buffer is unused,
  // and reads as zeros again). Does nothing unless `base` and `capacity` are what the thread
  // last saw of track `i`.
  void trim(std::size_t i, const void* base, std::size_t capacity, std::size_t used) noexcept;

  // Total bytes the kernel populated at the thread's request (for tests and benchmarks).
  std::size_t populated_bytes() const { return populated_.load(std::memory_order_relaxed); }

  // Whether this process can warm at all (Linux with MADV_POPULATE_WRITE, two or more cores).
  static bool supported() noexcept;

 private:
  struct Track {
    const char* base = nullptr;
    std::size_t capacity = 0;
    std::size_t used = 0;
  };
  // What the thread keeps of a track between passes.
  struct Progress {
    const char* base = nullptr;
    std::size_t capacity = 0;
    std::size_t done = 0;  // populated (or passed over) from base up to here
  };

  void run() noexcept;

  const std::size_t lead_;
  const std::size_t count_;
  std::unique_ptr<Track[]> reported_;     // writer side: as last published
  std::unique_ptr<Track[]> published_;    // under mutex_
  std::unique_ptr<Progress[]> progress_;  // thread side; read by trim() once stopped
  std::mutex mutex_;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<bool> stop_{false};
  std::atomic<std::size_t> populated_{0};
  std::thread thread_;
};

}  // namespace mgf::model
