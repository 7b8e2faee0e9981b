// VoxelNeighbourhood against brute force on random clouds, including points on cell borders.

#include <gtest/gtest.h>

#include <random>

#include "model/workflow/VoxelNeighbourhood.h"

namespace lps {
namespace {

std::vector<uint32_t> bruteForceNeighbours(const std::vector<LidarPoint>& points, uint32_t i,
                                           float radius) {
  std::vector<uint32_t> out;
  const LidarPoint& p = points[i];
  if (!p.isFinite()) return out;
  for (uint32_t j = 0; j < points.size(); ++j) {
    const LidarPoint& q = points[j];
    const float dx = p.x - q.x, dy = p.y - q.y, dz = p.z - q.z;
    if (j != i && q.isFinite() && dx * dx + dy * dy + dz * dz <= radius * radius) out.push_back(j);
  }
  return out;
}

TEST(VoxelNeighbourhood, MatchesBruteForceOnRandomClouds) {
  std::mt19937 rng(7);
  for (float radius : {0.1f, 0.35f, 1.0f}) {
    std::uniform_real_distribution<float> coord(-2.f, 2.f);
    std::vector<LidarPoint> points;
    for (int i = 0; i < 600; ++i) points.push_back({coord(rng), coord(rng), coord(rng), 0.f});
    // Points exactly on cell borders and at exactly the radius from each other.
    points.push_back({0.f, 0.f, 0.f, 0.f});
    points.push_back({radius, 0.f, 0.f, 0.f});
    points.push_back({-radius, 0.f, 0.f, 0.f});
    points.push_back({std::nanf(""), 0.f, 0.f, 0.f});
    const VoxelNeighbourhood grid(points, radius);
    for (uint32_t i = 0; i < points.size(); ++i) {
      ASSERT_EQ(grid.neighbours(i), bruteForceNeighbours(points, i, radius))
          << "point " << i << " radius " << radius;
    }
  }
}

TEST(VoxelNeighbourhood, StopsWhenTheVisitorSaysSo) {
  std::vector<LidarPoint> points(10, LidarPoint{1.f, 1.f, 1.f, 0.f});
  const VoxelNeighbourhood grid(points, 0.5f);
  int visits = 0;
  grid.forEachNeighbour(0, [&](uint32_t) { return ++visits < 3; });
  EXPECT_EQ(visits, 3);
  EXPECT_EQ(grid.neighbours(0).size(), 9u);
}

}  // namespace
}  // namespace lps
