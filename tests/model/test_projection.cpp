#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "model/io/PointCloudReaders.h"
#include "model/projection/ScanProjector.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

constexpr double kPi = 3.14159265358979323846;

LidarPoint atYaw(double phi, double range = 10.0, double z = 0.0) {
  return LidarPoint{static_cast<float>(range * std::cos(phi)),
                    static_cast<float>(range * std::sin(phi)), static_cast<float>(z), 0.5f};
}

// Rows of `per_row` points, yaw rising from ~0 to ~360 degrees in each, as KITTI files hold them.
Scan syntheticRows(int rows, int per_row) {
  Scan scan;
  for (int r = 0; r < rows; ++r) {
    for (int i = 0; i < per_row; ++i) {
      const double yaw_deg = 0.5 + 359.0 * i / (per_row - 1);
      const double phi = yaw_deg > 180 ? (yaw_deg - 360) * kPi / 180 : yaw_deg * kPi / 180;
      scan.points.push_back(atYaw(phi, 10.0 + r, -0.1 * r));
    }
  }
  return scan;
}

TEST(ScanUnfolding, FindsSixtyFourRowsOnEveryRealScan) {
  LPS_REQUIRE_SHARED_DATA();
  const std::vector<std::string> files = {"semantickitti/sequences/00/velodyne/000000.bin",
                                          "semantickitti/sequences/00/velodyne/000001.bin",
                                          "semantickitti/sequences/00/velodyne/000002.bin",
                                          "kitti_raw/kitti_object/training/velodyne/000000.bin",
                                          "kitti_raw/kitti_object/training/velodyne/000001.bin",
                                          "kitti_raw/kitti_object/training/velodyne/004139.bin",
                                          "kitti_raw/semantickitti_seq00_pcd/000003.pcd"};
  for (const auto& f : files) {
    auto scan = readPointCloud(test::sharedData(f));
    ASSERT_TRUE(scan) << scan.message();
    const PixelAssignment a = unfoldScan(*scan);
    EXPECT_EQ(a.rows_found, 64) << f;
    EXPECT_TRUE(a.warnings.empty()) << f;
    for (std::size_t i = 0; i < scan->size(); ++i) {
      ASSERT_TRUE(a.hasPixel(i)) << f << " point " << i;
    }
  }
}

TEST(ScanUnfolding, RealRowsRunFromTheTopBeamDown) {
  LPS_REQUIRE_SHARED_DATA();
  auto scan = readKittiBin(test::sharedData("semantickitti/sequences/00/velodyne/000000.bin"));
  ASSERT_TRUE(scan);
  const PixelAssignment a = unfoldScan(*scan);
  std::map<int, std::vector<double>> elevation;
  for (std::size_t i = 0; i < scan->size(); ++i) {
    const auto& p = scan->points[i];
    elevation[a.row[i]].push_back(std::atan2(p.z, std::hypot(p.x, p.y)) * 180 / kPi);
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  // REFERENCE.md: row 0 about +2.6 degrees, row 63 about -23.7 degrees.
  EXPECT_NEAR(median(elevation[0]), 2.6, 0.5);
  EXPECT_NEAR(median(elevation[63]), -23.7, 0.5);
}

TEST(ScanUnfolding, ColumnsFollowTheFormula) {
  const int W = 2048;
  EXPECT_EQ(columnOfYaw(0.0, W), 1024);       // straight ahead: centre
  EXPECT_EQ(columnOfYaw(kPi / 2, W), 512);    // left
  EXPECT_EQ(columnOfYaw(-kPi / 2, W), 1536);  // right
  EXPECT_EQ(columnOfYaw(kPi, W), 0);
  EXPECT_EQ(columnOfYaw(-kPi, W), W - 1);  // clamped
  Scan scan;
  for (double deg : {1.0, 45.0, 100.0, 179.0, 181.0, 270.0, 359.0}) {
    const double phi = deg > 180 ? (deg - 360) * kPi / 180 : deg * kPi / 180;
    scan.points.push_back(atYaw(phi));
  }
  const PixelAssignment a = unfoldScan(scan, ScanUnfoldingOptions().setWidth(W).expectedRows(1));
  EXPECT_EQ(a.rows_found, 1);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double phi =
        std::atan2(static_cast<double>(scan.points[i].y), static_cast<double>(scan.points[i].x));
    const int expected = std::min(W - 1, static_cast<int>(std::floor(0.5 * (1 - phi / kPi) * W)));
    EXPECT_EQ(a.column[i], expected);
    EXPECT_EQ(a.row[i], 0);
  }
}

