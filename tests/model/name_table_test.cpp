// The hash table behind the model's three name spaces: every name found again after any growth
// or reservation, absent names never found, colliding slots probed past, and a reservation that
// keeps the table from growing while it fills.
#include "grammar/model/name_table.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace mgf::model {
namespace {

struct Names {
  std::vector<std::string> keys;
  NameTable table;

  // Adds `name` (absent so far) under the next index, with `hash` or its real hash.
  void add(const std::string& name, std::uint64_t hash) {
    table.insert(hash, static_cast<std::uint32_t>(keys.size()));
    keys.push_back(name);
  }
  std::uint32_t find(const std::string& name, std::uint64_t hash) const {
    return table.find(name, hash, [&](std::uint32_t i) -> std::string_view { return keys[i]; });
  }
};

// Every length from empty to past the word-sized compares, equal and differing at each byte,
// and names of other lengths that share a prefix.
TEST(NameTable, NamesEqualComparesEveryByte) {
  for (std::size_t n = 0; n <= 40; ++n) {
    const std::string a(n, 'v');
    std::string b = a;
    EXPECT_TRUE(names_equal(a, b)) << n;
    for (std::size_t i = 0; i < n; ++i) {
      b[i] = 'w';
      EXPECT_FALSE(names_equal(a, b)) << n << " at " << i;
      EXPECT_FALSE(names_equal(b, a)) << n << " at " << i;
      b[i] = 'v';
    }
    EXPECT_FALSE(names_equal(a, a + "v")) << n;
    EXPECT_FALSE(names_equal(a + "v", a)) << n;
  }
  // Views into a longer buffer: the bytes after each name do not count.
  const std::string text = "v12345678x v12345678y";
  EXPECT_TRUE(
      names_equal(std::string_view(text).substr(0, 9), std::string_view(text).substr(11, 9)));
}

TEST(NameTable, FindsEveryNameAfterGrowing) {
  for (const std::size_t n : {0u, 1u, 31u, 32u, 33u, 1000u, 70000u}) {
    Names t;
    for (std::size_t i = 0; i < n; ++i) {
      const std::string name = "v" + std::to_string(i);
      ASSERT_EQ(t.find(name, hash_name(name)), NameTable::kAbsent) << name;
      t.add(name, hash_name(name));
    }
    EXPECT_EQ(t.table.size(), n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::string name = "v" + std::to_string(i);
      ASSERT_EQ(t.find(name, hash_name(name)), i) << name;
    }
    EXPECT_EQ(t.find("v" + std::to_string(n), hash_name("v" + std::to_string(n))),
              NameTable::kAbsent);
    EXPECT_EQ(t.find("", hash_name("")), NameTable::kAbsent);
  }
}

// Names whose hashes share a tag, or only the slot (the tag's top bits), are told apart by
// their keys, through growths that move them.
TEST(NameTable, CollidingHashesAreProbedPast) {
  Names t;
  const std::uint64_t same_tag = 0xabcd1234'00000000ull;
  for (int i = 0; i < 200; ++i)
    t.add("same" + std::to_string(i), same_tag | static_cast<std::uint64_t>(i));
  for (int i = 0; i < 200; ++i)
    t.add("slot" + std::to_string(i),
          0xabcd0000'00000000ull + (static_cast<std::uint64_t>(i) << 32));
  for (int i = 0; i < 200; ++i) {
    EXPECT_EQ(t.find("same" + std::to_string(i), same_tag | static_cast<std::uint64_t>(i)),
              static_cast<std::uint32_t>(i));
    EXPECT_EQ(t.find("slot" + std::to_string(i),
                     0xabcd0000'00000000ull + (static_cast<std::uint64_t>(i) << 32)),
              static_cast<std::uint32_t>(200 + i));
  }
  EXPECT_EQ(t.find("same200", same_tag), NameTable::kAbsent);
}

TEST(NameTable, AReservationIsFilledWithoutGrowing) {
  for (const std::size_t n : {1u, 32u, 33u, 5000u}) {
    Names t;
    t.table.reserve(n);
    const std::size_t reserved = t.table.memory_bytes();
    EXPECT_GE(reserved, 2 * n * 8) << "load at most one half";
    for (std::size_t i = 0; i < n; ++i)
      t.add("n" + std::to_string(i), hash_name("n" + std::to_string(i)));
    EXPECT_EQ(t.table.memory_bytes(), reserved) << n;
    // The table holds up to one name per two slots: filled to that, it has not grown yet.
    const std::size_t capacity = reserved / 8 / 2;
    for (std::size_t i = n; i < capacity; ++i) {
      EXPECT_FALSE(t.table.full()) << i;
      t.add("n" + std::to_string(i), hash_name("n" + std::to_string(i)));
    }
    EXPECT_TRUE(t.table.full());
    EXPECT_EQ(t.table.memory_bytes(), reserved) << n;
    t.add("one more", hash_name("one more"));
    EXPECT_GT(t.table.memory_bytes(), reserved) << "more names than reserved still grow it";
    for (std::size_t i = 0; i < n; ++i)
      ASSERT_EQ(t.find("n" + std::to_string(i), hash_name("n" + std::to_string(i))), i);
    // A smaller reservation never shrinks it, and a larger one keeps what it holds.
    const std::size_t now = t.table.memory_bytes();
    t.table.reserve(1);
    EXPECT_EQ(t.table.memory_bytes(), now);
    t.table.reserve(4 * n + 100);
    EXPECT_GT(t.table.memory_bytes(), now);
    for (std::size_t i = 0; i < n; ++i)
      ASSERT_EQ(t.find("n" + std::to_string(i), hash_name("n" + std::to_string(i))), i);
    EXPECT_EQ(t.find("one more", hash_name("one more")), capacity);
  }
}

}  // namespace
}  // namespace mgf::model
