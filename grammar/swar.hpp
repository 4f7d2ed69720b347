// Eight bytes at a time ("SIMD within a register"): the byte searches of the hot loops (the
// scanner's word ends, a JSON message's string literals, a document's line feeds) load a
// 64-bit word, mark the bytes they stop at in bit 7 of each byte, and jump to the first mark,
// instead of testing byte by byte. Portable C++; the word loop runs on little-endian machines,
// where the lowest marked byte comes first, and the byte-wise tail does the rest elsewhere.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace mgf::swar {

inline constexpr std::uint64_t kOnes = 0x0101010101010101ull;
inline constexpr std::uint64_t kHigh = 0x8080808080808080ull;

// Bytes of `x` below `limit` (at most 0x80; bytes of 0x80 and above are not marked). Only the
// lowest mark is exact (a borrow may mark bytes above it), which is all a search needs.
constexpr std::uint64_t below(std::uint64_t x, unsigned char limit) {
  return (x - kOnes * limit) & ~x & kHigh;
}

// Bytes of `x` equal to `c`; only the lowest mark is exact, as for below().
constexpr std::uint64_t equal(std::uint64_t x, unsigned char c) {
  return below(x ^ (kOnes * c), 1);
}

// Bytes of `x` equal to `c`, every mark exact: (b & 0x7F) + 0x7F carries into bit 7 for every
// nonzero b, and never into the next byte.
constexpr std::uint64_t equal_exact(std::uint64_t x, unsigned char c) {
  const std::uint64_t y = x ^ (kOnes * c);
  return ~(((y & ~kHigh) + ~kHigh) | y) & kHigh;
}

inline std::uint64_t load(const unsigned char* p) {
  std::uint64_t x;
  std::memcpy(&x, p, 8);
  return x;
}

// Offset of the first byte of p[0..n) that stops the search, or n: `marks(word)` marks them in
// whole words (its lowest mark must be exact), `stops(byte)` tells them one at a time for the
// last bytes. The two must agree.
template <typename Marks, typename Stops>
std::size_t find_first(const unsigned char* p, std::size_t n, Marks marks, Stops stops) {
  std::size_t i = 0;
  if constexpr (std::endian::native == std::endian::little) {
    for (; i + 8 <= n; i += 8)
      if (const std::uint64_t m = marks(load(p + i))) return i + (std::countr_zero(m) >> 3);
  }
  while (i < n && !stops(p[i])) ++i;
  return i;
}

}  // namespace mgf::swar