TEST(ScanUnfolding, CountsRowsAndWarnsOnAnUnexpectedCount) {
  const Scan scan = syntheticRows(5, 300);
  const PixelAssignment a = unfoldScan(scan, ScanUnfoldingOptions().expectedRows(5));
  EXPECT_EQ(a.rows_found, 5);
  EXPECT_TRUE(a.warnings.empty());
  for (std::size_t i = 0; i < scan.size(); ++i) EXPECT_EQ(a.row[i], static_cast<int>(i / 300));
  const PixelAssignment too_few = unfoldScan(scan, ScanUnfoldingOptions().expectedRows(3));
  EXPECT_EQ(too_few.rows_found, 5);
  ASSERT_EQ(too_few.warnings.size(), 1u);
  EXPECT_NE(too_few.warnings[0].find("found 5 rows"), std::string::npos);
  EXPECT_FALSE(too_few.hasPixel(scan.size() - 1));  // beyond the image, no crash
  const PixelAssignment empty = unfoldScan(Scan{});
  EXPECT_EQ(empty.rows_found, 0);
  EXPECT_EQ(empty.warnings.size(), 1u);
}

TEST(ScanUnfolding, NonFinitePointsGetNoPixelAndDoNotBreakRows) {
  Scan scan = syntheticRows(2, 100);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  scan.points.insert(scan.points.begin() + 100, LidarPoint{nan, nan, nan, 0});
  const PixelAssignment a = unfoldScan(scan, ScanUnfoldingOptions().expectedRows(2));
  EXPECT_EQ(a.rows_found, 2);
  EXPECT_FALSE(a.hasPixel(100));
  EXPECT_EQ(a.row[101], 1);
}

TEST(SphericalProjection, RowsFollowElevation) {
  Scan scan;
  for (double elev_deg : {2.9, 0.0, -10.0, -24.9}) {
    const double e = elev_deg * kPi / 180;
    scan.points.push_back(LidarPoint{static_cast<float>(20 * std::cos(e)), 0.f,
                                     static_cast<float>(20 * std::sin(e)), 0.f});
  }
  const PixelAssignment a = projectSpherical(scan);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const auto& p = scan.points[i];
    const double pitch = std::asin(p.z / p.range());
    const double v = (1 - (pitch + 25 * kPi / 180) / (28 * kPi / 180)) * 64;
    EXPECT_EQ(a.row[i], std::clamp(static_cast<int>(std::floor(v)), 0, 63));
  }
  EXPECT_EQ(a.row[0], 0);
  EXPECT_EQ(a.row[3], 63);
}

TEST(RingProjection, UsesTheRingIndex) {
  Scan scan;
  scan.points = {atYaw(0.1), atYaw(0.2), atYaw(-2.0)};
  scan.rings = {0, 31, 40};
  const PixelAssignment a = projectByRing(scan, RingProjectionOptions().setRings(32).setWidth(64));
  EXPECT_EQ(a.row[0], 31);  // ring 0 is the lowest beam: bottom row
  EXPECT_EQ(a.row[1], 0);
  EXPECT_FALSE(a.hasPixel(2));
  EXPECT_EQ(a.warnings.size(), 1u);
  EXPECT_EQ(a.column[0], columnOfYaw(std::atan2(scan.points[0].y, scan.points[0].x), 64));
}

