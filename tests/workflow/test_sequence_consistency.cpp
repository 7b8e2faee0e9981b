// The sequence checks on hand-made scans: instance ids changing class, and static points whose
// class flips between two registered scans.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "model/workflow/SequenceConsistency.h"
#include "tests/support/KittiSchema.h"
#include "tests/workflow/PlantedScans.h"

namespace lps {
namespace {

using test::PlantedScan;

PlantedScan withInstance(uint32_t semantic, uint32_t id) {
  PlantedScan s;
  s.addGrid(0.f, 0.f, 0.f, 3, 3, 3, 0.1f, PanopticLabels::compose(semantic, id));
  return s;
}

TEST(InstanceClassTracker, ReportsTheScanWhereAnIdChangesClassSpace) {
  InstanceClassTracker tracker(test::kittiSchema());
  EXPECT_TRUE(tracker.addScan(withInstance(test::kCarId, 5).labels, "00/000000").empty());
  // Car -> moving car is the same object starting to move.
  EXPECT_TRUE(tracker.addScan(withInstance(test::kMovingCarId, 5).labels, "00/000001").empty());
  // An unrelated scan without the id in between does not reset it.
  EXPECT_TRUE(tracker.addScan(withInstance(test::kCarId, 6).labels, "00/000002").empty());
  const auto found = tracker.addScan(withInstance(test::kPersonId, 5).labels, "00/000003");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].kind, ProblemKind::kInstanceClassChange);
  EXPECT_EQ(found[0].scan, "00/000003");
  EXPECT_EQ(found[0].instance, 5u);
  EXPECT_EQ(found[0].semantic, test::kPersonId);
  EXPECT_EQ(found[0].other_semantic, test::kMovingCarId);
  EXPECT_EQ(found[0].points.size(), 27u);
  EXPECT_NE(found[0].detail.find("00/000001"), std::string::npos) << found[0].detail;
  // Reported once: from now on person is what the id was last seen as.
  EXPECT_TRUE(tracker.addScan(withInstance(test::kPersonId, 5).labels, "00/000004").empty());
}

// A wall of 0.1 m spaced points offset by 0.05 m, so that 0.2 m voxels hold 2 x 2 x 2 of them.
PlantedScan wall(float x_offset) {
  PlantedScan s;
  s.addGrid(0.05f + x_offset, 0.05f, 0.05f, 20, 4, 4, 0.1f,
            PanopticLabels::compose(test::kBuildingId, 0));
  return s;
}

Eigen::Matrix4d translation(double x) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 3) = x;
  return m;
}

TEST(ClassFlicker, StaticPointsWhoseClassFlipsInTheSameWorldVoxels) {
  // The sensor moved 1 m along x: the second scan sees the same wall 1 m closer.
  const PlantedScan before = wall(0.f);
  PlantedScan after = wall(-1.f);
  std::vector<uint32_t> flipped;
  for (uint32_t p = 0; p < after.labels.size(); ++p) {
    const float world_x = after.scan.points[p].x + 1.f;
    if (world_x > 0.4f && world_x < 0.8f) flipped.push_back(p);  // two whole voxel columns
  }
  ASSERT_EQ(flipped.size(), 4u * 4u * 4u);
  after.relabel(flipped, PanopticLabels::compose(test::kVegetationId, 0));
  const RegisteredLabels a{&before.scan, &before.labels, Eigen::Matrix4d::Identity()};
  const RegisteredLabels b{&after.scan, &after.labels, translation(1.0)};
  const auto found =
      classFlicker(a, b, test::kittiSchema(), ConsistencyOptions(), "00/000001", "00/000000");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].kind, ProblemKind::kClassFlicker);
  EXPECT_EQ(found[0].points, flipped);
  EXPECT_EQ(found[0].semantic, test::kVegetationId);
  EXPECT_EQ(found[0].other_semantic, test::kBuildingId);

  // Without registration the scans do not overlap there, so nothing flips.
  const RegisteredLabels unregistered{&after.scan, &after.labels, Eigen::Matrix4d::Identity()};
  EXPECT_TRUE(
      classFlicker(a, unregistered, test::kittiSchema(), ConsistencyOptions(), "", "").empty());
}

TEST(ClassFlicker, MovingClassesAndMixedVoxelsDoNotCount) {
  const PlantedScan before = wall(0.f);
  PlantedScan moving = wall(0.f);
  moving.relabel({0, 1, 2, 3, 4, 5, 6, 7}, PanopticLabels::compose(test::kMovingCarId, 1));
  const RegisteredLabels a{&before.scan, &before.labels, Eigen::Matrix4d::Identity()};
  const RegisteredLabels b{&moving.scan, &moving.labels, Eigen::Matrix4d::Identity()};
  EXPECT_TRUE(classFlicker(a, b, test::kittiSchema(), {}, "", "").empty());

  // One point of another class makes a voxel mixed: a class border, not a flip.
  PlantedScan border = wall(0.f);
  border.relabel({0}, PanopticLabels::compose(test::kVegetationId, 0));
  const RegisteredLabels c{&border.scan, &border.labels, Eigen::Matrix4d::Identity()};
  EXPECT_TRUE(classFlicker(a, c, test::kittiSchema(), {}, "", "").empty());
}

}  // namespace
}  // namespace lps
