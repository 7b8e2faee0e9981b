#pragma once
// Parts of the things in a simulated scene, each in its own frame: x forward, y left, z up,
// origin on the ground below the centre. Shapes are built from a few solids so that the point
// clouds look like the real classes (rounded car bodies with glass cabins and wheels, people
// with legs, torso, arms and head), not like bare boxes.

#include <cstdint>
#include <vector>

#include "model/simulation/ScenePrimitive.h"
#include "model/simulation/SimRandom.h"

namespace lps {

// Reflectivity of one object of this material (material mean plus the spread between objects).
float drawReflectivity(Material material, SimRandom& rng);

enum class CarBody { kSedan, kHatchback, kSuv, kVan };
enum class LargeVehicle { kTruck, kBus, kTrailer };

std::vector<ScenePrimitive> carParts(CarBody body, uint32_t label, SimRandom& rng);
std::vector<ScenePrimitive> largeVehicleParts(LargeVehicle kind, uint32_t label, SimRandom& rng);
std::vector<ScenePrimitive> bicycleParts(uint32_t label, SimRandom& rng);
std::vector<ScenePrimitive> motorcycleParts(uint32_t label, SimRandom& rng);
// `stride` in [-1, 1] places the legs apart as in a walking step.
std::vector<ScenePrimitive> personParts(uint32_t label, double stride, SimRandom& rng);
// A rider sitting on a bicycle (saddle ~0.9 m) or a motorcycle (seat ~0.8 m, further back).
std::vector<ScenePrimitive> riderParts(bool on_motorcycle, uint32_t label, SimRandom& rng);

// Length of a thing along its x axis, for spacing parked rows.
double partsLength(const std::vector<ScenePrimitive>& parts);

}  // namespace lps
