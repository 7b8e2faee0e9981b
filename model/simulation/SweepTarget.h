#pragma once
// What a simulated sweep casts its rays into. Static solids and the ground are one ray caster
// built once per scene; things that move are cast against the scene as it is at the moment each
// laser fires, so that a car passing the sensor is drawn where it was when the beam reached it
// (a real spinning LiDAR shows the same skew), not frozen at the scan's time stamp.

#include <memory>
#include <vector>

#include "model/simulation/RayCaster.h"
#include "model/simulation/SimulatedScene.h"

namespace lps {

class SweepTarget {
 public:
  virtual ~SweepTarget() = default;
  // Nearest hit of a ray fired `dt` seconds after the sensor faced forward (the scan's time).
  virtual bool cast(const SceneRay& ray, double min_distance, double max_distance, double dt,
                    RayHit& hit) const = 0;
  virtual double groundHeight(double x, double y) const = 0;
};

// A scene that does not move during the sweep.
class StaticSweepTarget : public SweepTarget {
 public:
  explicit StaticSweepTarget(const RayCaster& caster) : caster_(caster) {}
  bool cast(const SceneRay& ray, double min_distance, double max_distance, double,
            RayHit& hit) const override {
    return caster_.cast(ray, min_distance, max_distance, hit);
  }
  double groundHeight(double x, double y) const override { return caster_.groundHeight(x, y); }

 private:
  const RayCaster& caster_;
};

// Static solids and ground from `static_caster`; the scene's things at `time` + dt, with dt
// quantised into `slices` equal steps over one sweep of `period` seconds.
class MovingSceneTarget : public SweepTarget {
 public:
  MovingSceneTarget(const RayCaster& static_caster, const SimulatedScene& scene, double time,
                    double period, int slices);
  bool cast(const SceneRay& ray, double min_distance, double max_distance, double dt,
            RayHit& hit) const override;
  double groundHeight(double x, double y) const override {
    return static_caster_.groundHeight(x, y);
  }

 private:
  const RayCaster& static_caster_;
  double period_ = 0.1;
  std::vector<std::unique_ptr<RayCaster>> slices_;  // things only, no ground
};

}  // namespace lps
