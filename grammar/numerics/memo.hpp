// A value computed at most once, on first request, and then shared: the building block of the
// demand-driven numerics (a colour's chromaticity, a transform context's matrix, a primitive's
// tessellation). The model stores raw values next to a Memo; nothing is computed until a check, a
// hover or an export calls get().
//
// Thread-safe: concurrent first calls compute once (std::call_once) and every caller sees the same
// object, so results are bit-identical whoever asks first. If the computation throws (only
// std::bad_alloc is possible in this layer), nothing is stored and the next get() tries again.
#pragma once

#include <atomic>
#include <mutex>
#include <optional>
#include <utility>

namespace mgf::numerics {

template <typename T>
class Memo {
 public:
  Memo() = default;
  Memo(const Memo&) = delete;
  Memo& operator=(const Memo&) = delete;

  // Returns the stored value, computing it with `compute()` (which must return a T) on the first
  // call.
  template <typename F>
  const T& get(F&& compute) const {
    std::call_once(once_, [&] {
      value_.emplace(std::forward<F>(compute)());
      ready_.store(true, std::memory_order_release);
    });
    return *value_;
  }

  // True once get() has completed; lets tests and dumps distinguish "not computed yet".
  bool ready() const { return ready_.load(std::memory_order_acquire); }

  // The value if it has been computed, else null. Never computes.
  const T* peek() const { return ready() ? &*value_ : nullptr; }

 private:
  mutable std::once_flag once_;
  mutable std::optional<T> value_;
  mutable std::atomic<bool> ready_{false};
};

}  // namespace mgf::numerics
