// The undo stack's clean-state bookkeeping and the moving-class table.

#include <gtest/gtest.h>

#include "model/annotation/MovingClasses.h"
#include "model/annotation/UndoHistory.h"
#include "tests/annotation/AnnotationFixtures.h"

namespace lps {
namespace {

LabelDiff oneChange(uint32_t point, uint32_t before, uint32_t after) {
  LabelDiff d;
  d.add({point, before, after, Provenance::kPredicted, Provenance::kManual});
  return d;
}

TEST(UndoHistory, CleanStateFollowsTheSavedPosition) {
  UndoHistory h;
  EXPECT_TRUE(h.isClean());
  h.record("a", oneChange(0, 1, 2), false);
  h.record("b", oneChange(1, 1, 2), false);
  EXPECT_FALSE(h.isClean());
  h.markClean();  // saved after b
  h.moveBack();
  EXPECT_FALSE(h.isClean());
  h.moveForward();
  EXPECT_TRUE(h.isClean());
  // Merging into the saved step changes the saved state: no position is clean any more.
  h.record("b more", oneChange(2, 1, 2), true);
  EXPECT_EQ(h.size(), 2u);
  EXPECT_EQ(h.stepToUndo().diff.size(), 2u);
  EXPECT_FALSE(h.isClean());
  h.moveBack();
  EXPECT_FALSE(h.isClean());
}

TEST(UndoHistory, ANewBranchDropsTheRedoTailAndItsCleanState) {
  UndoHistory h;
  h.record("a", oneChange(0, 1, 2), false);
  h.record("b", oneChange(1, 1, 2), false);
  h.markClean();
  h.moveBack();
  h.moveBack();
  h.record("c", oneChange(3, 1, 2), false);
  EXPECT_EQ(h.size(), 1u);
  EXPECT_FALSE(h.canRedo());
  EXPECT_EQ(h.stepToUndo().name, "c");
  h.moveBack();
  EXPECT_FALSE(h.isClean()) << "the saved state was on the dropped branch";
}

TEST(UndoHistory, MemoryGrowsWithTheChangesNotTheScan) {
  UndoHistory h;
  const std::size_t empty = h.memoryBytes();
  LabelDiff big;
  for (uint32_t p = 0; p < 2000; ++p) {
    big.add({p * 50, 1, 2, Provenance::kPredicted, Provenance::kManual});
  }
  h.record("stroke", big, false);
  EXPECT_GE(h.memoryBytes(), empty + 2000 * sizeof(PointLabelChange));
  EXPECT_LT(h.memoryBytes(), empty + 4 * 2000 * sizeof(PointLabelChange))
      << "a diff, not a copy of 100000 labels";
}

TEST(UndoHistory, MergedChangesKeepTheFirstBeforeAndDropRoundTrips) {
  LabelDiff d = oneChange(4, 10, 20);
  d.append(oneChange(4, 20, 30));
  d.append(oneChange(2, 5, 6));
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d.changes()[0].point, 2u);
  EXPECT_EQ(d.changes()[1].before, 10u);
  EXPECT_EQ(d.changes()[1].after, 30u);
  LabelDiff back;
  back.add({4, 30, 10, Provenance::kManual, Provenance::kPredicted});
  d.append(back);
  ASSERT_EQ(d.size(), 1u) << "point 4 is back where it started";
  EXPECT_EQ(d.changes()[0].point, 2u);
}

TEST(MovingClasses, TableMatchesTheSchemaAndGoesBothWays) {
  const LabelSchema& schema = test::kittiSchema();
  const std::vector<std::pair<uint32_t, uint32_t>> pairs = {
      {10, 252}, {31, 253}, {30, 254}, {32, 255}, {16, 256}, {13, 257}, {18, 258}, {20, 259}};
  for (const auto& [still, moving] : pairs) {
    EXPECT_EQ(movingVariantOf(still), moving);
    EXPECT_EQ(staticVariantOf(moving), still);
    EXPECT_TRUE(isMovingClass(moving));
    EXPECT_FALSE(isMovingClass(still));
    EXPECT_EQ(instanceSpaceOf(moving), still);
    // The label config collapses each moving class onto its static one.
    EXPECT_EQ(schema.toLearning(moving), schema.toLearning(still)) << moving;
    EXPECT_NE(schema.rawName(moving).find("moving"), std::string::npos) << moving;
  }
  for (uint32_t raw : {0u, 11u, 15u, 40u, 251u, 260u}) {
    EXPECT_FALSE(movingVariantOf(raw)) << raw;
    EXPECT_FALSE(staticVariantOf(raw)) << raw;
    EXPECT_EQ(instanceSpaceOf(raw), raw);
  }
}

}  // namespace
}  // namespace lps
