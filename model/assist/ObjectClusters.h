#pragma once
// Object candidates of one scan: the non-ground points grouped by Euclidean connectivity on a
// voxel grid. Two occupied voxels that touch (share a face, edge or corner) join one cluster,
// so points about one voxel apart connect; far from the sensor, where the beams spread, the
// neighbourhood widens so that a car at 40 m does not fall apart into its scan lines.

#include <cstdint>
#include <vector>

#include "model/core/ChainedSetter.h"
#include "model/core/Scan.h"

namespace lps {

struct ObjectClusterOptions {
  float voxel_size = 0.2f;  // metres
  // Beyond this range (metres, horizontal) voxels also reach their second neighbours.
  float wide_from_range = 30.f;
  int min_cluster_points = 10;  // smaller groups are noise: cluster 0
  LPS_SETTER(voxelSize, voxel_size)
  LPS_SETTER(wideFromRange, wide_from_range)
  LPS_SETTER(minClusterPoints, min_cluster_points)
};

struct ObjectClusters {
  // Per point: 1..count for points of a cluster, 0 for ground, non-finite and noise points.
  std::vector<uint32_t> cluster_of_point;
  uint32_t count = 0;
  std::vector<uint32_t> sizes;  // points per cluster, index = id - 1
};

// `is_ground` (per point, 1 = ground) may be empty: then every point is clustered.
ObjectClusters clusterObjects(const Scan& scan, const std::vector<uint8_t>& is_ground,
                              const ObjectClusterOptions& options = {});

}  // namespace lps
