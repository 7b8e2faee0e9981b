// The fast unfolding (fastAtan2 with exact fallback) and range-image build give exactly what the
// straightforward versions give: the same pixel for every point, bit-identical channels.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <random>

#include "model/io/PointCloudReaders.h"
#include "model/projection/FastAtan2.h"
#include "model/projection/ScanProjector.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

constexpr double kPi = 3.14159265358979323846;

const char* const kRealScans[] = {"semantickitti/sequences/00/velodyne/000000.bin",
                                  "semantickitti/sequences/00/velodyne/000001.bin",
                                  "semantickitti/sequences/00/velodyne/000002.bin"};

// REFERENCE.md section 2 with std::atan2 for every point, one point after the other.
PixelAssignment exactUnfolding(const Scan& scan, int width = 2048, int rows = 64) {
  PixelAssignment a;
  a.height = rows;
  a.width = width;
  a.row.assign(scan.size(), -1);
  a.column.assign(scan.size(), -1);
  int row = 0;
  bool first = true;
  double previous_yaw = 0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const LidarPoint& p = scan.points[i];
    if (!p.isFinite()) continue;
    const double phi = std::atan2(static_cast<double>(p.y), static_cast<double>(p.x));
    double yaw = phi * 180.0 / kPi;
    if (yaw < 0.0) yaw += 360.0;
    if (!first && previous_yaw - yaw > 310.0) ++row;
    first = false;
    previous_yaw = yaw;
    if (row >= rows) continue;
    a.row[i] = row;
    a.column[i] =
        std::clamp(static_cast<int>(std::floor(0.5 * (1.0 - phi / kPi) * width)), 0, width - 1);
  }
  a.rows_found = first ? 0 : row + 1;
  return a;
}

void expectSamePixels(const Scan& scan, const PixelAssignment& fast, const PixelAssignment& exact,
                      const std::string& what) {
  ASSERT_EQ(fast.rows_found, exact.rows_found) << what;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    ASSERT_EQ(fast.row[i], exact.row[i]) << what << " point " << i;
    ASSERT_EQ(fast.column[i], exact.column[i]) << what << " point " << i;
  }
}

