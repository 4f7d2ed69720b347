// FaceCheckThread on its own: faces handed over in batches are checked in order, findings come
// back numbered by face, each rule keeps its first findings in full and only counts the rest,
// and the thread can be dropped at any moment. (That a whole analysis finds the same with the
// thread as without is numerics_model_test's FaceThread tests.)
#include "grammar/model/face_check_thread.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace mgf::model {
namespace {

// Four positions and a face line using them; the thread reads the face's words from the text.
struct Quad {
  std::string text;
  std::vector<PointRef> points;
  std::uint32_t face_begin = 0, face_line = 0;
};

Quad quad(double lift) {
  Quad q;
  const std::vector<std::string> p = {"p 0 0 0", "p 1 0 0", "p 1 1 " + std::to_string(lift),
                                      "p 0 1 0"};
  for (std::size_t i = 0; i < p.size(); ++i) {
    q.points.push_back(
        {TextRef{0, static_cast<std::uint32_t>(q.text.size())}, static_cast<std::uint32_t>(i)});
    q.text += p[i] + "\n";
  }
  q.face_begin = static_cast<std::uint32_t>(q.text.size());
  q.face_line = 4;
  q.text += "\tf a b c d\n";
  return q;
}

TEST(FaceCheckThread, NumbersFindingsByFaceAndKeepsTheFirstOfEachRule) {
  const Quad bent = quad(0.5), flat = quad(0);
  FaceCheckThread thread({bent.text, flat.text}, 0, 2, false, false);
  std::vector<PointRef> flat_points = flat.points;
  for (PointRef& p : flat_points) p.point.file = 1;
  const std::uint32_t one[] = {4};
  for (int i = 0; i < 10; ++i) {
    thread.add(bent.face_begin, bent.face_line, false, false, nullptr, one, bent.points);
    thread.add(flat.face_begin, flat.face_line, false, false, nullptr, one, flat_points);
  }
  EXPECT_EQ(thread.faces(), 20u);
  const FaceCheckThread::Result r = thread.finish();
  // Bent faces are 0, 2, 4, ...: the first two in full, the third without its message (it may be
  // where an inline run puts the summary), the other seven counted.
  const std::vector<CappedFindings::Finding>& kept = r.findings.findings;
  ASSERT_EQ(kept.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(kept[i].face, 2 * i);
    EXPECT_EQ(kept[i].rule, RuleId::NonPlanarFace);
    EXPECT_EQ(kept[i].range.start.offset, bent.face_begin + 1);  // the `f`, after the TAB
    EXPECT_EQ(kept[i].range.start.line, 4u);
    EXPECT_EQ(kept[i].range.start.column, 1u);
    EXPECT_EQ(kept[i].message.empty(), i == 2) << kept[i].message;
  }
  const auto rule = static_cast<std::size_t>(RuleId::NonPlanarFace);
  ASSERT_GT(r.findings.more.size(), rule);
  EXPECT_EQ(r.findings.more[rule], 7u);
  EXPECT_EQ(r.work.face_analyses + r.work.faces_cleared, 20u);  // the thread's own counters
  EXPECT_EQ(r.numbers_parsed, 2u * 4 * 3);  // each position parsed once (cached after)
}

TEST(FaceCheckThread, WithoutACapEveryFindingIsKeptInFull) {
  const Quad bent = quad(0.5);
  FaceCheckThread thread({bent.text}, 0, 0, false, true);
  const std::uint32_t one[] = {4};
  for (int i = 0; i < 5; ++i)
    thread.add(bent.face_begin, bent.face_line, false, false, nullptr, one, bent.points);
  const FaceCheckThread::Result r = thread.finish();
  ASSERT_EQ(r.findings.findings.size(), 5u);
  for (const auto& f : r.findings.findings) EXPECT_FALSE(f.message.empty());
  EXPECT_EQ(r.work.face_analyses, 5u);  // eager: no filter
}

TEST(FaceCheckThread, CanBeDroppedWithFacesQueued) {
  const Quad bent = quad(0.5);
  const std::uint32_t one[] = {4};
  for (int round = 0; round < 3; ++round) {
    FaceCheckThread thread({bent.text}, 0, 1000, false, false);
    // Far more than the batches in flight: the fold waits for the thread now and then.
    for (int i = 0; i < 20000 * (round + 1); ++i)
      thread.add(bent.face_begin, bent.face_line, false, false, nullptr, one, bent.points);
  }  // joined here, without finish()
  SUCCEED();
}

}  // namespace
}  // namespace mgf::model
