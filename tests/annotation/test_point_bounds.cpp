// The bounds the camera frames an instance by and the instance boxes are drawn from: finite points
// only, checked by hand and against a brute-force min / max.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "model/annotation/InstanceIds.h"
#include "model/annotation/PointBounds.h"
#include "model/viewing/InstanceBoxes.h"
#include "tests/annotation/AnnotationFixtures.h"

namespace lps {
namespace {

using test::L;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

TEST(PointBounds, HandWorkedBoxOverFinitePointsOnly) {
  const Scan scan = test::scanOfPoints(
      {{1, 2, 3, 0}, {kNaN, 0, 0, 0}, {-1, 5, 0, 0}, {0, 0, kNaN, 0}, {100, 100, 100, kNaN}});
  const PointBounds b = pointBounds(scan, {0, 1, 2, 3, 4, 77});
  EXPECT_EQ(b.points, 2u);
  EXPECT_EQ(b.min, (std::array<float, 3>{-1, 2, 0}));
  EXPECT_EQ(b.max, (std::array<float, 3>{1, 5, 3}));
  EXPECT_EQ(b.centre(), (std::array<double, 3>{0, 3.5, 1.5}));
  EXPECT_DOUBLE_EQ(b.largestExtent(), 3.0);
  EXPECT_TRUE(pointBounds(scan, {1, 3, 4}).empty());
  EXPECT_TRUE(pointBounds(scan, {}).empty());
}

TEST(PointBounds, MatchesBruteForceMinMaxOnRandomPointsWithNaNs) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coord(-50.f, 50.f);
  std::vector<LidarPoint> points(500);
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i] = {coord(rng), coord(rng), coord(rng), 0.5f};
    if (i % 7 == 3) points[i].y = kNaN;
  }
  const Scan scan = test::scanOfPoints(points);
  std::vector<uint32_t> chosen;
  for (uint32_t i = 0; i < points.size(); i += 3) chosen.push_back(i);
  const PointBounds b = pointBounds(scan, chosen);
  float lo[3] = {1e9f, 1e9f, 1e9f}, hi[3] = {-1e9f, -1e9f, -1e9f};
  std::size_t finite = 0;
  for (uint32_t i : chosen) {
    const LidarPoint& p = points[i];
    if (std::isnan(p.y)) continue;
    ++finite;
    const float v[3] = {p.x, p.y, p.z};
    for (int a = 0; a < 3; ++a) {
      if (v[a] < lo[a]) lo[a] = v[a];
      if (v[a] > hi[a]) hi[a] = v[a];
    }
  }
  EXPECT_EQ(b.points, finite);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(b.min[a], lo[a]);
    EXPECT_EQ(b.max[a], hi[a]);
  }
}

// The 3D view's box of an instance and the bounds its Frame button uses are the same box, NaN
// points left out of both.
TEST(PointBounds, EqualTheInstanceBoxesOfAScanWithNaNPoints) {
  const Scan scan = test::scanOfPoints({{0, 0, 0, 0},
                                        {2, -1, 1, 0},
                                        {kNaN, kNaN, kNaN, 0},
                                        {5, 5, 5, 0},
                                        {6, 4, kNaN, 0},
                                        {7, 7, 2, 0}});
  const PanopticLabels labels(
      std::vector<uint32_t>{L(10, 1), L(10, 1), L(10, 1), L(30, 2), L(30, 2), L(30, 2)});
  const auto boxes = instanceBoxes(scan, labels, test::kittiSchema());
  ASSERT_EQ(boxes.size(), 2u);
  for (const InstanceBox& box : boxes) {
    const PointBounds b = pointBounds(scan, instanceMembers(labels, {box.semantic, box.instance}));
    EXPECT_EQ(b.min, box.min);
    EXPECT_EQ(b.max, box.max);
    EXPECT_EQ(b.points, box.points);
    EXPECT_EQ(b.points, 2u);
  }
}

}  // namespace
}  // namespace lps
