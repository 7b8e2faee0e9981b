// The things of a street scene: parked vehicles, traffic queues, cyclists and pedestrians, each
// with its own instance id. Every sequence gets at least one of each thing class near the route.

#include <algorithm>
#include <cmath>

#include "model/core/PanopticLabels.h"
#include "model/simulation/street/StreetBuilder.h"

namespace lps::street {

uint32_t StreetBuilder::newLabel(uint16_t semantic) {
  return PanopticLabels::compose(semantic, next_instance_++);
}

void StreetBuilder::addThing(std::vector<ScenePrimitive> parts, uint32_t label, const V& position,
                             double heading, double speed) {
  SceneThing t;
  t.label = label;
  t.parts = std::move(parts);
  t.position = position;
  t.heading = heading;
  t.speed = speed;
  scene_.things.push_back(std::move(t));
}

CarBody StreetBuilder::randomBody() {
  const double p = rng_.uniform();
  return p < 0.4   ? CarBody::kSedan
         : p < 0.7 ? CarBody::kHatchback
         : p < 0.9 ? CarBody::kSuv
                   : CarBody::kVan;
}

double StreetBuilder::addCar(const V& position, double heading, double speed) {
  const uint32_t label = newLabel(speed > 0 ? kMovingCar : kCar);
  auto parts = carParts(randomBody(), label, rng_);
  const double length = partsLength(parts);
  addThing(std::move(parts), label, position, heading, speed);
  return length;
}

double StreetBuilder::addLarge(LargeVehicle kind, const V& position, double heading, double speed) {
  uint16_t sem = kind == LargeVehicle::kTruck ? kTruck : kOtherVehicle;
  if (speed > 0)
    sem = kind == LargeVehicle::kTruck ? kMovingTruck
          : kind == LargeVehicle::kBus ? kMovingBus
                                       : kMovingOtherVehicle;
  const uint32_t label = newLabel(sem);
  auto parts = largeVehicleParts(kind, label, rng_);
  const double length = partsLength(parts);
  addThing(std::move(parts), label, position, heading, speed);
  return length;
}

void StreetBuilder::addRider(bool motorcycle, const V& position, double heading, double speed) {
  const uint32_t vehicle = newLabel(motorcycle ? kMotorcycle : kBicycle);
  addThing(motorcycle ? motorcycleParts(vehicle, rng_) : bicycleParts(vehicle, rng_), vehicle,
           position, heading, speed);
  const uint16_t rider_sem = motorcycle ? (speed > 0 ? kMovingMotorcyclist : kMotorcyclist)
                                        : (speed > 0 ? kMovingBicyclist : kBicyclist);
  const uint32_t rider = newLabel(rider_sem);
  addThing(riderParts(motorcycle, rider, rng_), rider, position, heading, speed);
}

void StreetBuilder::addPerson(const V& position, double heading, double speed) {
  const uint32_t label = newLabel(speed > 0 ? kMovingPerson : kPerson);
  addThing(personParts(label, speed > 0 ? rng_.uniform(-1, 1) : rng_.uniform(-0.3, 0.3), rng_),
           label, position, heading, speed);
}

void StreetBuilder::placeParkedVehicles() {
  bool truck_placed = false;
  for (double s : {-1.0, 1.0}) {
    const double heading = s > 0 ? kPi : 0.0;
    // Parked close to the kerb, as people do.
    const double y = s * (curb_ - 1.0);
    for (const auto& strip : parking_[sideIndex(s)]) {
      if (strip.use != StripUse::kParking) continue;
      double x = strip.x0 + rng_.uniform(0.5, 3.0);
      while (x < strip.x1 - 5.5) {
        const double pick = rng_.uniform();
        // The one guaranteed truck stands ahead on the far side, not beside the ego.
        const bool truck_spot = s > 0 && x > o_.route_length + 12.0 && x < o_.route_length + 40.0;
        double length = 4.5;
        const V at_slot(x + 3.0, y - s * std::abs(rng_.normal(0, 0.08)), 0.0);
        if (!truck_placed && truck_spot) {
          length = addLarge(LargeVehicle::kTruck, at_slot + V(2.0, 0, 0), heading, 0.0) + 1.0;
          truck_placed = true;
        } else if (rng_.chance(0.72)) {
          // An empty space.
        } else if (pick < 0.8) {
          length = addCar(at_slot, heading + rng_.normal(0, 0.03), 0.0);
        } else if (pick < 0.83) {
          length = addLarge(rng_.chance(0.5) ? LargeVehicle::kTrailer : LargeVehicle::kTruck,
                            at_slot + V(2.5, 0, 0), heading, 0.0) +
                   1.0;
        } else if (pick < 0.87) {
          const uint32_t label = newLabel(kMotorcycle);
          addThing(motorcycleParts(label, rng_), label, at_slot - V(1.5, 0, 0),
                   heading + rng_.normal(0.3, 0.1), 0.0);
          length = 1.5;
        }
        x += length + rng_.uniform(0.6, 2.5);
      }
    }
  }
  if (!truck_placed) {
    // No parking ahead on the far side: the truck stops at the kerb there to deliver, clear of
    // the crossings and short of the trees or houses that close the street 40-75 m ahead (a
    // truck behind them would leave the sequence without one).
    const double first = o_.route_length + rng_.uniform(15.0, 35.0);
    double x = first;
    for (double step = 2.0; nearCrossing(x, 6.0) && step < 30.0; step += 2.0) {
      x = o_.route_length + 12.0 + std::fmod(first - o_.route_length - 12.0 + step, 26.0);
    }
    addLarge(LargeVehicle::kTruck, V(x, curb_ - 1.3, 0.0), kPi + rng_.normal(0, 0.02), 0.0);
  }
  if (kind_ == StreetKind::kCountryRoad) {
    // A lay-by with a car or two near the route, as on roads out of town, on a side without a
    // footpath where there is one.
    double s = rng_.chance(0.5) ? -1.0 : 1.0;
    if (sidewalk_w_[sideIndex(s)] > 0.0 && sidewalk_w_[sideIndex(-s)] <= 0.0) s = -s;
    const double x0 = rng_.uniform(0.0, o_.route_length + 20.0);
    const double y0 = s * curb_, y1 = s * (curb_ + 2.6);
    scene_.ground.paint(x0, std::min(y0, y1), x0 + 14.0, std::max(y0, y1), GroundKind::kParking);
    scene_.ground.paint(x0 + 14.0, std::min(y0, y1), x0 + 18.0, std::max(y0, y1),
                        GroundKind::kOtherGround);
    for (int i = rng_.integer(1, 2); i > 0; --i) {
      addCar(V(x0 + 3.0 + 5.5 * (i - 1), s * (curb_ + 1.3), 0.0), s > 0 ? kPi : 0.0, 0.0);
    }
  }
  // Kerbside parking along the crossing streets.
  const double sidewalk = widestSidewalk();
  for (const auto& c : crosses_) {
    for (double sx : {-1.0, 1.0}) {
      for (double sy : {-1.0, 1.0}) {
        const double x = c.x + sx * (c.half_width - 1.1);
        for (double d = curb_ + sidewalk + rng_.uniform(8, 14); d < 60.0;
             d += rng_.uniform(5.5, 9.0)) {
          if (rng_.chance(kind_ == StreetKind::kCountryRoad ? 0.1 : 0.2)) {
            addCar(V(x + rng_.normal(0, 0.08), sy * d, 0),
                   sx * sy > 0 ? kPi / 2 : -kPi / 2 + rng_.normal(0, 0.03), 0.0);
          }
        }
      }
    }
  }
  // Parked bicycles in small groups at the back of the sidewalks (or the verge), a parked
  // motorcycle.
  for (int g = 0; g < 2; ++g) {
    const double s = g % 2 == 0 ? -1.0 : 1.0;
    const int side = sideIndex(s);
    double x = rng_.uniform(-5.0, o_.route_length + 25.0);
    if (nearCrossing(x, 1.0)) x += 15.0;
    const bool on_sidewalk = sidewalk_w_[side] > 1.2;
    const double y = s * (curb_ + (on_sidewalk ? sidewalk_w_[side] - 0.8 : 1.0));
    for (int i = rng_.integer(2, 4); i > 0; --i, x += 0.65) {
      const uint32_t label = newLabel(kBicycle);
      addThing(bicycleParts(label, rng_), label, V(x, y, on_sidewalk ? curb_h_ : 0.0),
               s * kPi / 2 + rng_.normal(0, 0.05), 0.0);
    }
  }
  const double mx = rng_.uniform(o_.route_length + 5.0, o_.route_length + 30.0);
  const uint32_t label = newLabel(kMotorcycle);
  const bool kerb = sidewalk_w_[0] > 1.2;
  addThing(motorcycleParts(label, rng_), label, V(mx, -(curb_ + 0.8), kerb ? curb_h_ : 0.0),
           rng_.normal(0.4, 0.2), 0.0);
}

void StreetBuilder::placeQueue(const std::vector<Vehicle>& queue, double x, double spacing,
                               double heading, double y, double speed) {
  for (Vehicle v : queue) {
    const V at(x, y + rng_.normal(0, 0.12), 0);
    double length = 2.2;
    switch (v) {
      case Vehicle::kCar:
        length = addCar(at, heading + rng_.normal(0, 0.01), speed);
        break;
      case Vehicle::kBus:
        length = addLarge(LargeVehicle::kBus, at, heading, speed);
        break;
      case Vehicle::kTrailer:
        length = addLarge(LargeVehicle::kTrailer, at, heading, speed) + 2.0;
        break;
      case Vehicle::kTruck:
        length = addLarge(LargeVehicle::kTruck, at, heading, speed);
        break;
      case Vehicle::kMotorcyclist:
        addRider(true, at, heading, speed);
        break;
    }
    x += spacing * (length + rng_.uniform(6.0, 20.0));
  }
}

void StreetBuilder::placeTraffic() {
  const double oncoming_y =
      median_ + 0.5 * lane_w_ + (lanes_ == 2 && rng_.chance(0.5) ? lane_w_ : 0.0);
  // The oncoming queue passes the ego during the sequence; it starts with the motorcyclist(s)
  // so that they are close and seen, then cars, a bus or trailer and sometimes a truck.
  std::vector<Vehicle> oncoming(std::max(1, o_.motorcyclists), Vehicle::kMotorcyclist);
  for (int i = 0; i < (o_.moving_cars + 1) / 2; ++i) oncoming.push_back(Vehicle::kCar);
  const std::size_t large_at = std::min<std::size_t>(oncoming.size(), 2);
  oncoming.insert(oncoming.begin() + static_cast<std::ptrdiff_t>(large_at),
                  rng_.chance(0.6) ? Vehicle::kBus : Vehicle::kTrailer);
  // The sequence's truck stands ahead (placeParkedVehicles); one passing the ego is rarer: a
  // truck beside the sensor fills a third of the sweep, and KITTI has 0.2% truck points.
  if (rng_.chance(0.15)) {
    oncoming.insert(
        oncoming.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(oncoming.size(), 1)),
        Vehicle::kTruck);
  }
  placeQueue(oncoming, rng_.uniform(10.0, o_.route_length + 15.0), 1.0, kPi, oncoming_y,
             rng_.uniform(7.0, 12.0));
  // Queues with the ego: ahead in its lane, one car behind.
  std::vector<Vehicle> ahead(std::max(0, o_.moving_cars / 2 - 1), Vehicle::kCar);
  placeQueue(ahead, rng_.uniform(12.0, 20.0), 1.0, 0.0, ego_y_, o_.ego_speed);
  if (o_.moving_cars > 1) {
    placeQueue({Vehicle::kCar}, -rng_.uniform(10.0, 20.0), -1.0, 0.0, ego_y_, o_.ego_speed);
  }
  // Cyclists near the kerb in both directions, far enough ahead that the ego does not reach
  // them during the sequence.
  const double duration = o_.ego_speed > 0 ? o_.route_length / o_.ego_speed : 0.0;
  for (int i = 0; i < std::max(1, o_.bicyclists); ++i) {
    const double s = i % 2 == 0 ? -1.0 : 1.0;
    const double speed = rng_.uniform(3.0, 6.0);
    const double x = s < 0
                         ? rng_.uniform(8.0, 25.0) + std::max(0.0, o_.ego_speed - speed) * duration
                         : rng_.uniform(5.0, o_.route_length + 30.0);
    addRider(false, V(x, s * (road_half_ - 0.7), 0), s > 0 ? kPi : 0.0, speed);
  }
}

