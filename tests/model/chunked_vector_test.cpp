// The chunked store behind Model::references: a vector's contract (order, indexing, iteration,
// copies) without a vector's growth (no copies, no more than one chunk unused, stable
// addresses), and chunks of the default size that are whole huge pages.
#include "grammar/model/chunked_vector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <vector>

namespace mgf::model {
namespace {

using Small = ChunkedVector<std::uint32_t, 64>;  // 16 per chunk, so boundaries are easy to reach

TEST(ChunkedVector, StartsEmpty) {
  const Small v;
  EXPECT_TRUE(v.empty());
  EXPECT_EQ(v.size(), 0u);
  EXPECT_EQ(v.begin(), v.end());
  EXPECT_EQ(v.memory_bytes(), 0u);
}

TEST(ChunkedVector, KeepsOrderAcrossChunkBoundaries) {
  for (std::uint32_t n : {1u, 15u, 16u, 17u, 32u, 33u, 100u}) {
    Small v;
    for (std::uint32_t i = 0; i < n; ++i) v.push_back(i * 3);
    ASSERT_EQ(v.size(), n);
    for (std::uint32_t i = 0; i < n; ++i) ASSERT_EQ(v[i], i * 3) << "n " << n << " i " << i;
    EXPECT_EQ(v.back(), (n - 1) * 3);
    std::vector<std::uint32_t> seen(v.begin(), v.end());
    std::vector<std::uint32_t> expected(n);
    for (std::uint32_t i = 0; i < n; ++i) expected[i] = i * 3;
    EXPECT_EQ(seen, expected) << "n " << n;
    EXPECT_EQ(static_cast<std::size_t>(v.end() - v.begin()), n);
  }
}

TEST(ChunkedVector, IteratorsAreRandomAccess) {
  Small v;
  for (std::uint32_t i = 0; i < 40; ++i) v.push_back(i);
  auto it = v.begin() + 20;
  EXPECT_EQ(*it, 20u);
  EXPECT_EQ(it[5], 25u);
  EXPECT_EQ(*(it - 17), 3u);
  EXPECT_LT(v.begin(), it);
  // Standard algorithms that need random access work (a binary search over sorted elements).
  EXPECT_EQ(*std::lower_bound(v.begin(), v.end(), 33u), 33u);
  EXPECT_EQ(std::accumulate(v.begin(), v.end(), 0u), 39u * 40u / 2u);
}

TEST(ChunkedVector, NothingMovesOnceTheFirstChunkIsFull) {
  Small v;
  for (std::uint32_t i = 0; i < 16; ++i) v.push_back(i);
  const std::uint32_t* first = &v[0];
  v.push_back(16);
  const std::uint32_t* second = &v[16];
  for (std::uint32_t i = 17; i < 1000; ++i) v.push_back(i);
  EXPECT_EQ(first, &v[0]);
  EXPECT_EQ(second, &v[16]);
  EXPECT_EQ(*second, 16u);
}

TEST(ChunkedVector, HoldsAtMostOneChunkUnused) {
  Small v;
  for (std::uint32_t i = 0; i < 16 * 10 + 1; ++i) v.push_back(i);
  const std::size_t used = v.size() * sizeof(std::uint32_t);
  const std::size_t chunk = Small::kChunk * sizeof(std::uint32_t);
  EXPECT_GE(v.memory_bytes(), used);
  // Elements, one chunk's slack, and the small tables of chunks.
  EXPECT_LE(v.memory_bytes(), used + chunk + 16 * (sizeof(HugeBlock) + sizeof(void*)));
}

TEST(ChunkedVector, ClearEmptiesIt) {
  Small v;
  for (std::uint32_t i = 0; i < 50; ++i) v.push_back(i);
  v.clear();
  EXPECT_TRUE(v.empty());
  v.push_back(9);
  EXPECT_EQ(v[0], 9u);
  EXPECT_EQ(v.size(), 1u);
}

TEST(ChunkedVector, CopiesAreDeepAndMovesKeepTheElements) {
  Small v;
  for (std::uint32_t i = 0; i < 40; ++i) v.push_back(i);
  Small copy = v;
  v.push_back(40);
  EXPECT_EQ(copy.size(), 40u);
  EXPECT_EQ(copy[39], 39u);
  const std::uint32_t* at = &v[20];
  Small moved = std::move(v);
  EXPECT_EQ(&moved[20], at);
  EXPECT_EQ(moved.size(), 41u);
  EXPECT_EQ(moved.back(), 40u);
  // The source of a move is empty, and usable again.
  EXPECT_TRUE(v.empty());  // NOLINT(bugprone-use-after-move): the state after a move is the point
  EXPECT_EQ(v.begin(), v.end());
  v.push_back(7);
  EXPECT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0], 7u);
  Small assigned;
  assigned.push_back(1);
  assigned = std::move(moved);
  EXPECT_EQ(assigned.size(), 41u);
  EXPECT_EQ(&assigned[20], at);
  EXPECT_TRUE(moved.empty());  // NOLINT(bugprone-use-after-move)
  moved = std::move(assigned);
  copy = moved;
  EXPECT_EQ(copy.size(), 41u);
  EXPECT_EQ(std::vector<std::uint32_t>(copy.begin(), copy.end()),
            std::vector<std::uint32_t>(moved.begin(), moved.end()));
}

