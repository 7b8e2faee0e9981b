#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>

#include "model/io/SemanticKittiDataset.h"
#include "tests/support/ScanFiles.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {
namespace fs = std::filesystem;

TEST(SemanticKittiDataset, ListsTheRealSequence) {
  LPS_REQUIRE_SHARED_DATA();
  auto ds = SemanticKittiDataset::open(test::sharedData("semantickitti"));
  ASSERT_TRUE(ds) << ds.message();
  ASSERT_EQ(ds->sequences().size(), 1u);
  const auto& seq = ds->sequences()[0];
  EXPECT_EQ(seq.name, "00");
  ASSERT_EQ(seq.scans.size(), 3u);
  EXPECT_EQ(seq.scans[2].frame, "000002");
  EXPECT_TRUE(seq.scans[0].has_labels);
  auto scan = SemanticKittiDataset::loadScan(seq.scans[1]);
  ASSERT_TRUE(scan);
  EXPECT_EQ(scan->size(), 124605u);
  auto labels = SemanticKittiDataset::loadLabels(seq.scans[1], scan->size());
  ASSERT_TRUE(labels);
  EXPECT_EQ(labels->size(), 124605u);
  // No poses here: the scans load, the poses request says why it cannot.
  auto poses = ds->lidarPoses("00");
  ASSERT_FALSE(poses);
  EXPECT_NE(poses.message().find("poses.txt"), std::string::npos);
}

TEST(SemanticKittiDataset, OpensASequenceFolderAndFiltersSequences) {
  LPS_REQUIRE_SHARED_DATA();
  auto one = SemanticKittiDataset::open(test::sharedData("semantickitti/sequences/00"));
  ASSERT_TRUE(one) << one.message();
  EXPECT_EQ(one->scanCount(), 3u);
  auto missing = SemanticKittiDataset::open(test::sharedData("semantickitti"), {"08"});
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.message().find("sequence 08"), std::string::npos);
}

TEST(SemanticKittiDataset, BadFoldersAreReported) {
  test::TempDir dir;
  auto none = SemanticKittiDataset::open(dir.file("absent"));
  ASSERT_FALSE(none);
  EXPECT_NE(none.message().find("no such folder"), std::string::npos);
  auto plain = SemanticKittiDataset::open(dir.path());
  ASSERT_FALSE(plain);
  EXPECT_NE(plain.message().find("not a SemanticKITTI dataset"), std::string::npos);
}

TEST(SemanticKittiDataset, PosesAreConvertedToTheLidarFrame) {
  test::TempDir dir;
  const fs::path seq = fs::path(dir.path()) / "sequences" / "04";
  fs::create_directories(seq / "velodyne");
  test::writeKittiBin((seq / "velodyne" / "000000.bin").string(), {{1, 0, 0, 0}});
  test::writeKittiBin((seq / "velodyne" / "000001.bin").string(), {{1, 0, 0, 0}});
  // KITTI's Tr: LiDAR x forward -> camera z forward, LiDAR y left -> camera -x, z up -> -y.
  std::ofstream(seq / "calib.txt") << "P0: 1 0 0 0 0 1 0 0 0 0 1 0\n"
                                      "Tr: 0 -1 0 0 0 0 -1 0 1 0 0 0\n";
  // The camera moves 2 m forward (camera z) between the scans.
  std::ofstream(seq / "poses.txt") << "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1 2\n";
  auto ds = SemanticKittiDataset::open(dir.path());
  ASSERT_TRUE(ds) << ds.message();
  auto poses = ds->lidarPoses("04");
  ASSERT_TRUE(poses) << poses.message();
  ASSERT_EQ(poses->size(), 2u);
  EXPECT_TRUE((*poses)[0].isApprox(Eigen::Matrix4d::Identity()));
  // In the LiDAR frame the sensor moved 2 m along x: a point 1 m ahead lands at x = 3.
  const Eigen::Vector4d p = (*poses)[1] * Eigen::Vector4d(1, 0, 0, 1);
  EXPECT_NEAR(p.x(), 3.0, 1e-12);
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
  EXPECT_NEAR(p.z(), 0.0, 1e-12);
}

TEST(SemanticKittiDataset, MalformedPosesAreReported) {
  test::TempDir dir;
  const fs::path seq = fs::path(dir.path()) / "sequences" / "00";
  fs::create_directories(seq / "velodyne");
  test::writeKittiBin((seq / "velodyne" / "000000.bin").string(), {{1, 0, 0, 0}});
  std::ofstream(seq / "poses.txt") << "1 0 0 0 0 1 0 0 0 0 1\n";
  auto ds = SemanticKittiDataset::open(dir.path());
  ASSERT_TRUE(ds);
  auto poses = ds->lidarPoses("00");
  ASSERT_FALSE(poses);
  EXPECT_NE(poses.message().find("line 1"), std::string::npos);
}

TEST(SequenceList, PadsNumbers) {
  EXPECT_EQ(parseSequenceList("0, 8,10"), (std::vector<std::string>{"00", "08", "10"}));
}

}  // namespace
}  // namespace lps
