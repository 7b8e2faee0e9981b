#pragma once
// A procedural scene: static solids, the ground raster and its relief, and the things (vehicles,
// people) with their instance ids and, for moving ones, a straight-line motion.

#include <cstdint>
#include <vector>

#include "model/simulation/GroundMap.h"
#include "model/simulation/GroundRelief.h"
#include "model/simulation/ScenePrimitive.h"

namespace lps {

// One thing instance: its parts in its own frame (x forward, z up, origin on the ground) and
// where it is at time 0. The label of every part carries the thing's semantic id and instance.
struct SceneThing {
  uint32_t label = 0;
  std::vector<ScenePrimitive> parts;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double heading = 0.0;  // radians
  double speed = 0.0;    // m/s along the heading; 0 = parked / standing

  Eigen::Vector3d positionAt(double time) const;
};

struct SimulatedScene {
  std::vector<ScenePrimitive> static_parts;  // already standing on the relief
  std::vector<SceneThing> things;            // positions relative to the ground below them
  GroundMap ground;
  GroundRelief relief;
  // Where the ego vehicle starts and drives (the road's lane centre).
  Eigen::Vector3d ego_start = Eigen::Vector3d::Zero();
  double ego_heading = 0.0;

  // The things' solids at `time` seconds, moved along their motion onto the ground there.
  std::vector<ScenePrimitive> thingsAt(double time) const;
  // Every solid at `time` seconds.
  std::vector<ScenePrimitive> primitivesAt(double time) const;
};

}  // namespace lps
