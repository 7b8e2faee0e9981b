#pragma once
// Exact first-hit ray casting against scene solids and the ground (flat, or a GroundRelief). A
// uniform grid over the ground plane lists the solids whose footprint touches each cell; a ray
// walks the cells it crosses in order (2D DDA) and stops as soon as the nearest hit lies inside the
// current cell.

#include <array>
#include <cstdint>
#include <vector>

#include "model/core/ChainedSetter.h"
#include "model/simulation/GroundMap.h"
#include "model/simulation/GroundRelief.h"
#include "model/simulation/ScenePrimitive.h"

namespace lps {

struct RayCasterOptions {
  double cell_size = 2.0;  // metres; 1-4 m all work, 2 m is fastest on street scenes
  LPS_SETTER(cellSize, cell_size)
};

class RayCaster {
 public:
  // `ground` may be null: then there is no ground. Without `relief` the ground is z = 0. Both
  // must outlive the caster.
  RayCaster(std::vector<ScenePrimitive> primitives, const GroundMap* ground,
            const RayCasterOptions& options = {}, const GroundRelief* relief = nullptr);

  // Height of the ground below (x, y); 0 without ground or relief.
  double groundHeight(double x, double y) const;

  // Nearest surface along the ray within (min_distance, max_distance).
  bool cast(const SceneRay& ray, double min_distance, double max_distance, RayHit& hit) const;

  // Same answer by testing every solid; for tests.
  bool castBruteForce(const SceneRay& ray, double min_distance, double max_distance,
                      RayHit& hit) const;

  const std::vector<ScenePrimitive>& primitives() const { return primitives_; }

 private:
  bool groundHit(const SceneRay& ray, double min_distance, double max_distance, RayHit& hit) const;
  void fillHit(const ScenePrimitive& p, double distance, const Eigen::Vector3d& normal,
               RayHit& hit) const;

  std::vector<ScenePrimitive> primitives_;
  std::vector<std::array<double, 2>> yaw_trig_;  // cos and sin of each primitive's yaw
  void fillGroundHit(const SceneRay& ray, double distance, RayHit& hit) const;
  bool groundDistance(const SceneRay& ray, double min_distance, double max_distance,
                      double& distance) const;

  const GroundMap* ground_ = nullptr;
  const GroundRelief* relief_ = nullptr;
  double cell_ = 2.0;
  double min_x_ = 0.0, min_y_ = 0.0;
  int columns_ = 0, rows_ = 0;
  std::vector<uint32_t> cell_start_;  // CSR offsets, columns_ * rows_ + 1
  std::vector<uint32_t> cell_items_;
  std::vector<float> cell_top_;  // highest z of any solid in the cell
  uint64_t build_id_ = 0;        // tells the per-thread "already tested" marks apart
};

}  // namespace lps