void StreetBuilder::placePeople() {
  int placed = 0;
  // A group waiting at each crossing near the route, walkers along the sidewalks.
  const double sidewalk = widestSidewalk();
  for (const auto& c : crosses_) {
    if (placed >= o_.pedestrians || kind_ == StreetKind::kCountryRoad) break;
    // A group at a crossing the sensor never comes near would use up the sequence's people
    // unseen.
    if (c.x < -30.0 || c.x > o_.route_length + 40.0) continue;
    const double sx = rng_.chance(0.5) ? -1.0 : 1.0, sy = rng_.chance(0.5) ? -1.0 : 1.0;
    const V corner(c.x + sx * (c.half_width + 0.5 * sidewalk), sy * (curb_ + 1.0), curb_h_);
    for (int i = rng_.integer(3, 7); i > 0 && placed < o_.pedestrians; --i, ++placed) {
      addPerson(corner + V(rng_.normal(0, 0.9), sy * rng_.uniform(0, 2.5), 0),
                rng_.uniform(0, 2 * kPi), 0.0);
    }
  }
  const int wanted = std::max(1, o_.pedestrians);
  while (placed < wanted) {
    double s = rng_.chance(0.5) ? -1.0 : 1.0;
    if (sidewalk_w_[sideIndex(s)] <= 0.0) s = -s;
    const double width = sidewalk_w_[sideIndex(s)];
    const double x = rng_.uniform(-25.0, o_.route_length + 45.0);
    // Walkers keep to the sidewalk, or the verge where there is none.
    const double y = width > 0.0 ? s * (curb_ + rng_.uniform(0.6, std::max(0.7, width - 0.4)))
                                 : s * (curb_ + rng_.uniform(0.5, 1.5));
    const bool walking = rng_.chance(0.6);
    const double heading = rng_.chance(0.5) ? 0.0 : kPi;
    addPerson(V(x, y, width > 0.0 ? curb_h_ : 0.0), walking ? heading : rng_.uniform(0, 2 * kPi),
              walking ? rng_.uniform(1.0, 1.6) : 0.0);
    ++placed;
  }
}

}  // namespace lps::street