TEST(FastAtan2, StaysFarInsideItsErrorBound) {
  double worst = 0;
  auto check = [&](float y, float x) {
    const double exact = std::atan2(static_cast<double>(y), static_cast<double>(x));
    const double err = std::abs(fastAtan2(y, x) - exact);
    worst = std::max(worst, err);
    ASSERT_LT(err, kFastAtan2ErrorBound / 10) << "y " << y << " x " << x;
  };
  // Dense sweep of the circle at several radii, and random points at all scales.
  for (double radius : {1e-30, 1e-3, 1.0, 80.0, 1e30}) {
    for (int i = 0; i <= 400000; ++i) {
      const double phi = -kPi + 2 * kPi * i / 400000;
      check(static_cast<float>(radius * std::sin(phi)), static_cast<float>(radius * std::cos(phi)));
    }
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> coord(-100.f, 100.f);
  for (int i = 0; i < 200000; ++i) check(coord(rng), coord(rng));
  for (float y : {0.f, -0.f, 1.f, -1.f}) {
    for (float x : {0.f, -0.f, 1.f, -1.f}) check(y, x);
  }
  EXPECT_EQ(std::signbit(fastAtan2(-0.f, 1.f)), true);  // same signs of zero as std::atan2
  EXPECT_FLOAT_EQ(fastAtan2(0.f, -0.f), static_cast<float>(kPi));
  std::cout << "[ measured ] fastAtan2 max error " << worst << " rad\n";
}

TEST(ScanUnfolding, RealScansLandOnTheSamePixelsAsWithStdAtan2) {
  LPS_REQUIRE_SHARED_DATA();
  for (const char* file : kRealScans) {
    auto scan = readKittiBin(test::sharedData(file));
    ASSERT_TRUE(scan) << scan.message();
    expectSamePixels(*scan, unfoldScan(*scan), exactUnfolding(*scan), file);
    const auto narrow = unfoldScan(*scan, ScanUnfoldingOptions().setWidth(1024));
    expectSamePixels(*scan, narrow, exactUnfolding(*scan, 1024), std::string(file) + " W 1024");
  }
}

TEST(ScanUnfolding, PointsOnPixelEdgesAndRowJumpsAtTheThresholdFollowStdAtan2) {
  // Yaw exactly at column edges (where fastAtan2's error could move a point to the neighbouring
  // column) and drops of 310 degrees +- 1e-6 (where it could start a row or not).
  Scan scan;
  const int W = 2048;
  for (int u = 0; u <= W; ++u) {
    const double phi = kPi * (1.0 - 2.0 * u / W);
    for (double nudge : {-1e-9, 0.0, 1e-9}) {
      scan.points.push_back(LidarPoint{static_cast<float>(20 * std::cos(phi + nudge)),
                                       static_cast<float>(20 * std::sin(phi + nudge)), 0.f, 0.f});
    }
  }
  for (int i = 0; i < 200; ++i) {
    const double drop = 310.0 + (i % 3 - 1) * 1e-6 + (i / 3) * 1e-8;
    for (double yaw : {330.0, 330.0 - drop}) {
      const double phi = (yaw > 180 ? yaw - 360 : yaw) * kPi / 180;
      scan.points.push_back(LidarPoint{static_cast<float>(std::cos(phi)),
                                       static_cast<float>(std::sin(phi)), 0.f, 0.f});
    }
  }
  const auto fast = unfoldScan(scan, ScanUnfoldingOptions().expectedRows(1000));
  expectSamePixels(scan, fast, exactUnfolding(scan, W, 1000), "edges");
}

// The range image as the first implementation built it: points of a pixel in file order, stable
// sort by range, the closest one's values in the channels.
TEST(RangeImage, RealScansGiveTheSameImageAsAStraightforwardBuild) {
  LPS_REQUIRE_SHARED_DATA();
  for (const char* file : kRealScans) {
    auto scan = readKittiBin(test::sharedData(file));
    ASSERT_TRUE(scan) << scan.message();
    const ProjectedScan projected = projectScan(*scan, ProjectionConfig());
    const RangeImage& img = projected.image;
    const int pixels = img.pixelCount();
    const PixelAssignment exact = exactUnfolding(*scan);
    std::vector<std::vector<int32_t>> at(pixels);
    for (std::size_t i = 0; i < scan->size(); ++i) {
      if (exact.row[i] >= 0) at[exact.row[i] * 2048 + exact.column[i]].push_back(i);
    }
    std::vector<float> channels(5 * pixels, 0.f);
    for (int p = 0; p < pixels; ++p) {
      auto& list = at[p];
      std::stable_sort(list.begin(), list.end(), [&](int32_t l, int32_t r) {
        return scan->points[l].range() < scan->points[r].range();
      });
      ASSERT_EQ(std::vector<int32_t>(img.pointsAtBegin(p), img.pointsAtEnd(p)), list) << p;
      if (list.empty()) continue;
      const LidarPoint& q = scan->points[list[0]];
      const float values[5] = {q.range(), q.intensity, q.x, q.y, q.z};
      for (int c = 0; c < 5; ++c) channels[c * pixels + p] = values[c];
    }
    ASSERT_EQ(img.channels().size(), channels.size());
    EXPECT_EQ(std::memcmp(img.channels().data(), channels.data(), channels.size() * sizeof(float)),
              0)
        << file;
    for (std::size_t i = 0; i < scan->size(); ++i) {
      ASSERT_EQ(img.pixelOfPoint(i), exact.row[i] * 2048 + exact.column[i]);
      ASSERT_EQ(img.pointRanges()[i], scan->points[i].range());
    }
  }
}

}  // namespace
}  // namespace lps
