#include "grammar/model/page_warmer.hpp"

#include <algorithm>
#include <cerrno>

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

// Populates the pages overlapping [begin, end). False when the kernel refuses the advice itself
// (EINVAL: too old to know it); other failures (a range no longer mapped) are not the warmer's
// business and count as done.
bool populate(std::uintptr_t begin, std::uintptr_t end) {
  begin &= ~(page_size() - 1);
  if (end <= begin) return true;
  if (madvise(reinterpret_cast<void*>(begin), end - begin, kPopulateWrite) == 0) return true;
  return errno != EINVAL;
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
    tracks_ = std::make_unique<Track[]>(tracks);
    thread_ = std::thread([this] { run(); });
  } catch (...) {  // no memory or no thread: the writer simply faults its own pages
    tracks_.reset();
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
  Track& t = tracks_[i];
  const auto* b = static_cast<const char*>(base);
  const bool moved = t.base.load(std::memory_order_relaxed) != b;
  // Between reports the thread has `lead_` bytes in hand; a report every half lead keeps it
  // ahead without waking it for every few kilobytes.
  if (!moved && used < t.reported + lead_ / 2 &&
      capacity == t.capacity.load(std::memory_order_relaxed))
    return;
  t.reported = used;
  t.capacity.store(capacity, std::memory_order_relaxed);
  t.used.store(used, std::memory_order_relaxed);
  t.base.store(b, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_one();
}

void PageWarmer::run() noexcept {
#if defined(__linux__)
  // What the thread has populated of each track: up to `done[i]` from `seen[i]`.
  std::vector<const char*> seen(count_, nullptr);
  std::vector<std::size_t> done(count_, 0);
  while (!stop_.load(std::memory_order_relaxed)) {
    const std::uint64_t generation = generation_.load(std::memory_order_acquire);
    bool worked = false;
    for (std::size_t i = 0; i < count_ && !stop_.load(std::memory_order_relaxed); ++i) {
      const Track& t = tracks_[i];
      const char* base = t.base.load(std::memory_order_relaxed);
      const std::size_t capacity = t.capacity.load(std::memory_order_relaxed);
      const std::size_t used = std::min(t.used.load(std::memory_order_relaxed), capacity);
      if (base != seen[i]) {
        seen[i] = base;
        done[i] = 0;
      }
      if (!base) continue;
      // The target ends on a huge page boundary (a fault populates the whole huge page anyway),
      // but never past the track.
      const auto start = reinterpret_cast<std::uintptr_t>(base);
      std::uintptr_t target = start + std::min(capacity, used + lead_);
      target = std::min((target + kHugePageBytes - 1) & ~(kHugePageBytes - 1), start + capacity);
      std::uintptr_t from = std::max(start + done[i], start + used);
      // One huge page at a time, so that a stop or a track further behind is seen soon.
      while (from < target && !stop_.load(std::memory_order_relaxed)) {
        const std::uintptr_t to = std::min(target, (from + kHugePageBytes) & ~(kHugePageBytes - 1));
        if (!populate(from, to)) return;  // the kernel cannot: stop warming altogether
        populated_.fetch_add(to - from, std::memory_order_relaxed);
        from = to;
        worked = true;
      }
      done[i] = std::max(done[i], static_cast<std::size_t>(from - start));
    }
    if (!worked) generation_.wait(generation, std::memory_order_acquire);
  }
#endif
}

}  // namespace mgf::model