TEST(RangeImage, ClosestPointIsShownAndMapsAreConsistent) {
  Scan scan;
  // Three points on one pixel at ranges 10, 5, 7, and one alone.
  scan.points = {atYaw(0.001, 10), atYaw(0.001, 5), atYaw(0.001, 7), atYaw(1.0, 3)};
  const PixelAssignment a = unfoldScan(scan, ScanUnfoldingOptions().setWidth(16).expectedRows(1));
  const RangeImage img = RangeImage::build(scan, a);
  const int p = img.pixelOfPoint(0);
  EXPECT_EQ(img.pixelOfPoint(1), p);
  EXPECT_EQ(img.closestPoint(p), 1);
  EXPECT_EQ(std::vector<int32_t>(img.pointsAtBegin(p), img.pointsAtEnd(p)),
            (std::vector<int32_t>{1, 2, 0}));
  EXPECT_FLOAT_EQ(img.at(RangeChannel::kRange, 0, p), 5.f);
  EXPECT_FLOAT_EQ(img.at(RangeChannel::kX, 0, p), scan.points[1].x);
  EXPECT_FLOAT_EQ(img.at(RangeChannel::kIntensity, 0, p), 0.5f);
  EXPECT_EQ(img.occupiedPixelCount(), 2);
  EXPECT_DOUBLE_EQ(img.hiddenFraction(), 0.5);
  const auto labels = img.pixelLabels({100, 101, 102, 103}, 7);
  EXPECT_EQ(labels[p], 101u);
  EXPECT_EQ(std::count(labels.begin(), labels.end(), 7u), 14);
}

TEST(RangeImage, RealScanMapsAgreeWithABruteForceWalk) {
  LPS_REQUIRE_SHARED_DATA();
  auto scan = readKittiBin(test::sharedData("semantickitti/sequences/00/velodyne/000000.bin"));
  ASSERT_TRUE(scan);
  const ProjectedScan projected = projectScan(*scan, ProjectionConfig());
  const RangeImage& img = projected.image;
  std::vector<int> closest(img.pixelCount(), -1);
  std::vector<int> count(img.pixelCount(), 0);
  for (std::size_t i = 0; i < scan->size(); ++i) {
    const int p = projected.assignment.row[i] * 2048 + projected.assignment.column[i];
    ASSERT_EQ(img.pixelOfPoint(i), p);
    ++count[p];
    if (closest[p] < 0 || scan->points[i].range() < scan->points[closest[p]].range())
      closest[p] = i;
  }
  for (int p = 0; p < img.pixelCount(); ++p) {
    ASSERT_EQ(img.pointCountAt(p), count[p]);
    if (closest[p] >= 0) {
      ASSERT_FLOAT_EQ(img.range(p), scan->points[closest[p]].range());
    } else {
      ASSERT_EQ(img.range(p), 0.f);
    }
  }
}

TEST(Resize, NearestLabelsAndBilinearChannels) {
  const std::vector<uint32_t> labels = {1, 2, 3, 4, 5, 6};  // 2 x 3
  const auto up = resizeLabelsNearest(labels, 2, 3, 4, 6);
  EXPECT_EQ(up, (std::vector<uint32_t>{1, 1, 2, 2, 3, 3, 1, 1, 2, 2, 3, 3,
                                       4, 4, 5, 5, 6, 6, 4, 4, 5, 5, 6, 6}));
  std::vector<float> channels(2 * 4 * 4, 2.5f);
  for (int i = 16; i < 32; ++i) channels[i] = static_cast<float>(i % 4);  // ramp along x
  const auto big = resizeChannelsBilinear(channels, 2, 4, 4, 8, 8);
  ASSERT_EQ(big.size(), 2u * 64u);
  for (int i = 0; i < 64; ++i) EXPECT_FLOAT_EQ(big[i], 2.5f);
  for (int r = 0; r < 8; ++r) {
    for (int c = 0; c + 1 < 8; ++c) EXPECT_LE(big[64 + r * 8 + c], big[64 + r * 8 + c + 1]);
  }
}

}  // namespace
}  // namespace lps
