// The chunked store behind Model::references: a vector's contract (order, indexing, iteration)
// without a vector's growth (no copies, no more than one chunk unused, stable addresses).
#include "grammar/model/chunked_vector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace mgf::model {
namespace {

using Small = ChunkedVector<std::uint32_t, 4>;  // 16 per chunk, so boundaries are easy to reach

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
  // Elements, one chunk's slack, and the small table of chunks.
  EXPECT_LE(v.memory_bytes(), used + chunk + 16 * sizeof(std::vector<std::uint32_t>));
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

}  // namespace
}  // namespace mgf::model
