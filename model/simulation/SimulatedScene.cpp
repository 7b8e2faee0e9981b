#include "model/simulation/SimulatedScene.h"

#include <cmath>

namespace lps {

Eigen::Vector3d SceneThing::positionAt(double time) const {
  return position + speed * time * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
}

std::vector<ScenePrimitive> SimulatedScene::thingsAt(double time) const {
  std::vector<ScenePrimitive> all;
  for (const SceneThing& thing : things) {
    Eigen::Vector3d at = thing.positionAt(time);
    at.z() += relief.height(at.x(), at.y());
    for (const ScenePrimitive& part : thing.parts)
      all.push_back(part.transformed(thing.heading, at));
  }
  return all;
}

std::vector<ScenePrimitive> SimulatedScene::primitivesAt(double time) const {
  std::vector<ScenePrimitive> all = static_parts;
  const std::vector<ScenePrimitive> moved = thingsAt(time);
  all.insert(all.end(), moved.begin(), moved.end());
  return all;
}

}  // namespace lps
