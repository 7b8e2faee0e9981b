#include "model/simulation/SimulatedScene.h"

#include <cmath>

namespace lps {

Eigen::Vector3d SceneThing::positionAt(double time) const {
  return position + speed * time * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
}

std::vector<ScenePrimitive> SimulatedScene::primitivesAt(double time) const {
  std::vector<ScenePrimitive> all = static_parts;
  for (const SceneThing& thing : things) {
    const Eigen::Vector3d at = thing.positionAt(time);
    for (const ScenePrimitive& part : thing.parts)
      all.push_back(part.transformed(thing.heading, at));
  }
  return all;
}

}  // namespace lps
