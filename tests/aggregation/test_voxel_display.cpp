// The display subset of an aggregate: a hand-worked grid, and a brute-force check that every
// finite point sits in exactly one voxel and a selection expands to the whole voxel.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <tuple>

#include "model/aggregation/VoxelDisplaySubset.h"

namespace lps {
namespace {

TEST(VoxelDisplaySubset, HandWorkedGrid) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<Eigen::Vector3f> points = {
      {0.05f, 0.05f, 0.05f},  // 0: voxel (0,0,0)
      {0.30f, 0.00f, 0.00f},  // 1: voxel (1,0,0)
      {0.15f, 0.19f, 0.01f},  // 2: voxel (0,0,0)
      {nan, 0.f, 0.f},        // 3: no voxel
      {-0.05f, 0.f, 0.f},     // 4: voxel (-1,0,0)
      {0.39f, 0.1f, 0.1f},    // 5: voxel (1,0,0)
  };
  const auto subset = VoxelDisplaySubset::build(points, VoxelDisplayOptions().voxelSize(0.2f));
  EXPECT_EQ(subset.voxelCount(), 3u);
  EXPECT_EQ(subset.displayPoints(), (std::vector<uint32_t>{0, 1, 4}));
  EXPECT_EQ(subset.voxelMembers(0), (std::vector<uint32_t>{0, 2}));
  EXPECT_EQ(subset.voxelMembers(1), (std::vector<uint32_t>{1, 5}));
  EXPECT_EQ(subset.expand({1}), (std::vector<uint32_t>{1, 5}));
  EXPECT_EQ(subset.expand({2, 0, 2, 7}), (std::vector<uint32_t>{0, 2, 4}));
  EXPECT_TRUE(subset.expand({}).empty());
}

TEST(VoxelDisplaySubset, EveryPointInTheVoxelOfItsCellMatchesBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coord(-3.f, 3.f);
  std::vector<Eigen::Vector3f> points(20000);
  for (auto& p : points) p = {coord(rng), coord(rng), coord(rng) * 0.2f};
  const float size = 0.25f;
  const auto subset = VoxelDisplaySubset::build(points, VoxelDisplayOptions().voxelSize(size));

  // Brute force: the cell of each point and the lowest index per cell.
  using Cell = std::tuple<int, int, int>;
  auto cell_of = [&](const Eigen::Vector3f& p) {
    return Cell{static_cast<int>(std::floor(p.x() / size)),
                static_cast<int>(std::floor(p.y() / size)),
                static_cast<int>(std::floor(p.z() / size))};
  };
  std::map<Cell, std::vector<uint32_t>> cells;
  for (uint32_t i = 0; i < points.size(); ++i) cells[cell_of(points[i])].push_back(i);
  ASSERT_EQ(subset.voxelCount(), cells.size());

  std::vector<int> seen(points.size(), 0);
  const auto& shown = subset.displayPoints();
  for (std::size_t v = 0; v < subset.voxelCount(); ++v) {
    const auto members = subset.voxelMembers(v);
    EXPECT_EQ(members, cells.at(cell_of(points[shown[v]])));
    EXPECT_EQ(shown[v], members.front());
    for (uint32_t m : members) ++seen[m];
  }
  for (int count : seen) ASSERT_EQ(count, 1);
  EXPECT_TRUE(std::is_sorted(shown.begin(), shown.end()));

  // A selection of display points expands to every point of their cells.
  const std::vector<uint32_t> picked = {3, 10, 200};
  std::vector<uint32_t> expected;
  for (uint32_t v : picked) {
    const auto& c = cells.at(cell_of(points[shown[v]]));
    expected.insert(expected.end(), c.begin(), c.end());
  }
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(subset.expand(picked), expected);
}

}  // namespace
}  // namespace lps
