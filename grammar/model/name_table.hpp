// An open-addressing hash map from names to dense indices, for the model's three name spaces.
// Converter-style files define hundreds of thousands of unique vertex names and use each a few
// times, so lookups and inserts are the fold's hottest path: the table stores only a 32-bit tag
// and an index per slot (8 bytes), keys live with the caller, and nothing is allocated per
// lookup. A slot's position is the top bits of its tag, so growing the table never goes back to
// the keys (which would be a cache miss per name).
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

#include "grammar/model/huge_pages.hpp"

namespace mgf::model {

// 64-bit multiply-mix hash over the bytes of a short key. Not cryptographic. Keys are read in
// whole words (the tail as two overlapping loads), since most names are shorter than 16 bytes.
inline std::uint64_t hash_name(std::string_view s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  auto load = [](const unsigned char* q, std::size_t bytes) {
    std::uint64_t w = 0;
    std::memcpy(&w, q, bytes);
    return w;
  };
  std::uint64_t h = 0x9e3779b97f4a7c15ull ^ n;
  std::size_t i = 0;
  for (; i + 8 < n; i += 8) {
    h = (h ^ load(p + i, 8)) * 0xff51afd7ed558ccdull;
    h ^= h >> 32;
  }
  const std::size_t rest = n - i;  // 0..8 bytes
  std::uint64_t tail;
  if (rest >= 4)
    tail = load(p + i, 4) | (load(p + n - 4, 4) << 32);
  else if (rest > 0)
    tail = p[i] | (std::uint64_t{p[i + rest / 2]} << 8) | (std::uint64_t{p[n - 1]} << 16);
  else
    tail = 0;
  h = (h ^ tail) * 0xc4ceb9fe1a85ec53ull;
  return h ^ (h >> 29);
}

// Whether two names are equal, compared in at most two loads each for names of up to 16 bytes
// (overlapping loads of the first and last bytes, never past either name): most lookups are of
// short names whose tags already matched, where a call to memcmp costs more than the compare.
inline bool names_equal(std::string_view a, std::string_view b) {
  const std::size_t n = a.size();
  if (n != b.size()) return false;
  const char *p = a.data(), *q = b.data();
  auto same = [&](std::size_t at, auto word) {
    decltype(word) x, y;
    std::memcpy(&x, p + at, sizeof x);
    std::memcpy(&y, q + at, sizeof y);
    return x == y;
  };
  if (n >= 8 && n <= 16) return same(0, std::uint64_t{}) && same(n - 8, std::uint64_t{});
  if (n >= 4 && n < 8) return same(0, std::uint32_t{}) && same(n - 4, std::uint32_t{});
  if (n < 4) {
    for (std::size_t i = 0; i < n; ++i)
      if (p[i] != q[i]) return false;
    return true;
  }
  return std::memcmp(p, q, n) == 0;
}

class NameTable {
 public:
  static constexpr std::uint32_t kAbsent = 0xffffffffu;

  // Index of `name`, or kAbsent. `key_of(i)` must return the name stored for index i.
  template <typename KeyOf>
  std::uint32_t find(std::string_view name, std::uint64_t hash, const KeyOf& key_of) const {
    if (slots_.empty()) return kAbsent;
    const auto tag = static_cast<std::uint32_t>(hash >> 32);
    for (std::size_t i = tag >> shift_;; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.index == kAbsent) return kAbsent;
      if (s.tag == tag && names_equal(key_of(s.index), name)) return s.index;
    }
  }

  // Starts loading the slot where a lookup of `hash` begins, so that several lookups issued
  // together (the vertices of a face) wait for memory once rather than one after another.
  void prefetch(std::uint64_t hash) const {
    if (!slots_.empty())
      __builtin_prefetch(&slots_[static_cast<std::uint32_t>(hash >> 32) >> shift_]);
  }

  // Adds `index` under the name whose hash is `hash`; the caller has checked that the name is
  // absent. `key_of` is as for find().
  void insert(std::uint64_t hash, std::uint32_t index) {
    if ((count_ + 1) * 2 > slots_.size()) grow();
    place(static_cast<std::uint32_t>(hash >> 32), index);
    ++count_;
  }

  // Whether the next insert grows the table (it holds at most one name per two slots).
  bool full() const { return (count_ + 1) * 2 > slots_.size(); }

  // Makes room for `names` entries without growing: every growth re-places all entries so far,
  // a cache miss each once the table outgrows the caches. Only grows the table.
  void reserve(std::size_t names) {
    const std::size_t size = std::bit_ceil(std::max<std::size_t>(64, names * 2));
    if (size > slots_.size()) resize(size);
  }

  std::size_t size() const { return count_; }
  std::size_t memory_bytes() const { return slots_.capacity() * sizeof(Slot); }

 private:
  struct Slot {
    std::uint32_t tag = 0;
    std::uint32_t index = kAbsent;
  };

  void place(std::uint32_t tag, std::uint32_t index) {
    for (std::size_t i = tag >> shift_;; i = (i + 1) & mask_)
      if (slots_[i].index == kAbsent) {
        slots_[i] = {tag, index};
        return;
      }
  }

  void grow() { resize(slots_.empty() ? 64 : slots_.size() * 2); }
  void resize(std::size_t size) {
    std::vector<Slot> old = std::move(slots_);
    slots_.reserve(size);
    advise_huge_pages(slots_);
    slots_.assign(size, Slot{});
    mask_ = size - 1;
    shift_ = 32 - std::countr_zero(size);
    for (const Slot& s : old)
      if (s.index != kAbsent) place(s.tag, s.index);
  }

  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  int shift_ = 32;
  std::size_t count_ = 0;
};

}  // namespace mgf::model
