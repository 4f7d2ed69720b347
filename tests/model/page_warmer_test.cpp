// The page warmer (grammar/model/page_warmer.hpp): it populates exactly the pages ahead of the
// writer that its lead asks for (rounded up to the huge page, never past the track), follows a
// track that moves, skips a range the kernel refuses, never changes what memory holds, gives
// back what the writer did not reach, and stops when told. Residency is read with mincore(), on
// fresh anonymous mappings advised against huge pages (MADV_NOHUGEPAGE, so that neither a fault
// nor khugepaged makes a huge page of them), so it is exact to the 4 KiB page. And a large
// file's model is the same whether or not it is warmed.
#include "grammar/model/page_warmer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "grammar/model/file_source.hpp"
#include "grammar/model/huge_pages.hpp"
#include "grammar/model/model.hpp"

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace mgf::model {
namespace {

#if defined(__linux__)
constexpr std::size_t kMiB = std::size_t{1} << 20;
constexpr std::size_t kHuge = kHugePageBytes;

// A fresh anonymous mapping of `bytes`, aligned to a huge page, advised against huge pages so
// that what is resident is exactly what was populated.
class Region {
 public:
  explicit Region(std::size_t bytes) : bytes_(bytes) {
    span_ = bytes + kHuge;
    raw_ = mmap(nullptr, span_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw_ == MAP_FAILED) raw_ = nullptr;
    const auto base = reinterpret_cast<std::uintptr_t>(raw_);
    data_ = reinterpret_cast<char*>(huge_page_ceil(base));
    if (raw_) madvise(raw_, span_, MADV_NOHUGEPAGE);
  }
  ~Region() {
    if (raw_) munmap(raw_, span_);
  }
  char* data() const { return data_; }
  bool ok() const { return raw_ != nullptr; }
  // Resident bytes in [from, to), page by page.
  std::size_t resident(std::size_t from, std::size_t to) const {
    const auto page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    std::vector<unsigned char> v((to - from + page - 1) / page);
    if (mincore(data_ + from, to - from, v.data()) != 0) return SIZE_MAX;
    std::size_t n = 0;
    for (unsigned char c : v) n += (c & 1) ? page : 0;
    return n;
  }

 private:
  std::size_t bytes_;
  std::size_t span_ = 0;
  void* raw_ = nullptr;
  char* data_ = nullptr;
};

// Waits (up to ten seconds) until the warmer has populated at least `bytes`.
bool wait_for(const PageWarmer& w, std::size_t bytes) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (w.populated_bytes() < bytes) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

#define SKIP_UNLESS_SUPPORTED()                                                   \
  if (!PageWarmer::supported())                                                   \
  GTEST_SKIP() << "this machine cannot warm pages (one core, or a kernel before " \
                  "5.14): the warmer is inactive there"

TEST(PageWarmer, PopulatesTheLeadRoundedToTheHugePageAndNoFurther) {
  SKIP_UNLESS_SUPPORTED();
  Region r(16 * kMiB);
  ASSERT_TRUE(r.ok());
  PageWarmer w(1, kMiB);
  ASSERT_TRUE(w.active());
  // Nothing used yet: the lead (1 MiB) ends inside the first huge page, so exactly that one.
  w.advance(0, r.data(), 16 * kMiB, 0);
  ASSERT_TRUE(wait_for(w, kHuge));
  EXPECT_EQ(r.resident(0, kHuge), kHuge);
  EXPECT_EQ(r.resident(kHuge, 16 * kMiB), 0u);
  // 1.5 MiB used: the lead reaches into the second huge page, which is populated whole.
  w.advance(0, r.data(), 16 * kMiB, kMiB + kMiB / 2);
  ASSERT_TRUE(wait_for(w, 2 * kHuge));
  EXPECT_EQ(r.resident(0, 2 * kHuge), 2 * kHuge);
  EXPECT_EQ(r.resident(2 * kHuge, 16 * kMiB), 0u);
  w.stop();
  EXPECT_EQ(w.populated_bytes(), 2 * kHuge);
}

TEST(PageWarmer, NeverGoesPastTheTrack) {
  SKIP_UNLESS_SUPPORTED();
  Region r(8 * kMiB);
  ASSERT_TRUE(r.ok());
  PageWarmer w(1, 4 * kMiB);
  // A track of 3 MiB: the lead would reach 4 MiB, the huge page boundary; the track ends first.
  w.advance(0, r.data(), 3 * kMiB, 0);
  ASSERT_TRUE(wait_for(w, 3 * kMiB));
  w.stop();
  EXPECT_EQ(r.resident(0, 3 * kMiB), 3 * kMiB);
  EXPECT_EQ(r.resident(3 * kMiB, 8 * kMiB), 0u);
  EXPECT_EQ(w.populated_bytes(), 3 * kMiB);
}

TEST(PageWarmer, SmallStepsAreReportedOnlyEveryHalfLead) {
  SKIP_UNLESS_SUPPORTED();
  Region r(16 * kMiB);
  ASSERT_TRUE(r.ok());
  PageWarmer w(1, 4 * kMiB);
  w.advance(0, r.data(), 16 * kMiB, 0);
  ASSERT_TRUE(wait_for(w, 4 * kMiB));
  // Less than half the lead further on: not reported, nothing more is populated.
  w.advance(0, r.data(), 16 * kMiB, 2 * kMiB - 4096);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(w.populated_bytes(), 4 * kMiB);
  // Half the lead on: reported, and the lead reaches 6 MiB.
  w.advance(0, r.data(), 16 * kMiB, 2 * kMiB);
  ASSERT_TRUE(wait_for(w, 6 * kMiB));
  w.stop();
  EXPECT_EQ(r.resident(0, 16 * kMiB), 6 * kMiB);
}

TEST(PageWarmer, NeverChangesWhatMemoryHolds) {
  SKIP_UNLESS_SUPPORTED();
  Region r(8 * kMiB);
  ASSERT_TRUE(r.ok());
  // The writer has filled the first 3 MiB; the warmer is then asked for all 8 from the start.
  for (std::size_t i = 0; i < 3 * kMiB; ++i) r.data()[i] = static_cast<char>(i * 7 + 1);
  PageWarmer w(1, 8 * kMiB);
  w.advance(0, r.data(), 8 * kMiB, 0);
  ASSERT_TRUE(wait_for(w, 8 * kMiB));
  w.stop();
  EXPECT_EQ(r.resident(0, 8 * kMiB), 8 * kMiB);
  for (std::size_t i = 0; i < 3 * kMiB; ++i)
    ASSERT_EQ(r.data()[i], static_cast<char>(i * 7 + 1)) << "byte " << i;
  for (std::size_t i = 3 * kMiB; i < 8 * kMiB; ++i) ASSERT_EQ(r.data()[i], 0) << "byte " << i;
}

TEST(PageWarmer, FollowsATrackThatMovesAndKeepsTracksApart) {
  SKIP_UNLESS_SUPPORTED();
  Region a(8 * kMiB), b(8 * kMiB), c(8 * kMiB);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  PageWarmer w(2, kMiB);
  w.advance(0, a.data(), 8 * kMiB, 0);
  // The other track, 3 MiB used: from there to the huge page boundary at 4 MiB.
  w.advance(1, c.data(), 8 * kMiB, 3 * kMiB);
  ASSERT_TRUE(wait_for(w, 3 * kMiB));
  // Track 0 moves to b (its writer's buffer was reallocated) with 2 MiB already used there.
  w.advance(0, b.data(), 8 * kMiB, 2 * kMiB);
  ASSERT_TRUE(wait_for(w, 5 * kMiB));
  w.stop();
  EXPECT_EQ(w.populated_bytes(), 5 * kMiB);
  EXPECT_EQ(a.resident(0, 8 * kMiB), kHuge);
  EXPECT_EQ(b.resident(0, 2 * kMiB), 0u);  // what the writer used is its own business
  EXPECT_EQ(b.resident(2 * kMiB, 4 * kMiB), kHuge);
  EXPECT_EQ(b.resident(4 * kMiB, 8 * kMiB), 0u);
  EXPECT_EQ(c.resident(0, 3 * kMiB), 0u);
  EXPECT_EQ(c.resident(3 * kMiB, 4 * kMiB), kMiB);
  EXPECT_EQ(c.resident(4 * kMiB, 8 * kMiB), 0u);
}

TEST(PageWarmer, StopsSoonWithWorkLeftAndIsInactiveAfterwards) {
  SKIP_UNLESS_SUPPORTED();
  Region r(256 * kMiB);
  ASSERT_TRUE(r.ok());
  PageWarmer w(1, 256 * kMiB);
  w.advance(0, r.data(), 256 * kMiB, 0);
  const std::size_t before = w.populated_bytes();
  w.stop();  // returns after at most the huge page in progress (a hang fails by timeout)
  EXPECT_FALSE(w.active());
  const std::size_t at_stop = w.populated_bytes();
  // The huge page in progress, and at most one begun before the flag was seen.
  EXPECT_LE(at_stop, before + 2 * kHuge);
  w.advance(0, r.data(), 256 * kMiB, 0);  // ignored once stopped
  w.stop();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(w.populated_bytes(), at_stop);
  EXPECT_EQ(r.resident(0, 256 * kMiB), at_stop);
}

// stop() at any moment of the thread's pass (right after a report, while it populates, or
// while it waits) returns: a stop that the thread could miss would hang a round here, which the
// test's timeout fails. (The narrowest window, a stop between the thread's look at the flag and
// its wait, is closed by the order of those two steps; see run().)
TEST(PageWarmer, StoppingAtAnyMomentReturns) {
  SKIP_UNLESS_SUPPORTED();
  Region r(4 * kMiB);
  ASSERT_TRUE(r.ok());
  for (int round = 0; round < 300; ++round) {
    PageWarmer w(1, 64 * 1024);
    w.advance(0, r.data(), 4 * kMiB, 0);
    if (round % 3 == 0) std::this_thread::yield();
    w.advance(0, r.data(), 4 * kMiB, static_cast<std::size_t>(round % 4) * kMiB);
    w.stop();
  }
  SUCCEED();
}

// A range the kernel will not populate (here, memory that cannot be written) is skipped, not
// counted, and does not stop the warming of the other tracks.
TEST(PageWarmer, ARefusedRangeIsSkippedAndTheOthersAreStillWarmed) {
  SKIP_UNLESS_SUPPORTED();
  Region locked(4 * kMiB), open(4 * kMiB);
  ASSERT_TRUE(locked.ok() && open.ok());
  ASSERT_EQ(mprotect(locked.data(), 4 * kMiB, PROT_NONE), 0);
  PageWarmer w(2, 4 * kMiB);
  w.advance(0, locked.data(), 4 * kMiB, 0);
  w.advance(1, open.data(), 4 * kMiB, 0);
  ASSERT_TRUE(wait_for(w, 4 * kMiB));
  w.stop();
  EXPECT_EQ(w.populated_bytes(), 4 * kMiB);
  EXPECT_EQ(open.resident(0, 4 * kMiB), 4 * kMiB);
  EXPECT_EQ(locked.resident(0, 4 * kMiB), 0u);
}

// trim() gives back the whole huge pages past the one holding the writer's last byte; the rest
// of what the writer used is left alone.
TEST(PageWarmer, TrimGivesBackWhatTheWriterDidNotReach) {
  SKIP_UNLESS_SUPPORTED();
  Region r(16 * kMiB);
  ASSERT_TRUE(r.ok());
  PageWarmer w(1, 8 * kMiB);
  std::memset(r.data(), 5, kMiB);
  w.advance(0, r.data(), 16 * kMiB, kMiB);
  ASSERT_TRUE(wait_for(w, 9 * kMiB));  // [1 MiB, 10 MiB): the lead, to the huge page boundary
  w.stop();
  EXPECT_EQ(r.resident(0, 16 * kMiB), 10 * kMiB);
  // The writer went on to 3 MiB and a few bytes, then stopped: the page holding its last byte
  // stays, everything after it goes.
  w.trim(0, r.data(), 16 * kMiB, 3 * kMiB + 100);
  EXPECT_EQ(r.resident(0, 3 * kMiB + 4096), 3 * kMiB + 4096);
  EXPECT_EQ(r.resident(3 * kMiB + 4096, 16 * kMiB), 0u);
  for (std::size_t i = 0; i < kMiB; ++i) ASSERT_EQ(r.data()[i], 5) << "byte " << i;
  // Another buffer than the track's is left alone.
  Region other(4 * kMiB);
  std::memset(other.data(), 1, 4 * kMiB);
  w.trim(0, other.data(), 4 * kMiB, 0);
  EXPECT_EQ(other.resident(0, 4 * kMiB), 4 * kMiB);
}

TEST(PageWarmer, AnIndexOutOfRangeIsIgnored) {
  SKIP_UNLESS_SUPPORTED();
  Region r(4 * kMiB);
  ASSERT_TRUE(r.ok());
  PageWarmer w(1, kMiB);
  w.advance(1, r.data(), 4 * kMiB, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  w.stop();
  EXPECT_EQ(w.populated_bytes(), 0u);
  EXPECT_EQ(r.resident(0, 4 * kMiB), 0u);
}
#endif

// A mesh of about `bytes`, with an undefined vertex and a degenerate face now and then, so that
// the model has findings to compare.
std::string mesh_text(std::size_t bytes) {
  std::string t = "o mesh\n";
  for (std::size_t i = 0; t.size() < bytes; ++i) {
    t += "v v" + std::to_string(i) + " =\n\tp " + std::to_string(i % 97) + " " +
         std::to_string(i % 89) + " " + std::to_string(i % 83) + "\n";
    if (i >= 2 && i % 3 == 2)
      t += "f v" + std::to_string(i - 2) + " v" + std::to_string(i - 1) + " v" + std::to_string(i) +
           "\n";
    if (i % 50000 == 7) t += "f v" + std::to_string(i) + " w" + std::to_string(i) + " v1\n";
    if (i % 70000 == 9) t += "f v" + std::to_string(i) + " v" + std::to_string(i) + " v3\n";
  }
  return t + "o\n";
}

TEST(PageWarmer, ALargeFilesModelIsTheSameWarmedOrNot) {
  const std::string text = mesh_text(12u << 20);  // past the fold's 8 MiB threshold
  MemoryFileSource files;
  Options warm, cold;
  warm.warm_pages = true;
  Model a = analyze("mesh.mgf", text, files, warm);
  const Model b = analyze("mesh.mgf", text, files, cold);
  if (PageWarmer::supported()) {
    // The thread must have been scheduled during the fold (~0.1 s): on a machine busy enough
    // to prevent that three times running, the comparison below still holds.
    for (int again = 0; again < 2 && a.warmed_bytes == 0; ++again)
      a = analyze("mesh.mgf", text, files, warm);
    EXPECT_GT(a.warmed_bytes, 0u);
  } else {
    EXPECT_EQ(a.warmed_bytes, 0u);
  }
  EXPECT_EQ(b.warmed_bytes, 0u);
#if defined(__linux__)
  // The fold's arrays were trimmed: nothing is resident past their last element's page (the
  // vertex versions here; a mismatch between what is reported and what is trimmed shows).
  if (a.warmed_bytes > 0) {
    const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
    const auto begin = reinterpret_cast<std::uintptr_t>(a.versions.data());
    const std::uintptr_t from =
        (begin + a.versions.size() * sizeof(Version) + page - 1) & ~(page - 1);
    const std::uintptr_t to = (begin + a.versions.capacity() * sizeof(Version)) & ~(page - 1);
    ASSERT_GT(to, from + 4 * kHuge);
    std::vector<unsigned char> v((to - from) / page);
    ASSERT_EQ(mincore(reinterpret_cast<void*>(from), to - from, v.data()), 0);
    EXPECT_EQ(std::count_if(v.begin(), v.end(), [](unsigned char c) { return c & 1; }), 0);
  }
#endif
  ASSERT_EQ(a.diagnostics.size(), b.diagnostics.size());
  EXPECT_GT(a.diagnostics[0].size(), 2u);
  EXPECT_EQ(a.diagnostics, b.diagnostics);
  EXPECT_EQ(a.versions.size(), b.versions.size());
  EXPECT_EQ(a.symbols.size(), b.symbols.size());
  EXPECT_EQ(a.references.size(), b.references.size());
  EXPECT_EQ(a.stats.logical_lines, b.stats.logical_lines);
  EXPECT_EQ(a.stats.numbers_parsed, b.stats.numbers_parsed);
  for (std::size_t i = 0; i < a.vertices.size(); i += 4099)
    ASSERT_EQ(a.vertices[i].point.offset, b.vertices[i].point.offset) << "vertex " << i;
  // A small file is never warmed.
  const Model small = analyze("small.mgf", mesh_text(1u << 20), files, warm);
  EXPECT_EQ(small.warmed_bytes, 0u);
}

}  // namespace
}  // namespace mgf::model
