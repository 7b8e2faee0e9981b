#pragma once
// Procedural, seeded street scenes for the simulator, modelled on the drives of KITTI: a main
// street along +x of one of three kinds (a narrow residential street with cars parked on both
// sides, a wider avenue with street trees, a country road between fields and woods), crossing
// streets with zebra crossings, blocks of lots (houses with front gardens, hedges and fences,
// town-centre buildings, car parks, fields, woodland), ground with grade, cross-fall, raised
// sidewalks and uneven verges, street furniture, and things (parked and moving vehicles,
// pedestrians, cyclists) with instance ids that stay the same for the whole sequence.

#include <cstdint>

#include "model/core/ChainedSetter.h"
#include "model/simulation/SimulatedScene.h"

namespace lps {

enum class StreetKind { kAny, kResidential, kAvenue, kCountryRoad };

struct StreetSceneOptions {
  StreetKind kind = StreetKind::kAny;  // kAny: drawn from the seed
  double route_length = 20.0;          // metres the ego drives in the sequence
  double margin = 95.0;                // scene extent beyond the route (sensor range is 80 m)
  double ego_speed = 8.0;              // m/s, to place traffic that travels with the ego
  int moving_cars = 4;
  int pedestrians = 8;
  int bicyclists = 2;
  int motorcyclists = 1;

  LPS_SETTER(streetKind, kind)
  LPS_SETTER(routeLength, route_length)
  LPS_SETTER(setMargin, margin)
  LPS_SETTER(egoSpeed, ego_speed)
  LPS_SETTER(movingCars, moving_cars)
  LPS_SETTER(setPedestrians, pedestrians)
  LPS_SETTER(setBicyclists, bicyclists)
  LPS_SETTER(setMotorcyclists, motorcyclists)
};

// Same seed and options, same scene. The ego starts at x = 0 in the right-hand lane, heading +x.
SimulatedScene generateStreetScene(uint64_t seed, const StreetSceneOptions& options = {});

}  // namespace lps
