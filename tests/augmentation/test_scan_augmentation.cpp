#include <gtest/gtest.h>

#include <cmath>

#include "model/augmentation/ScanAugmentation.h"
#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/projection/ProjectionMethods.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

Scan ring(int n) {
  Scan s;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    s.points.push_back(LidarPoint{static_cast<float>(10 * std::cos(a)),
                                  static_cast<float>(10 * std::sin(a)), 1.f, 0.1f * (i % 10)});
  }
  return s;
}

TEST(ScanAugmentation, NoneIsTheIdentity) {
  const Scan s = ring(100);
  PanopticLabels l(100, 40);
  const auto out = augmentScan(s, l, ScanAugmentationOptions::none(), 3);
  ASSERT_EQ(out.scan.size(), 100u);
  for (std::size_t i = 0; i < 100; ++i) {
    EXPECT_FLOAT_EQ(out.scan.points[i].x, s.points[i].x);
    EXPECT_FLOAT_EQ(out.scan.points[i].y, s.points[i].y);
    EXPECT_EQ(out.source_index[i], i);
  }
  EXPECT_EQ(out.labels, l);
}

TEST(ScanAugmentation, RigidPartPreservesRangesAndHeightsUpToScale) {
  const Scan s = ring(360);
  const auto o = ScanAugmentationOptions().jitter(0, 0).dropoutMaxFraction(0);
  for (uint64_t seed = 0; seed < 10; ++seed) {
    const auto out = augmentScan(s, PanopticLabels(), o, seed);
    const double scale = out.scan.points[0].z / s.points[0].z;
    EXPECT_GE(scale, 0.95 - 1e-6);
    EXPECT_LE(scale, 1.05 + 1e-6);
    for (std::size_t i = 0; i < s.size(); ++i) {
      EXPECT_NEAR(std::hypot(out.scan.points[i].x, out.scan.points[i].y), 10 * scale, 1e-4);
      EXPECT_FLOAT_EQ(out.scan.points[i].intensity, s.points[i].intensity);
    }
  }
  EXPECT_EQ(augmentScan(s, PanopticLabels(), o, 5).scan.points[7].x,
            augmentScan(s, PanopticLabels(), o, 5).scan.points[7].x);  // same seed, same result
}

TEST(ScanAugmentation, DropoutKeepsLabelsWithTheirPoints) {
  Scan s = ring(1000);
  PanopticLabels l(1000);
  for (std::size_t i = 0; i < 1000; ++i) l.set(i, static_cast<uint32_t>(i));
  const auto out = augmentScan(s, l, ScanAugmentationOptions().dropoutMaxFraction(0.5), 9);
  ASSERT_EQ(out.labels.size(), out.scan.size());
  EXPECT_LT(out.scan.size(), 1000u);
  for (std::size_t i = 0; i < out.scan.size(); ++i)
    EXPECT_EQ(out.labels.raw(i), out.source_index[i]);
}

TEST(ScanAugmentation, AugmentedRealScanKeepsItsRowsAndShiftsColumns) {
  LPS_REQUIRE_SHARED_DATA();
  auto scan = readKittiBin(test::sharedData("semantickitti/sequences/00/velodyne/000000.bin"));
  ASSERT_TRUE(scan);
  const PixelAssignment original = unfoldScan(*scan);
  // A pure 90 degree rotation: every column moves by W/4 (mod W), give or take rounding.
  const auto out = augmentScan(*scan, PanopticLabels(),
                               ScanAugmentationOptions::none().maxRotationDegrees(90), 0);
  const double angle = std::atan2(out.scan.points[0].y, out.scan.points[0].x) -
                       std::atan2(scan->points[0].y, scan->points[0].x);
  const PixelAssignment a = assignAugmentedPixels(original, out);
  const int shift = static_cast<int>(std::lround(-angle / (2 * M_PI) * 2048));
  int within_one = 0;
  for (std::size_t i = 0; i < scan->size(); ++i) {
    ASSERT_EQ(a.row[i], original.row[i]);
    const int d = ((a.column[i] - original.column[i] - shift) % 2048 + 2048 + 1) % 2048;
    within_one += d <= 2;
  }
  EXPECT_GT(within_one, static_cast<int>(scan->size() * 0.999));
}

}  // namespace
}  // namespace lps
