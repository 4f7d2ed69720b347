// Large files grow the model's arrays by tens of megabytes. With 4 KiB pages the first touch of
// each page is a fault that costs more than the work done on it (measured: a quarter of the run
// on a virtual machine), so the big arrays ask for transparent huge pages over their capacity,
// which cuts the faults 512-fold. The advice is only a hint: nothing changes when the kernel
// declines it or the platform has no such thing.
#pragma once

#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace mgf::model {

// Advises huge pages for the whole 2 MiB pages inside [data, data + bytes). Never fails.
inline void advise_huge_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1),
                       last = (begin + bytes) & ~(kHuge - 1);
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

}  // namespace mgf::model
