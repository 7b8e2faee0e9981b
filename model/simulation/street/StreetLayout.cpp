// Street layout and ground: the main street's cross-section by street kind, crossing streets,
// road surfaces and markings, raised sidewalks and the ground's relief.

#include <algorithm>
#include <cmath>

#include "model/simulation/StreetKindMix.h"
#include "model/simulation/street/StreetBuilder.h"

namespace lps::street {

StreetBuilder::StreetBuilder(uint64_t seed, const StreetSceneOptions& options)
    : rng_(seed), o_(options) {}

SimulatedScene StreetBuilder::build() {
  chooseLayout();
  scene_.ground = GroundMap(x_min_, -y_extent_, x_max_, y_extent_, 0.1);
  paintRoads();
  buildSidewalks();
  buildFrontages();
  buildStreetFurniture();
  placeParkedVehicles();
  placeTraffic();
  placePeople();
  buildRelief();
  placeOnRelief();
  scene_.ego_start = V(0.0, ego_y_, 0.0);
  scene_.ego_heading = 0.0;
  return std::move(scene_);
}

void StreetBuilder::chooseLayout() {
  x_min_ = -o_.margin;
  x_max_ = o_.route_length + o_.margin;
  y_extent_ = o_.margin;
  kind_ = o_.kind;
  if (kind_ == StreetKind::kAny) {
    kind_ = streetKindAtQuantile(rng_.uniform());
  }
  chooseCrossSection();
  chooseCrossings();
}

void StreetBuilder::chooseCrossSection() {
  switch (kind_) {
    case StreetKind::kAvenue:
      lanes_ = rng_.chance(0.5) ? 2 : 1;
      lane_w_ = rng_.uniform(3.2, 3.6);
      median_ = rng_.chance(0.5) ? rng_.uniform(1.0, 2.5) : 0.0;
      park_w_ = rng_.uniform(2.1, 2.5);
      for (int s = 0; s < 2; ++s) {
        sidewalk_w_[s] = rng_.uniform(2.5, 4.5);
        verge_[s] = rng_.chance(0.8) ? rng_.uniform(1.5, 3.5) : 0.0;
      }
      break;
    case StreetKind::kCountryRoad:
      lanes_ = 1;
      lane_w_ = rng_.uniform(3.0, 3.4);
      park_w_ = rng_.uniform(0.2, 0.5);  // a paved shoulder, no parking
      for (int s = 0; s < 2; ++s) {
        sidewalk_w_[s] = rng_.chance(0.55) ? rng_.uniform(1.5, 2.5) : 0.0;
        verge_[s] = rng_.uniform(1.0, 4.0);
      }
      // A footpath on at least one side, as on KITTI's roads out of town.
      if (sidewalk_w_[0] <= 0.0 && sidewalk_w_[1] <= 0.0)
        sidewalk_w_[rng_.integer(0, 1)] = rng_.uniform(1.5, 2.5);
      break;
    case StreetKind::kResidential:
    case StreetKind::kAny:
      lanes_ = 1;
      lane_w_ = rng_.uniform(2.6, 3.1);
      park_w_ = rng_.uniform(2.0, 2.3);
      for (int s = 0; s < 2; ++s) {
        sidewalk_w_[s] = rng_.uniform(1.8, 3.2);
        verge_[s] = rng_.chance(0.45) ? rng_.uniform(0.6, 1.8) : 0.0;
      }
      break;
  }
  road_half_ = median_ + lanes_ * lane_w_;
  curb_ = road_half_ + park_w_;
  curb_h_ = rng_.uniform(0.1, 0.15);
  // Drivers keep a little left of the centre of the lane (the inner one on two-lane roads).
  ego_y_ = -(median_ + 0.42 * lane_w_);
}

void StreetBuilder::chooseCrossings() {
  // One crossing near the route, often a second one further on or behind; country roads have
  // a farm track now and then.
  const double first_chance = kind_ == StreetKind::kCountryRoad ? 0.5 : 0.8;
  if (!rng_.chance(first_chance)) return;
  CrossStreet first{rng_.uniform(-10.0, o_.route_length + 50.0), rng_.uniform(3.3, 5.5)};
  if (kind_ == StreetKind::kCountryRoad) first.half_width = rng_.uniform(2.2, 3.0);
  crosses_.push_back(first);
  if (kind_ != StreetKind::kCountryRoad && rng_.chance(0.7)) {
    const double gap = rng_.uniform(65.0, 110.0);
    const double x = rng_.chance(0.5) ? first.x + gap : first.x - gap;
    if (x > x_min_ + 10 && x < x_max_ - 10) crosses_.push_back({x, rng_.uniform(3.3, 5.5)});
  }
  std::sort(crosses_.begin(), crosses_.end(),
            [](const CrossStreet& a, const CrossStreet& b) { return a.x < b.x; });
}

std::vector<std::pair<double, double>> StreetBuilder::mainBlocks() const {
  std::vector<std::pair<double, double>> out;
  const double sidewalk = widestSidewalk();
  double x = x_min_;
  for (const auto& c : crosses_) {
    const double lo = c.x - c.half_width - sidewalk;
    if (lo > x) out.push_back({x, lo});
    x = c.x + c.half_width + sidewalk;
  }
  if (x < x_max_) out.push_back({x, x_max_});
  return out;
}

bool StreetBuilder::nearCrossing(double x, double clearance) const {
  const double sidewalk = widestSidewalk();
  for (const auto& c : crosses_) {
    if (std::abs(x - c.x) < c.half_width + sidewalk + clearance) return true;
  }
  return false;
}

void StreetBuilder::paintRoads() {
  GroundMap& g = scene_.ground;
  const auto blocks = mainBlocks();
  g.paint(x_min_, -road_half_, x_max_, road_half_, GroundKind::kRoad);
  // Parking strips per block and side; where there is none the sidewalk reaches the lanes
  // (the ego then drives 2 m from the kerb, as KITTI's car often does) or the road is wider.
  for (const auto& [x0, x1] : blocks) {
    for (double s : {-1.0, 1.0}) {
      double parking = 0.0, grass = 0.0, walk = 0.0;
      switch (kind_) {
        case StreetKind::kResidential:
          // Fewer bays on the ego's side: KITTI's car rarely drives right beside parked ones.
          parking = s < 0 ? 0.12 : 0.3;
          grass = 0.6;
          walk = 0.8;
          break;
        case StreetKind::kAvenue:
          parking = s < 0 ? 0.25 : 0.4;
          walk = 0.6;
          break;
        default:
          break;
      }
      StripUse use = StripUse::kRoad;
      if (rng_.chance(parking)) {
        use = StripUse::kParking;
      } else if (rng_.chance(grass)) {
        use = StripUse::kGrass;
      } else if (rng_.chance(walk)) {
        use = StripUse::kSidewalk;
      }
      parking_[sideIndex(s)].push_back({x0, x1, use});
    }
  }
  // Town streets have parking somewhere along the route (country roads get a lay-by): the far
  // side's bays of the block where the route ends.
  const auto is_parking = [](const ParkingStrip& p) { return p.use == StripUse::kParking; };
  if (kind_ != StreetKind::kCountryRoad && !blocks.empty() &&
      std::none_of(parking_[1].begin(), parking_[1].end(), is_parking) &&
      std::none_of(parking_[0].begin(), parking_[0].end(), is_parking)) {
    const double x = o_.route_length;
    auto nearest = std::min_element(parking_[1].begin(), parking_[1].end(),
                                    [x](const ParkingStrip& a, const ParkingStrip& b) {
                                      const auto gap = [x](const ParkingStrip& p) {
                                        return x < p.x0 ? p.x0 - x : x > p.x1 ? x - p.x1 : 0.0;
                                      };
                                      return gap(a) < gap(b);
                                    });
    nearest->use = StripUse::kParking;
  }
  for (double s : {-1.0, 1.0}) {
    for (const ParkingStrip& strip : parking_[sideIndex(s)]) {
      const double y0 = s > 0 ? road_half_ : -curb_, y1 = s > 0 ? curb_ : -road_half_;
      g.paint(strip.x0, y0, strip.x1, y1,
              strip.use == StripUse::kParking    ? GroundKind::kParking
              : strip.use == StripUse::kSidewalk ? GroundKind::kSidewalk
              : strip.use == StripUse::kGrass    ? GroundKind::kTerrain
                                                 : GroundKind::kRoad);
    }
  }
  if (median_ > 0.0) g.paint(x_min_, -median_, x_max_, median_, GroundKind::kTerrain);
  const double sidewalk = widestSidewalk();
  for (const auto& c : crosses_) {
    g.paint(c.x - c.half_width, -y_extent_, c.x + c.half_width, y_extent_, GroundKind::kRoad);
    // Junction area reaches the main street's curbs.
    g.paint(c.x - c.half_width - sidewalk, -curb_, c.x + c.half_width + sidewalk, curb_,
            GroundKind::kRoad);
  }
  paintMarkings();
}

void StreetBuilder::paintMarkings() {
  GroundMap& g = scene_.ground;
  const double w = 0.14;
  const double sidewalk = widestSidewalk();
  for (const auto& [x0, x1] : mainBlocks()) {
    // Centre line (solid, dashed on narrow streets), lane separators (dashed), edge lines.
    const double centre_dash = kind_ == StreetKind::kResidential ? 3.0 : x1 - x0;
    for (double x = x0; x < x1 && median_ <= 0.0; x += centre_dash * 2.0)
      g.paint(x, -0.5 * w, std::min(x + centre_dash, x1), 0.5 * w, GroundKind::kLaneMarking);
    for (double s : {-1.0, 1.0}) {
      if (kind_ != StreetKind::kResidential) {
        const double edge = s * (road_half_ - 0.25);
        g.paint(x0, edge - 0.5 * w, x1, edge + 0.5 * w, GroundKind::kLaneMarking);
      }
      if (lanes_ == 2) {
        const double y = s * (median_ + lane_w_);
        for (double x = x0; x < x1; x += 9.0)
          g.paint(x, y - 0.5 * w, std::min(x + 3.0, x1), y + 0.5 * w, GroundKind::kLaneMarking);
      }
    }
  }
  for (const auto& c : crosses_) {
    if (kind_ == StreetKind::kCountryRoad) continue;  // farm tracks are unmarked
    // Zebra crossings on the main street before and after the junction, stop lines.
    for (double sx : {-1.0, 1.0}) {
      const double x_near = c.x + sx * (c.half_width + sidewalk + 0.5);
      const double x_far = x_near + sx * 3.0;
      for (double y = -road_half_ + 0.3; y < road_half_ - 0.3; y += 1.0) {
        g.paint(std::min(x_near, x_far), y, std::max(x_near, x_far), y + 0.5,
                GroundKind::kLaneMarking);
      }
      const double stop = x_far + sx * 1.0;
      g.paint(std::min(stop, stop + sx * 0.4), sx < 0 ? -road_half_ : 0.0,
              std::max(stop, stop + sx * 0.4), sx < 0 ? 0.0 : road_half_, GroundKind::kLaneMarking);
    }
    g.paint(c.x - 0.5 * w, -y_extent_, c.x + 0.5 * w, -curb_ - sidewalk, GroundKind::kLaneMarking);
    g.paint(c.x - 0.5 * w, curb_ + sidewalk, c.x + 0.5 * w, y_extent_, GroundKind::kLaneMarking);
  }
}

void StreetBuilder::buildSidewalks() {
  const float pave = surfaceMaterial(Material::kPavement).reflectivity;
  GroundMap& g = scene_.ground;
  // Raised slabs; the ground under them is painted too, so that the relief keeps it smooth.
  auto slab = [&](double x0, double y0, double x1, double y1) {
    addBoxXY(x0, y0, x1, y1, 0.0, curb_h_, kSidewalk, Material::kPavement, pave);
    g.paint(x0, y0, x1, y1, GroundKind::kSidewalk);
  };
  for (const auto& [x0, x1] : mainBlocks()) {
    for (double s : {-1.0, 1.0}) {
      const double width = sidewalk_w_[sideIndex(s)];
      if (width <= 0.0) continue;
      const double a = s * curb_, b = s * (curb_ + width);
      slab(x0, std::min(a, b), x1, std::max(a, b));
    }
  }
  for (double s : {-1.0, 1.0}) {
    for (const ParkingStrip& strip : parking_[sideIndex(s)]) {
      if (strip.use != StripUse::kSidewalk) continue;
      const double a = s * road_half_, b = s * curb_;
      slab(strip.x0, std::min(a, b), strip.x1, std::max(a, b));
    }
  }
  const double sidewalk = widestSidewalk();
  if (kind_ == StreetKind::kCountryRoad) return;  // farm tracks have no sidewalks
  for (const auto& c : crosses_) {
    for (double sx : {-1.0, 1.0}) {
      const double a = c.x + sx * c.half_width, b = c.x + sx * (c.half_width + sidewalk);
      for (double sy : {-1.0, 1.0}) {
        const double y0 = sy * curb_, y1 = sy * y_extent_;
        slab(std::min(a, b), std::min(y0, y1), std::max(a, b), std::max(y0, y1));
      }
    }
  }
}

void StreetBuilder::buildRelief() {
  GroundReliefOptions relief;
  relief.grade = rng_.uniform(-0.03, 0.03);
  relief.bank = rng_.uniform(-0.004, 0.004);
  relief.cross_fall = rng_.uniform(0.015, 0.03);
  relief.cross_fall_width = road_half_;
  relief.bump_amplitude =
      kind_ == StreetKind::kCountryRoad ? rng_.uniform(0.25, 0.6) : rng_.uniform(0.08, 0.25);
  relief.bump_fade = rng_.uniform(2.5, 5.0);
  relief.bump_wavelength = rng_.uniform(10.0, 24.0);
  relief.seed = rng_.next();
  // Buildings stand on level ground: no bumps under their footprints.
  std::vector<GroundRelief::Footprint> footprints;
  for (const LiftGroup& g : groups_)
    footprints.push_back({g.corners[0], g.corners[1], g.corners[3], g.corners[2]});
  scene_.relief = GroundRelief(relief, scene_.ground, footprints);
}

}  // namespace lps::street
