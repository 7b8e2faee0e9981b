// Registration of a window with the real poses.txt / calib.txt formats: a constructed pair whose
// LiDAR transforms were worked out by hand, and the errors for missing or malformed poses.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "model/aggregation/SequenceAggregate.h"
#include "model/aggregation/WindowRegistration.h"
#include "tests/support/ScanFiles.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

// KITTI-like calibration: camera x = -velo y, camera y = -velo z - 0.08, camera z = velo x - 0.27.
const char* kCalib =
    "P0: 1 0 0 0 0 1 0 0 0 0 1 0\n"
    "Tr: 0 -1 0 0 0 0 -1 -0.08 1 0 0 -0.27\n";

// Camera poses: scan 0 at the origin; scan 1 two metres along camera z (forward); scan 2
// turned 90 degrees about camera y (Ry = [[0,0,1],[0,1,0],[-1,0,0]]) and four metres forward.
const char* kPoses =
    "1 0 0 0 0 1 0 0 0 0 1 0\n"
    "1 0 0 0 0 1 0 0 0 0 1 2\n"
    "0 0 1 0 0 1 0 0 -1 0 0 4\n";

// Each scan has the points (1,0,0) and (0,0,1) in its own LiDAR frame.
const std::vector<LidarPoint> kScanPoints = {{1.f, 0.f, 0.f, 0.5f}, {0.f, 0.f, 1.f, 0.5f}};

struct ConstructedSequence {
  test::TempDir dir;
  std::string folder() const { return dir.file("sequences/00"); }
  explicit ConstructedSequence(const std::string& poses, const std::string& calib = kCalib,
                               int scans = 3) {
    std::filesystem::create_directories(folder() + "/velodyne");
    for (int i = 0; i < scans; ++i) {
      test::writeKittiBin(folder() + "/velodyne/00000" + std::to_string(i) + ".bin", kScanPoints);
    }
    if (!poses.empty()) std::ofstream(folder() + "/poses.txt") << poses;
    if (!calib.empty()) std::ofstream(folder() + "/calib.txt") << calib;
  }
};

// The aggregate of scans [first, last] of the constructed sequence (or why there is none).
Result<SequenceAggregate> aggregateOf(const ConstructedSequence& seq, std::size_t first,
                                      std::size_t last) {
  auto dataset = SemanticKittiDataset::open(seq.dir.path());
  if (!dataset) return dataset.error();
  return SequenceAggregate::build(*dataset, "00", first, last);
}

void expectNear(const Eigen::Vector3f& got, const Eigen::Vector3f& want) {
  EXPECT_NEAR(got.x(), want.x(), 1e-5f) << got.transpose() << " vs " << want.transpose();
  EXPECT_NEAR(got.y(), want.y(), 1e-5f) << got.transpose() << " vs " << want.transpose();
  EXPECT_NEAR(got.z(), want.z(), 1e-5f) << got.transpose() << " vs " << want.transpose();
}

TEST(WindowRegistration, ConstructedPosesPlacePointsWhereWorkedOutByHand) {
  ConstructedSequence seq(kPoses);
  auto aggregate = aggregateOf(seq, 0, 2);
  ASSERT_TRUE(aggregate) << aggregate.message();
  ASSERT_EQ(aggregate->size(), 6u);
  const auto& p = aggregate->positions();
  // Scan 0 is the window frame.
  expectNear(p[0], {1, 0, 0});
  expectNear(p[1], {0, 0, 1});
  // Scan 1: Tr^-1 * (translate camera z by 2) * Tr = translate LiDAR x by 2 (the lever arm
  // cancels for a pure translation).
  expectNear(p[2], {3, 0, 0});
  expectNear(p[3], {2, 0, 1});
  // Scan 2: rotation R^T Ry R maps LiDAR x to -y (a right turn) and keeps z; translation
  // R^T (Ry t - t + (0,0,4)) with t = (0,-0.08,-0.27): Ry t = (-0.27,-0.08,0), so
  // R^T (-0.27, 0, 4.27) = (4.27, 0.27, 0).
  expectNear(p[4], {4.27f, -0.73f, 0});
  expectNear(p[5], {4.27f, 0.27f, 1});
}

TEST(WindowRegistration, WindowFrameIsItsFirstScan) {
  ConstructedSequence seq(kPoses);
  auto aggregate = aggregateOf(seq, 1, 2);
  ASSERT_TRUE(aggregate) << aggregate.message();
  ASSERT_EQ(aggregate->size(), 4u);
  expectNear(aggregate->positions()[0], {1, 0, 0});
  expectNear(aggregate->positions()[2], {2.27f, -0.73f, 0});
  // The window's pose in the sequence is scan 1's: two metres forward.
  EXPECT_NEAR(aggregate->window().window_to_sequence(0, 3), 2.0, 1e-12);
  EXPECT_EQ(aggregate->entry(0).frame, "000001");
  EXPECT_EQ(aggregate->locate(3), (ScanPointRef{1, 1}));
  EXPECT_EQ(aggregate->aggregateIndex(1, 0), 2u);
}

