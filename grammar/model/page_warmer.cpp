#include "grammar/model/page_warmer.hpp"

#include <algorithm>

#include "grammar/model/huge_pages.hpp"

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace mgf::model {
namespace {

#if defined(__linux__)
// From Linux 5.14's uapi headers; older C libraries do not name it yet.
constexpr int kPopulateWrite =
#if defined(MADV_POPULATE_WRITE)
    MADV_POPULATE_WRITE;
#else
    23;
#endif

std::uintptr_t page_size() {
  static const auto size = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  return size;
}

// Whether this kernel knows the advice: asked once, of a page of our own.
bool kernel_populates() {
  static const bool known = [] {
    void* p =
        mmap(nullptr, page_size(), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) return false;
    const bool ok = madvise(p, page_size(), kPopulateWrite) == 0;
    munmap(p, page_size());
    return ok;
  }();
  return known;
}
#endif

}  // namespace

bool PageWarmer::supported() noexcept {
#if defined(__linux__)
  return std::thread::hardware_concurrency() >= 2 && kernel_populates();
#else
  return false;
#endif
}

PageWarmer::PageWarmer(std::size_t tracks, std::size_t lead_bytes) noexcept
    : lead_(lead_bytes), count_(tracks) {
  if (!supported()) return;
  try {
    reported_ = std::make_unique<Track[]>(tracks);
    published_ = std::make_unique<Track[]>(tracks);
    progress_ = std::make_unique<Progress[]>(tracks);
    thread_ = std::thread([this] { run(); });
  } catch (...) {  // no memory or no thread: the writer simply faults its own pages
    progress_.reset();
  }
}

void PageWarmer::stop() noexcept {
  if (!thread_.joinable()) return;
  stop_.store(true, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_one();
  thread_.join();
}

void PageWarmer::advance(std::size_t i, const void* base, std::size_t capacity,
                         std::size_t used) noexcept {
  if (!active() || i >= count_) return;
  Track& r = reported_[i];
  const auto* b = static_cast<const char*>(base);
  // Between reports the thread has `lead_` bytes in hand; a report every half lead keeps it
  // ahead without waking it for every few kilobytes.
  if (b == r.base && capacity == r.capacity && used < r.used + lead_ / 2) return;
  r = {b, capacity, used};
  {
    std::lock_guard lock(mutex_);
    published_[i] = r;
  }
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_one();
}

void PageWarmer::run() noexcept {
#if defined(__linux__)
  for (;;) {
    // Stop is checked after the generation is read: a stop() that bumped it before is seen here,
    // and one after it makes the wait below return at once.
    const std::uint64_t generation = generation_.load(std::memory_order_acquire);
    if (stop_.load(std::memory_order_relaxed)) return;
    bool worked = false;
    for (std::size_t i = 0; i < count_; ++i) {
      Track t;
      {
        std::lock_guard lock(mutex_);
        t = published_[i];
      }
      Progress& p = progress_[i];
      if (t.base != p.base || t.capacity != p.capacity) p = {t.base, t.capacity, 0};
      if (!t.base) continue;
      // The target ends on a huge page boundary (a fault populates the whole huge page anyway),
      // but never past the track.
      const auto start = reinterpret_cast<std::uintptr_t>(t.base);
      const std::size_t used = std::min(t.used, t.capacity);
      const std::uintptr_t end = start + t.capacity;
      const std::uintptr_t target = std::min(huge_page_ceil(start + used + lead_), end);
      std::uintptr_t from = start + std::max(p.done, used);
      // One huge page at a time, so that a stop or a track further behind is seen soon.
      while (from < target && !stop_.load(std::memory_order_relaxed)) {
        const std::uintptr_t to = std::min(target, huge_page_floor(from) + kHugePageBytes);
        const std::uintptr_t page_from = from & ~(page_size() - 1);
        // A failure (the range no longer mapped, or not writable) just skips the range.
        if (madvise(reinterpret_cast<void*>(page_from), to - page_from, kPopulateWrite) == 0)
          populated_.fetch_add(to - from, std::memory_order_relaxed);
        from = to;
        worked = true;
      }
      p.done = std::max(p.done, static_cast<std::size_t>(from - start));
    }
    if (!worked) generation_.wait(generation, std::memory_order_acquire);
  }
#endif
}

void PageWarmer::trim(std::size_t i, const void* base, std::size_t capacity,
                      std::size_t used) noexcept {
#if defined(__linux__)
  if (thread_.joinable() || !progress_ || i >= count_) return;
  const Progress& p = progress_[i];
  if (p.base != base || p.capacity != capacity) return;
  const auto start = reinterpret_cast<std::uintptr_t>(p.base);
  // From the first page wholly past the last byte used: where a huge page holds that byte, the
  // kernel splits it and frees the rest, so the track ends with less resident than a writer
  // without a warmer, whose first touch of that huge page faulted all of it in.
  const std::uintptr_t mask = ~(page_size() - 1);
  const std::uintptr_t used_end = start + std::min(used, capacity);
  const std::uintptr_t from = (used_end + page_size() - 1) & mask;
  const std::uintptr_t to =
      std::min(std::max(start + p.done, huge_page_ceil(used_end)), start + capacity) & mask;
  if (to > from) madvise(reinterpret_cast<void*>(from), to - from, MADV_DONTNEED);
#else
  (void)i;
  (void)base;
  (void)capacity;
  (void)used;
#endif
}

}  // namespace mgf::model
