// Object clusters against a brute-force connectivity over all point pairs, on touching and
// separated boxes, and the thing-recall scoring on a hand-worked example.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numeric>
#include <random>

#include "model/assist/ClusterScore.h"
#include "model/assist/GroundSegmentation.h"
#include "model/assist/ObjectClusters.h"
#include "model/io/SemanticKittiDataset.h"
#include "tests/assist/HandMadeGround.h"
#include "tests/support/KittiSchema.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

// Same partition up to renaming: a <-> b is a bijection, 0 only with 0.
bool samePartition(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b) {
  if (a.size() != b.size()) return false;
  std::map<uint32_t, uint32_t> ab, ba;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if ((a[i] == 0) != (b[i] == 0)) return false;
    if (ab.emplace(a[i], b[i]).first->second != b[i]) return false;
    if (ba.emplace(b[i], a[i]).first->second != a[i]) return false;
  }
  return true;
}

// Brute force: two points connect when their voxels are at most `reach` apart on every axis,
// `reach` 2 when either point lies beyond `wide_from` (horizontal range), else 1.
std::vector<uint32_t> bruteForceClusters(const Scan& scan, float voxel, float wide_from,
                                         int min_points) {
  const std::size_t n = scan.size();
  std::vector<uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  const auto find = [&](uint32_t a) {
    while (parent[a] != a) a = parent[a];
    return a;
  };
  const auto cell = [&](float v) { return static_cast<long>(std::floor(v / voxel)); };
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const LidarPoint &p = scan.points[i], &q = scan.points[j];
      const bool wide = std::hypot(p.x, p.y) > wide_from || std::hypot(q.x, q.y) > wide_from;
      const long reach = wide ? 2 : 1;
      if (std::labs(cell(p.x) - cell(q.x)) <= reach && std::labs(cell(p.y) - cell(q.y)) <= reach &&
          std::labs(cell(p.z) - cell(q.z)) <= reach) {
        parent[find(i)] = find(j);
      }
    }
  }
  std::map<uint32_t, uint32_t> size;
  for (std::size_t i = 0; i < n; ++i) ++size[find(i)];
  std::vector<uint32_t> out(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (static_cast<int>(size[find(i)]) >= min_points) out[i] = find(i) + 1;
  }
  return out;
}

TEST(ObjectClusters, SeparatedBoxesAreTwoClustersAndTouchingBoxesOne) {
  for (float gap : {1.f, 0.f}) {
    test::TaggedScene scene;
    test::addBox(scene, 5.f, 0.f, -1.f, 6.f, 1.f, 0.f);
    test::addBox(scene, 6.f + gap, 0.f, -1.f, 7.f + gap, 1.f, 0.5f);
    const ObjectClusters c = clusterObjects(scene.scan, {});
    EXPECT_EQ(c.count, gap > 0 ? 2u : 1u) << "gap " << gap;
    EXPECT_TRUE(samePartition(c.cluster_of_point, bruteForceClusters(scene.scan, 0.2f, 30.f, 10)));
    uint32_t total = 0;
    for (uint32_t s : c.sizes) total += s;
    EXPECT_EQ(total, scene.scan.size());
  }
}

TEST(ObjectClusters, MatchesBruteForceOnScatteredPointsNearAndFar) {
  test::TaggedScene scene;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  for (float cx : {4.f, 12.f, 35.f, 45.f}) {  // two groups beyond the wide range
    for (int k = 0; k < 150; ++k) test::addPoint(scene, cx + 2 * u(rng), 3 * u(rng), u(rng), false);
  }
  for (float voxel : {0.2f, 0.35f}) {
    const ObjectClusters c =
        clusterObjects(scene.scan, {}, ObjectClusterOptions().voxelSize(voxel).minClusterPoints(3));
    EXPECT_TRUE(samePartition(c.cluster_of_point, bruteForceClusters(scene.scan, voxel, 30.f, 3)))
        << "voxel " << voxel;
  }
}

