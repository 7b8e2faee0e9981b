// The plane of the instance panel's "split by plane": through the centroid, across the longer
// horizontal extent, on hand-worked examples.

#include <gtest/gtest.h>

#include <limits>

#include "model/annotation/InstanceIds.h"
#include "model/annotation/SplitPlane.h"
#include "tests/annotation/AnnotationFixtures.h"

namespace lps {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

TEST(CrossSplitPlane, CutsThroughTheCentroidAcrossTheLongerHorizontalExtent) {
  // x from 0 to 4 (extent 4), y from 0 to 1: normal along x, through mean x = (0 + 4 + 2) / 3.
  const Scan wide = test::scanOfPoints({{0, 0, 5, 0}, {4, 0, -5, 0}, {2, 1, 0, 0}});
  auto plane = crossSplitPlane(wide, {0, 1, 2});
  ASSERT_TRUE(plane);
  EXPECT_EQ(plane->nx, 1.f);
  EXPECT_EQ(plane->ny, 0.f);
  EXPECT_EQ(plane->nz, 0.f);
  EXPECT_FLOAT_EQ(plane->offset, -2.f);
  // y from -3 to 3 beats x from 1 to 2: normal along y, through mean y = 1 / 3.
  const Scan deep = test::scanOfPoints({{1, -3, 0, 0}, {2, 3, 0, 0}, {1.5f, 1, 0, 0}});
  plane = crossSplitPlane(deep, {0, 1, 2});
  ASSERT_TRUE(plane);
  EXPECT_EQ(plane->nx, 0.f);
  EXPECT_EQ(plane->ny, 1.f);
  EXPECT_FLOAT_EQ(plane->offset, -1.f / 3.f);
  // Equal extents: along x.
  plane = crossSplitPlane(test::scanOfPoints({{0, 0, 0, 0}, {2, 2, 0, 0}}), {0, 1});
  ASSERT_TRUE(plane);
  EXPECT_EQ(plane->nx, 1.f);
  EXPECT_FLOAT_EQ(plane->offset, -1.f);
}

TEST(CrossSplitPlane, SkipsPointsThatAreNotFiniteOrNotInTheScan) {
  const Scan scan = test::scanOfPoints({{0, 0, 0, 0}, {kNaN, 50, 0, 0}, {6, 1, 0, 0}});
  auto plane = crossSplitPlane(scan, {0, 1, 2, 99});
  ASSERT_TRUE(plane);
  EXPECT_EQ(plane->nx, 1.f);
  EXPECT_FLOAT_EQ(plane->offset, -3.f);
  EXPECT_FALSE(crossSplitPlane(scan, {1}));
  EXPECT_FALSE(crossSplitPlane(scan, {}));
}

TEST(CrossSplitPlane, SplitsADocumentInstanceIntoTwoParts) {
  // Car 1 of the twenty-point scan: x = 10, 10.2, 10.4, 20, 20.2; mean x 14.16 parts 3 | 2.
  AnnotationDocument doc = test::TwentyPointScan::document();
  const InstanceRef car{10, 1};
  auto plane = crossSplitPlane(doc.scan(), instanceMembers(doc.labels(), car));
  ASSERT_TRUE(plane);
  EXPECT_FLOAT_EQ(plane->offset, -(10 + 10.2f + 10.4f + 20 + 20.2f) / 5);
  auto fresh = doc.splitInstanceByPlane(car, *plane);
  ASSERT_TRUE(fresh) << fresh.message();
  EXPECT_EQ(instanceMembers(doc.labels(), car), (std::vector<uint32_t>{5, 6, 7}));
  EXPECT_EQ(instanceMembers(doc.labels(), {10, *fresh}), (std::vector<uint32_t>{8, 9}));
}

}  // namespace
}  // namespace lps