TEST(WindowRegistration, MissingPosesIsReportedAndScansStillLoadOneByOne) {
  ConstructedSequence seq("");
  auto aggregate = aggregateOf(seq, 0, 2);
  ASSERT_FALSE(aggregate);
  EXPECT_NE(aggregate.message().find("no poses.txt"), std::string::npos) << aggregate.message();
  EXPECT_NE(aggregate.message().find("one by one"), std::string::npos) << aggregate.message();
  auto dataset = SemanticKittiDataset::open(seq.dir.path());
  ASSERT_TRUE(dataset) << dataset.message();
  auto scan = SemanticKittiDataset::loadScan(dataset->allScans()[1]);
  ASSERT_TRUE(scan) << scan.message();
  EXPECT_EQ(scan->size(), 2u);
}

TEST(WindowRegistration, MalformedPosesLineIsReportedWithFileAndLine) {
  ConstructedSequence seq(
      "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1\n1 0 0 0 0 1 0 0 0 0 1 0\n");
  auto aggregate = aggregateOf(seq, 0, 2);
  ASSERT_FALSE(aggregate);
  EXPECT_NE(aggregate.message().find("poses.txt"), std::string::npos) << aggregate.message();
  EXPECT_NE(aggregate.message().find("line 2"), std::string::npos) << aggregate.message();
}

TEST(WindowRegistration, NonRigidPoseIsRejected) {
  // Scan 1 scaled by two: numbers parse, but it is no pose.
  ConstructedSequence seq(
      "1 0 0 0 0 1 0 0 0 0 1 0\n2 0 0 0 0 2 0 0 0 0 2 0\n1 0 0 0 0 1 0 0 0 0 1 0\n");
  auto aggregate = aggregateOf(seq, 0, 2);
  ASSERT_FALSE(aggregate);
  EXPECT_NE(aggregate.message().find("scan 1 is not a rigid transform"), std::string::npos)
      << aggregate.message();
}

TEST(WindowRegistration, TooFewPosesAndBadWindowsAreReported) {
  ConstructedSequence short_poses("1 0 0 0 0 1 0 0 0 0 1 0\n");
  auto aggregate = aggregateOf(short_poses, 0, 1);
  ASSERT_FALSE(aggregate);
  EXPECT_NE(aggregate.message().find("1 poses for 3 scans"), std::string::npos)
      << aggregate.message();

  ConstructedSequence seq(kPoses);
  auto good = SemanticKittiDataset::open(seq.dir.path());
  ASSERT_TRUE(good) << good.message();
  EXPECT_FALSE(SequenceAggregate::build(*good, "00", 2, 1));
  auto past_end = SequenceAggregate::build(*good, "00", 1, 3);
  ASSERT_FALSE(past_end);
  EXPECT_NE(past_end.message().find("3 scans"), std::string::npos) << past_end.message();
  EXPECT_FALSE(SequenceAggregate::build(*good, "05", 0, 1));
}

TEST(WindowRegistration, MalformedCalibIsReported) {
  ConstructedSequence seq(kPoses, "Tr: 1 0 0\n");
  auto aggregate = aggregateOf(seq, 0, 2);
  ASSERT_FALSE(aggregate);
  EXPECT_NE(aggregate.message().find("calib.txt"), std::string::npos) << aggregate.message();
}

TEST(SequenceAggregate, SplitByScanAndPerScanColours) {
  ConstructedSequence seq(kPoses);
  auto aggregate = aggregateOf(seq, 0, 2);
  ASSERT_TRUE(aggregate) << aggregate.message();
  const auto by_scan = aggregate->splitByScan({5, 0, 3, 3, 99});
  ASSERT_EQ(by_scan.size(), 3u);
  EXPECT_EQ(by_scan[0], (std::vector<uint32_t>{0}));
  EXPECT_EQ(by_scan[1], (std::vector<uint32_t>{1}));
  EXPECT_EQ(by_scan[2], (std::vector<uint32_t>{1}));
  const auto colours = perScanColours(*aggregate);
  ASSERT_EQ(colours.size(), 6u);
  EXPECT_EQ(colours[0], colours[1]);
  EXPECT_EQ(colours[2], scanColour(1));
  for (std::size_t a = 0; a < 20; ++a) {
    for (std::size_t b = a + 1; b < 20; ++b) EXPECT_FALSE(scanColour(a) == scanColour(b));
  }
}

}  // namespace
}  // namespace lps