// next_chunk() makes the chunk the sequence moves into next, ahead of time, so that it can be
// faulted in early: the next element past the chunk boundary lands at exactly that address,
// the spare counts in memory_bytes() and travels with a move, and clear() drops it.
TEST(ChunkedVector, TheNextChunkCanBeMadeAheadAndIsTheOneUsed) {
  Small v;
  for (std::uint32_t i = 0; i < Small::kChunk - 1; ++i) v.push_back(i);
  EXPECT_EQ(v.next_chunk(), nullptr);  // still in the first chunk, which grows as a vector
  for (std::uint32_t i = Small::kChunk - 1; i < Small::kChunk + 3; ++i) v.push_back(i);
  const std::size_t without = v.memory_bytes();
  const void* next = v.next_chunk();
  ASSERT_NE(next, nullptr);
  EXPECT_EQ(v.next_chunk(), next);  // made once
  EXPECT_EQ(v.memory_bytes(), without + 64);
  Small moved = std::move(v);
  EXPECT_EQ(moved.memory_bytes(), without + 64);
  EXPECT_EQ(moved.next_chunk(), next);
  while (moved.size() < 2 * Small::kChunk + 1)
    moved.push_back(static_cast<std::uint32_t>(moved.size()));
  EXPECT_EQ(static_cast<const void*>(&moved[2 * Small::kChunk]), next);
  for (std::uint32_t i = 0; i < moved.size(); ++i) ASSERT_EQ(moved[i], i);
  const void* after = moved.next_chunk();
  EXPECT_NE(after, next);
  const std::size_t with_spare = moved.memory_bytes();
  moved.release_spare();
  EXPECT_EQ(moved.memory_bytes(), with_spare - 64);
  EXPECT_NE(moved.next_chunk(), nullptr);  // made again on demand
  // 33 elements: two chunks after the first and the spare, which clear() lets go (the first
  // chunk's vector keeps its capacity, as a vector's clear() does).
  const std::size_t before_clear = moved.memory_bytes();
  moved.clear();
  EXPECT_EQ(moved.memory_bytes(), before_clear - 3 * 64);
  EXPECT_EQ(moved.next_chunk(), nullptr);
}

// A record the size of Model::references' (20 bytes), so that a chunk does not divide evenly
// into a power of two of them.
struct Record {
  std::uint32_t a, b, c, d, e;
};

// The default chunk is one huge page: the chunks after the first each start on a 2 MiB boundary
// (where the kernel can back them with one huge page) and hold as many elements as fit.
TEST(ChunkedVector, LaterChunksAreWholeAlignedHugePages) {
  using Big = ChunkedVector<Record>;
  static_assert(Big::kChunk == kHugePageBytes / sizeof(Record));
  Big v;
  const std::size_t n = Big::kChunk * 2 + 7;
  for (std::uint32_t i = 0; i < n; ++i) v.push_back({i, i + 1, i + 2, i + 3, i + 4});
  ASSERT_EQ(v.size(), n);
  for (std::uint32_t i = 0; i < n; ++i) ASSERT_EQ(v[i].e, i + 4) << i;
#if defined(__linux__)
  for (const std::size_t start : {Big::kChunk, 2 * Big::kChunk})
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(&v[start]) % kHugePageBytes, 0u) << start;
#endif
  EXPECT_LE(v.memory_bytes(), (n + 2 * Big::kChunk) * sizeof(Record) + 4096);
}

}  // namespace
}  // namespace mgf::model
