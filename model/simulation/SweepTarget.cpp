#include "model/simulation/SweepTarget.h"

#include <algorithm>
#include <cmath>

namespace lps {

MovingSceneTarget::MovingSceneTarget(const RayCaster& static_caster, const SimulatedScene& scene,
                                     double time, double period, int slices)
    : static_caster_(static_caster), period_(period) {
  slices = std::max(1, slices);
  slices_.reserve(static_cast<std::size_t>(slices));
  for (int k = 0; k < slices; ++k) {
    // Slice k covers dt in [-period/2 + k * period/slices, ...): its middle is the moment used.
    const double dt = ((k + 0.5) / slices - 0.5) * period;
    slices_.push_back(std::make_unique<RayCaster>(scene.thingsAt(time + dt), nullptr));
  }
}

bool MovingSceneTarget::cast(const SceneRay& ray, double min_distance, double max_distance,
                             double dt, RayHit& hit) const {
  const int count = static_cast<int>(slices_.size());
  const int k =
      std::clamp(static_cast<int>(std::floor((dt / period_ + 0.5) * count)), 0, count - 1);
  bool found = static_caster_.cast(ray, min_distance, max_distance, hit);
  RayHit thing;
  const double limit = found ? hit.distance : max_distance;
  if (slices_[static_cast<std::size_t>(k)]->cast(ray, min_distance, limit, thing)) {
    hit = thing;
    found = true;
  }
  return found;
}

}  // namespace lps
