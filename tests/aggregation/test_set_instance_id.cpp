// AnnotationDocument::setInstanceId, the one document edit the aggregate adds: points keep their
// class and take an id chosen outside the scan (a sequence id).

#include <gtest/gtest.h>

#include <memory>

#include "model/annotation/AnnotationDocument.h"
#include "tests/aggregation/SimulatedSequence.h"

namespace lps {
namespace {

AnnotationDocument smallDocument() {
  auto scan = std::make_shared<Scan>();
  scan->points.resize(5);
  // car 3, moving car 3, road, car 4, unlabelled
  PanopticLabels labels(
      std::vector<uint32_t>{PanopticLabels::compose(10, 3), PanopticLabels::compose(252, 3),
                            PanopticLabels::compose(40, 0), PanopticLabels::compose(10, 4), 0});
  auto doc =
      AnnotationDocument::create(scan, labels, test::defaultSchema(), "/nonexistent/x.label");
  EXPECT_TRUE(doc) << doc.message();
  return std::move(*doc);
}

TEST(SetInstanceId, KeepsClassesIncludingMovingAndUndoes) {
  AnnotationDocument doc = smallDocument();
  const PanopticLabels before = doc.labels();
  ASSERT_TRUE(doc.setInstanceId({0, 1, 3}, 900));
  EXPECT_EQ(doc.labels().raw(0), PanopticLabels::compose(10, 900));
  EXPECT_EQ(doc.labels().raw(1), PanopticLabels::compose(252, 900));
  EXPECT_EQ(doc.labels().raw(3), PanopticLabels::compose(10, 900));
  EXPECT_EQ(doc.labels().raw(2), before.raw(2));
  EXPECT_EQ(doc.history().size(), 1u);
  ASSERT_TRUE(doc.undo());
  EXPECT_EQ(doc.labels(), before);
}

TEST(SetInstanceId, RejectsStuffPointsAndIdsOutOfRange) {
  AnnotationDocument doc = smallDocument();
  const PanopticLabels before = doc.labels();
  EXPECT_FALSE(doc.setInstanceId({0, 2}, 5));  // road has no instances
  EXPECT_FALSE(doc.setInstanceId({4}, 5));     // unlabelled neither
  EXPECT_FALSE(doc.setInstanceId({0}, 0));
  EXPECT_FALSE(doc.setInstanceId({0}, 70000));
  EXPECT_FALSE(doc.setInstanceId({7}, 5));
  EXPECT_EQ(doc.labels(), before);
  EXPECT_FALSE(doc.canUndo());
}

}  // namespace
}  // namespace lps
