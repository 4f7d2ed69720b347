// An open-addressing hash map from names to dense indices, for the model's three name spaces.
// Converter-style files define hundreds of thousands of unique vertex names and use each a few
// times, so lookups and inserts are the fold's hottest path: the table stores only a 32-bit tag
// and an index per slot (8 bytes), keys live with the caller (and are rehashed from there when
// the table grows), and nothing is allocated per lookup.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace mgf::model {

// 64-bit multiply-mix hash over the bytes of a short key. Not cryptographic.
inline std::uint64_t hash_name(std::string_view s) {
  std::uint64_t h = 0x9e3779b97f4a7c15ull ^ s.size();
  std::size_t i = 0;
  for (; i + 8 <= s.size(); i += 8) {
    std::uint64_t w = 0;
    for (int k = 7; k >= 0; --k) w = (w << 8) | static_cast<unsigned char>(s[i + k]);
    h = (h ^ w) * 0xff51afd7ed558ccdull;
    h ^= h >> 32;
  }
  std::uint64_t tail = 0;
  for (std::size_t k = s.size(); k-- > i;) tail = (tail << 8) | static_cast<unsigned char>(s[k]);
  h = (h ^ tail) * 0xc4ceb9fe1a85ec53ull;
  return h ^ (h >> 29);
}

class NameTable {
 public:
  static constexpr std::uint32_t kAbsent = 0xffffffffu;

  // Index of `name`, or kAbsent. `key_of(i)` must return the name stored for index i.
  template <typename KeyOf>
  std::uint32_t find(std::string_view name, std::uint64_t hash, const KeyOf& key_of) const {
    if (slots_.empty()) return kAbsent;
    const auto tag = static_cast<std::uint32_t>(hash >> 32);
    for (std::size_t i = hash & mask_;; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.index == kAbsent) return kAbsent;
      if (s.tag == tag && key_of(s.index) == name) return s.index;
    }
  }

  // Adds `index` under the name whose hash is `hash`; the caller has checked that the name is
  // absent. `key_of` is as for find().
  template <typename KeyOf>
  void insert(std::uint64_t hash, std::uint32_t index, const KeyOf& key_of) {
    if ((count_ + 1) * 2 > slots_.size()) grow(key_of);
    place(hash, index);
    ++count_;
  }

  std::size_t size() const { return count_; }
  std::size_t memory_bytes() const { return slots_.capacity() * sizeof(Slot); }

 private:
  struct Slot {
    std::uint32_t tag = 0;
    std::uint32_t index = kAbsent;
  };

  void place(std::uint64_t hash, std::uint32_t index) {
    for (std::size_t i = hash & mask_;; i = (i + 1) & mask_)
      if (slots_[i].index == kAbsent) {
        slots_[i] = {static_cast<std::uint32_t>(hash >> 32), index};
        return;
      }
  }

  template <typename KeyOf>
  void grow(const KeyOf& key_of) {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(old.empty() ? 64 : old.size() * 2, Slot{});
    mask_ = slots_.size() - 1;
    for (const Slot& s : old)
      if (s.index != kAbsent) place(hash_name(key_of(s.index)), s.index);
  }

  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  std::size_t count_ = 0;
};

}  // namespace mgf::model
