// Large files grow the model's arrays by tens of megabytes. With 4 KiB pages the first touch of
// each page is a fault that costs more than the work done on it (measured: a quarter of the run
// on a virtual machine), so the big arrays ask for transparent huge pages over their capacity,
// which cuts the faults 512-fold. The advice is only a hint: nothing changes when the kernel
// declines it or the platform has no such thing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <utility>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace mgf::model {

inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

// An address rounded down / up to a huge page boundary.
constexpr std::uintptr_t huge_page_floor(std::uintptr_t a) {
  return a & ~std::uintptr_t{kHugePageBytes - 1};
}
constexpr std::uintptr_t huge_page_ceil(std::uintptr_t a) {
  return huge_page_floor(a + kHugePageBytes - 1);
}

// Advises huge pages for the whole 2 MiB pages inside [data, data + bytes). Never fails.
inline void advise_huge_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = huge_page_ceil(begin), last = huge_page_floor(begin + bytes);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

// The same for a vector's reserved capacity.
template <typename Vector>
void advise_huge_pages(const Vector& v) {
  advise_huge_pages(v.data(), v.capacity() * sizeof(*v.data()));
}

// An owned, uninitialised block of `bytes`, for storage that is filled once and never moves.
// A block of a whole number of huge pages is mapped on its own, aligned to them and advised, so
// that it is faulted in 2 MiB at a time: memory from malloc is placed wherever the allocator
// likes, and only the huge pages wholly inside it can be advised (a block of exactly one would
// get none). Other sizes come from operator new. Allocation failure throws std::bad_alloc.
class HugeBlock {
 public:
  HugeBlock() = default;  // holds nothing (data() is null)
  explicit HugeBlock(std::size_t bytes) : bytes_(bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (bytes % kHugePageBytes == 0 && bytes > 0) {
      const std::size_t span = bytes + kHugePageBytes;
      void* p = mmap(nullptr, span, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (p == MAP_FAILED) throw std::bad_alloc();
      const auto base = reinterpret_cast<std::uintptr_t>(p);
      const std::uintptr_t aligned = huge_page_ceil(base);
      if (aligned > base) munmap(p, aligned - base);
      if (base + span > aligned + bytes)
        munmap(reinterpret_cast<void*>(aligned + bytes), base + span - (aligned + bytes));
      data_ = reinterpret_cast<void*>(aligned);
      madvise(data_, bytes, MADV_HUGEPAGE);
      mapped_ = true;
      return;
    }
#endif
    data_ = ::operator new(bytes);
  }
  HugeBlock(HugeBlock&& o) noexcept
      : data_(std::exchange(o.data_, nullptr)), bytes_(o.bytes_), mapped_(o.mapped_) {}
  HugeBlock& operator=(HugeBlock&& o) noexcept {
    if (this != &o) {
      release();
      data_ = std::exchange(o.data_, nullptr);
      bytes_ = o.bytes_;
      mapped_ = o.mapped_;
    }
    return *this;
  }
  HugeBlock(const HugeBlock&) = delete;
  HugeBlock& operator=(const HugeBlock&) = delete;
  ~HugeBlock() {
    release();
  }

  void* data() const {
    return data_;
  }

 private:
  void release() {
    if (!data_) return;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (mapped_) {
      munmap(data_, bytes_);
      data_ = nullptr;
      return;
    }
#endif
    ::operator delete(data_);
    data_ = nullptr;
  }

  void* data_ = nullptr;
  std::size_t bytes_ = 0;
  bool mapped_ = false;
};

}  // namespace mgf::model
