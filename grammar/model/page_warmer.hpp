// Faults fresh memory in on a second core, just ahead of a writer that fills it front to back.
//
// On the virtual machines editors and CI run on, the first touch of fresh memory is dear: a
// 2 MiB huge page costs a few milliseconds to fault in and clear (the host backs the guest's
// memory lazily), and the first analysis of the 100 MB mesh spent a fifth of its time there,
// with the second core idle. A PageWarmer's thread asks the kernel to populate the pages a
// little ahead of where the writer is (madvise MADV_POPULATE_WRITE), so the writer finds them
// present. Populating never changes what memory holds (present pages are left alone, absent ones
// become the zeros a first touch would have found), so it cannot race with the writer's data,
// and a stale or wrong range costs at most some memory faulted in early.
//
// The writer reports progress now and then (advance); the thread keeps each track populated up
// to `lead` bytes beyond it, rounded up to the huge page, so at the end at most one huge page
// per track is populated that a writer without the warmer would not have touched.
//
// Where the platform cannot populate pages (not Linux, a kernel before 5.14) or there is no
// second core, a warmer does nothing and costs nothing.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

namespace mgf::model {

class PageWarmer {
 public:
  // A warmer for `tracks` independent ranges, each kept populated `lead_bytes` beyond what its
  // writer has used. Starts its thread at once when warming is possible. Never throws: when the
  // thread cannot be made, the warmer is inactive.
  PageWarmer(std::size_t tracks, std::size_t lead_bytes) noexcept;
  // Stops the thread (within one huge page's populate) and joins it; stop() does it early, after
  // which the warmer is inactive. Idempotent.
  ~PageWarmer() { stop(); }
  void stop() noexcept;
  PageWarmer(const PageWarmer&) = delete;
  PageWarmer& operator=(const PageWarmer&) = delete;

  // Whether a thread is warming.
  bool active() const { return thread_.joinable(); }

  // Track `i` is now [base, base + capacity) with its first `used` bytes written. A new base
  // (the writer's buffer moved) starts the track over. Cheap unless the writer has moved past
  // what was last asked for: then a relaxed store and a wake-up. `i` must be below `tracks`.
  void advance(std::size_t i, const void* base, std::size_t capacity, std::size_t used) noexcept;

  // Total bytes the thread has asked the kernel to populate (for tests and benchmarks).
  std::size_t populated_bytes() const { return populated_.load(std::memory_order_relaxed); }

  // Whether this process can warm at all (Linux with MADV_POPULATE_WRITE, two or more cores).
  static bool supported() noexcept;

 private:
  struct Track {
    std::atomic<const char*> base{nullptr};
    std::atomic<std::size_t> capacity{0};
    std::atomic<std::size_t> used{0};
    std::size_t reported = 0;  // writer side: `used` as last published
  };

  void run() noexcept;

  const std::size_t lead_;
  std::unique_ptr<Track[]> tracks_;
  const std::size_t count_;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<bool> stop_{false};
  std::atomic<std::size_t> populated_{0};
  std::thread thread_;
};

}  // namespace mgf::model