TEST(ObjectClusters, FarScanLinesStillJoinAndGroundIsLeftOut) {
  test::TaggedScene scene;
  // Rows 0.4 m apart, two voxels: near they stay apart, far (reach two) they join.
  for (float x : {10.f, 40.f}) {
    for (int row = 0; row < 4; ++row) {
      for (float y = 0.f; y < 2.f; y += 0.05f)
        test::addPoint(scene, x, y, -0.9f + 0.4f * row, false);
    }
  }
  std::vector<uint8_t> ground(scene.scan.size(), 0);
  ground[0] = 1;
  const ObjectClusters c = clusterObjects(scene.scan, ground);
  EXPECT_EQ(c.count, 5u);  // four rows near, one object far
  EXPECT_EQ(c.cluster_of_point[0], 0u);
  EXPECT_EQ(c.cluster_of_point.back(), c.cluster_of_point[scene.scan.size() - 100]);
}

TEST(ObjectClusters, SmallGroupsAreNoise) {
  test::TaggedScene scene;
  for (int k = 0; k < 5; ++k) test::addPoint(scene, 10.f + 0.05f * k, 0.f, 0.f, false);
  EXPECT_EQ(clusterObjects(scene.scan, {}).count, 0u);
  EXPECT_EQ(clusterObjects(scene.scan, {}, ObjectClusterOptions().minClusterPoints(5)).count, 1u);
}

TEST(ClusterScore, RecoveredSplitAndMergedInstancesOnAHandWorkedExample) {
  // car 1: 60 points, all in cluster 1 (recovered). car 2: 60 points over clusters 2 and 3 in
  // halves (split). person 5: 60 points in cluster 4 together with 100 building points
  // (merged). car 3: 10 points, too small to count.
  std::vector<uint32_t> labels, clusters;
  const auto add = [&](uint32_t semantic, uint32_t id, uint32_t cluster, int n) {
    for (int k = 0; k < n; ++k) {
      labels.push_back(PanopticLabels::compose(semantic, id));
      clusters.push_back(cluster);
    }
  };
  add(10, 1, 1, 60);
  add(10, 2, 2, 30);
  add(10, 2, 3, 30);
  add(30, 5, 4, 60);
  add(50, 0, 4, 100);
  add(252, 3, 5, 10);  // moving car: counts as car
  auto s = scoreClusters(clusters, PanopticLabels(labels), test::kittiSchema());
  ASSERT_TRUE(s) << s.message();
  EXPECT_EQ(s->all.instances, 3u);
  EXPECT_EQ(s->all.recovered, 1u);
  EXPECT_EQ(s->all.over_segmented, 1u);
  EXPECT_EQ(s->all.under_segmented, 1u);
  const auto& car = s->classes[0];
  EXPECT_EQ(car.name, "car");
  EXPECT_EQ(car.instances, 2u);
  EXPECT_DOUBLE_EQ(car.recall(), 0.5);
  EXPECT_FALSE(scoreClusters({1}, PanopticLabels(labels), test::kittiSchema()));
}

TEST(ObjectClustersRealData, RecoverMostCarsOfTheLabelledScans) {
  LPS_REQUIRE_SHARED_DATA();
  auto dataset = SemanticKittiDataset::open(test::sharedData("semantickitti"), {"00"});
  ASSERT_TRUE(dataset) << dataset.message();
  ClusterScore total;
  for (const ScanEntry& e : dataset->allScans()) {
    auto scan = SemanticKittiDataset::loadScan(e);
    ASSERT_TRUE(scan) << scan.message();
    auto labels = SemanticKittiDataset::loadLabels(e, scan->size());
    ASSERT_TRUE(labels) << labels.message();
    const ObjectClusters c = clusterObjects(*scan, segmentGround(*scan).is_ground);
    total += *scoreClusters(c.cluster_of_point, *labels, test::kittiSchema());
  }
  ASSERT_GT(total.classes[0].instances, 0u);
  EXPECT_GE(total.classes[0].recall(), 0.8);  // the goal for cars
}

}  // namespace
}  // namespace lps
