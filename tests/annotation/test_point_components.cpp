// Connected components by voxel hash against a brute-force O(n^2) union-find, and the document's
// connectivity split against the same brute force.

#include <gtest/gtest.h>

#include <map>
#include <numeric>
#include <random>
#include <set>

#include "model/annotation/AnnotationDocument.h"
#include "model/annotation/InstanceIds.h"
#include "model/annotation/PointComponents.h"
#include "tests/annotation/AnnotationFixtures.h"

namespace lps {
namespace {

// Independent reference: compare every pair, merge with a plain union-find (no path tricks).
std::vector<uint32_t> bruteForceRoots(const std::vector<LidarPoint>& points,
                                      const std::vector<uint32_t>& subset, float distance) {
  std::vector<uint32_t> parent(subset.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x];
    return x;
  };
  for (std::size_t i = 0; i < subset.size(); ++i) {
    for (std::size_t j = i + 1; j < subset.size(); ++j) {
      const LidarPoint& a = points[subset[i]];
      const LidarPoint& b = points[subset[j]];
      const double d = std::sqrt(double(a.x - b.x) * (a.x - b.x) + double(a.y - b.y) * (a.y - b.y) +
                                 double(a.z - b.z) * (a.z - b.z));
      if (d <= distance) parent[root(i)] = root(j);
    }
  }
  std::vector<uint32_t> roots(subset.size());
  for (std::size_t i = 0; i < subset.size(); ++i) roots[i] = root(i);
  return roots;
}

// Same partition: equal labels exactly where the reference has equal roots.
void expectSamePartition(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b) {
  ASSERT_EQ(a.size(), b.size());
  std::map<uint32_t, uint32_t> a_to_b, b_to_a;
  for (std::size_t i = 0; i < a.size(); ++i) {
    auto [ia, new_a] = a_to_b.emplace(a[i], b[i]);
    auto [ib, new_b] = b_to_a.emplace(b[i], a[i]);
    ASSERT_EQ(ia->second, b[i]) << "element " << i;
    ASSERT_EQ(ib->second, a[i]) << "element " << i;
  }
}

std::vector<LidarPoint> randomCloud(std::mt19937& rng, std::size_t n, float extent) {
  std::uniform_real_distribution<float> u(-extent, extent);
  std::vector<LidarPoint> points(n);
  for (auto& p : points) p = {u(rng), u(rng), u(rng) * 0.3f, 0.f};
  return points;
}

TEST(PointComponents, MatchesBruteForceOnRandomClouds) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 30; ++trial) {
    const auto points = randomCloud(rng, 500, 6.f);
    std::vector<uint32_t> subset;
    for (uint32_t i = 0; i < points.size(); ++i) {
      if (rng() % 3 != 0) subset.push_back(i);
    }
    const float distance = 0.3f + 0.05f * (trial % 12);
    const PointComponents parts = connectedComponents(points, subset, distance);
    const auto reference = bruteForceRoots(points, subset, distance);
    expectSamePartition(parts.component_of, reference);
    EXPECT_EQ(parts.count, std::set<uint32_t>(reference.begin(), reference.end()).size());
    // Sizes are consistent and ordered largest first.
    std::vector<uint32_t> counted(parts.count, 0);
    for (uint32_t c : parts.component_of) ++counted[c];
    EXPECT_EQ(counted, parts.sizes);
    EXPECT_TRUE(std::is_sorted(parts.sizes.rbegin(), parts.sizes.rend()));
  }
}

TEST(PointComponents, NegativeCoordinatesAndCellBordersAreHandled) {
  // Points 0.9 apart straddling cell borders at -1, 0 and 1 (cell size 1): one chain.
  std::vector<LidarPoint> points = {{-1.45f, 0, 0, 0}, {-0.55f, 0, 0, 0}, {0.35f, 0, 0, 0},
                                    {1.25f, 0, 0, 0},  {3.0f, 0, 0, 0},   {0.35f, 0.95f, -0.1f, 0}};
  const PointComponents parts = connectedComponents(points, {0, 1, 2, 3, 4, 5}, 1.0f);
  EXPECT_EQ(parts.count, 2u);
  EXPECT_EQ(parts.component_of, (std::vector<uint32_t>{0, 0, 0, 0, 1, 0}));
  EXPECT_EQ(parts.sizes, (std::vector<uint32_t>{5, 1}));
}

TEST(PointComponents, NonFinitePointsStandAlone) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<LidarPoint> points = {{0, 0, 0, 0}, {nan, 0, 0, 0}, {0.1f, 0, 0, 0}};
  const PointComponents parts = connectedComponents(points, {0, 1, 2}, 1.0f);
  EXPECT_EQ(parts.count, 2u);
  EXPECT_EQ(parts.component_of, (std::vector<uint32_t>{0, 1, 0}));
}

TEST(PointComponents, DocumentSplitMatchesBruteForceAndKeepsIdsUnique) {
  std::mt19937 rng(11);
  const std::size_t n = 300;
  auto scan = std::make_shared<Scan>();
  scan->points = randomCloud(rng, n, 5.f);
  // Car 7 is every other point, car 3 and a person 7 the rest.
  PanopticLabels labels(n);
  for (std::size_t i = 0; i < n; ++i) {
    labels.set(i, i % 2 == 0 ? 10 : (i % 4 == 1 ? 10 : 30), i % 2 == 0 ? 7 : (i % 4 == 1 ? 3 : 7));
  }
  auto doc = AnnotationDocument::create(scan, labels, test::kittiSchema(), "");
  ASSERT_TRUE(doc);
  const InstanceRef car7{10, 7};
  const auto members = instanceMembers(doc->labels(), car7);
  const float distance = 0.6f;
  const auto reference = bruteForceRoots(scan->points, members, distance);
  const std::size_t reference_parts = std::set<uint32_t>(reference.begin(), reference.end()).size();
  ASSERT_GT(reference_parts, 2u) << "test cloud should fall apart";

  auto ids = doc->splitInstanceByConnectivity(car7, distance);
  ASSERT_TRUE(ids) << ids.message();
  EXPECT_EQ(ids->size(), reference_parts - 1);
  std::vector<uint32_t> new_ids;
  for (uint32_t p : members) new_ids.push_back(doc->labels().instance(p));
  expectSamePartition(new_ids, reference);
  for (uint32_t id : *ids) {
    EXPECT_NE(id, 3u);
    EXPECT_NE(id, 7u);
    EXPECT_GT(id, 7u) << "fresh ids come after the largest in use";
  }
  // Person 7 lives in another id space and is untouched.
  for (std::size_t i = 0; i < n; ++i) {
    if (labels.semantic(i) == 30) {
      EXPECT_EQ(doc->labels().raw(i), labels.raw(i));
    }
  }
  // Every (space, id) pair of the car space is now one connected part.
  for (const auto& s : listInstances(doc->labels())) {
    if (s.ref.semantic != 10 || s.ref.id == 3) continue;
    const auto part = instanceMembers(doc->labels(), s.ref);
    EXPECT_EQ(connectedComponents(scan->points, part, distance).count, 1u) << s.ref.id;
  }
}

}  // namespace
}  // namespace lps
