// What lines the streets: blocks of lots behind the sidewalks (houses with front gardens, town
// centre buildings, car parks, fields, woodland), their boundaries and the street trees.

#include <algorithm>
#include <cmath>

#include "model/simulation/street/StreetBuilder.h"

namespace lps::street {

BlockKind StreetBuilder::chooseBlockKind() {
  const double pick = rng_.uniform();
  switch (kind_) {
    case StreetKind::kAvenue:
      return pick < 0.5    ? BlockKind::kTownCentre
             : pick < 0.75 ? BlockKind::kHouses
             : pick < 0.88 ? BlockKind::kCarPark
                           : BlockKind::kWoodland;
    case StreetKind::kCountryRoad:
      return pick < 0.45   ? BlockKind::kFields
             : pick < 0.85 ? BlockKind::kWoodland
                           : BlockKind::kHouses;
    default:
      // Rows of flats right behind the sidewalk, as along much of KITTI 00, between the houses.
      return pick < 0.65   ? BlockKind::kHouses
             : pick < 0.71 ? BlockKind::kCarPark
             : pick < 0.78 ? BlockKind::kWoodland
                           : BlockKind::kTownCentre;
  }
}

void StreetBuilder::buildFrontages() {
  for (double s : {-1.0, 1.0}) {
    const int side = sideIndex(s);
    for (const auto& [x0, x1] : mainBlocks()) {
      Frontage f{{x0, s * lotFront(side)}, {1, 0}, {0, s}, x1 - x0};
      // Long blocks change character along the street.
      for (double u = 0.0; u < f.length - 4.0;) {
        const double len = std::min(f.length - u, rng_.uniform(40.0, 90.0));
        Frontage part{at(f, u, 0.0), f.along, f.away, len};
        fillLots(part, 24.0, chooseBlockKind());
        u += len;
      }
      backdrop(Frontage{at(f, 0.0, 26.0), f.along, f.away, f.length});
      Frontage verge{{x0, s * (curb_ + sidewalk_w_[side])}, {1, 0}, {0, s}, x1 - x0};
      streetTrees(verge, side, x0, x1);
    }
    grassStripTrees(side);
  }
  closeStreetEnds();
  if (kind_ == StreetKind::kCountryRoad) {
    // A farmstead near the route, so that every country sequence sees a building.
    const double s = rng_.chance(0.5) ? -1.0 : 1.0;
    const int side = sideIndex(s);
    const double x0 = rng_.uniform(-5.0, o_.route_length + 20.0);
    Frontage farm{{x0, s * lotFront(side)}, {1, 0}, {0, s}, 16.0};
    const double v0 = rng_.uniform(4.0, 9.0);
    paintFront(farm, 0.0, 8.0, 0.0, v0, GroundKind::kOtherGround);
    paintFront(farm, 8.0, 16.0, 0.0, v0, GroundKind::kParking);  // the yard's parking area
    addBuilding(farm, 0.0, rng_.uniform(10.0, 16.0), v0, v0 + rng_.uniform(8.0, 12.0),
                rng_.uniform(5.0, 9.0));
  }
  // Frontages along the crossing streets, behind the corner lots.
  const double sidewalk = widestSidewalk();
  for (const auto& c : crosses_) {
    for (double sx : {-1.0, 1.0}) {
      for (double sy : {-1.0, 1.0}) {
        const double start = curb_ + sidewalk + kCornerLotDepth + 1.0;
        Frontage f{{c.x + sx * (c.half_width + sidewalk), sy * start},
                   {0, sy},
                   {sx, 0},
                   y_extent_ - start};
        // Side streets bend or vanish behind their trees within a few houses: KITTI rarely sees
        // facades 40 m down a crossing street, and they would carry the buildings' mean range.
        const double built = std::min(f.length, rng_.uniform(18.0, 35.0));
        fillLots(Frontage{f.origin, f.along, f.away, built}, 14.0, chooseBlockKind());
        backdrop(Frontage{at(f, built, 0.0), f.along, f.away, f.length - built});
      }
    }
  }
}

void StreetBuilder::closeStreetEnds() {
  // Real streets bend: 40-75 m ahead of the route's end and behind its start, buildings or a
  // wood close the view down the street, so that the beams near the horizon find something.
  const double reach = curb_ + widestSidewalk() + 12.0;
  for (double x : {o_.route_length + rng_.uniform(40.0, 75.0), -rng_.uniform(40.0, 75.0)}) {
    const double dir = x > 0 ? 1.0 : -1.0;
    const Frontage across{{x, -reach}, {0, 1}, {dir, 0}, 2.0 * reach};
    if (kind_ == StreetKind::kCountryRoad || rng_.chance(0.85)) {
      for (double u = rng_.uniform(0.0, 2.0); u < across.length; u += rng_.uniform(2.5, 5.0)) {
        const Eigen::Vector2d p = at(across, u, rng_.uniform(0.0, 6.0));
        addTree(p.x(), p.y(), rng_.uniform(1.0, 1.5));
      }
    } else {
      for (double u = 0.0; u < across.length - 3.0;) {
        const double len = std::min(across.length - u, rng_.uniform(10.0, 20.0));
        addBuilding(across, u, u + len - 0.5, 0.0, rng_.uniform(10.0, 15.0),
                    rng_.uniform(7.0, 16.0));
        u += len;
      }
    }
  }
}

void StreetBuilder::backdrop(const Frontage& f) {
  // What stands behind the lots along the street, so that the upper beams meet tree tops and
  // roofs rather than sky, as in a real town.
  for (double u = rng_.uniform(0.0, 6.0); u < f.length - 3.0; u += rng_.uniform(6.0, 16.0)) {
    const double v = rng_.uniform(0.0, 18.0);
    if (kind_ == StreetKind::kAvenue && rng_.chance(0.1)) {
      addBuilding(f, u, std::min(f.length, u + rng_.uniform(8.0, 16.0)), v,
                  v + rng_.uniform(8.0, 14.0), rng_.uniform(7.0, 18.0));
      continue;
    }
    for (int i = rng_.integer(1, 3); i > 0; --i) {
      const Eigen::Vector2d p = at(f, u + rng_.uniform(-2.0, 2.0), v + rng_.uniform(-2.0, 2.0));
      addTree(p.x(), p.y(), rng_.uniform(1.1, 1.6));
    }
  }
}

void StreetBuilder::streetTrees(const Frontage& verge, int side, double x0, double x1) {
  const double s = side == 1 ? 1.0 : -1.0;
  const double chance = kind_ == StreetKind::kAvenue        ? 0.9
                        : kind_ == StreetKind::kCountryRoad ? 0.45
                                                            : 0.8;
  if (verge_[side] <= 0 && !rng_.chance(chance)) return;
  // On the verge, or at the kerb side of the sidewalk.
  const double y =
      verge_[side] > 0 ? s * (curb_ + sidewalk_w_[side] + 0.5 * verge_[side]) : s * (curb_ + 0.7);
  const double spacing = kind_ == StreetKind::kAvenue ? 7.0 : 9.0;
  for (double x = x0 + rng_.uniform(2, 6); x < x1 - 2; x += rng_.uniform(0.7, 1.2) * spacing) {
    if (!nearCrossing(x, 3.0)) addTree(x, y, rng_.uniform(0.8, 1.15));
  }
  if (verge_[side] > 0) {
    for (double u = rng_.uniform(1, 6); u < x1 - x0 - 1; u += rng_.uniform(3, 9)) {
      if (!nearCrossing(x0 + u, 2.0)) addBush(verge, u, 0.5 * verge_[side]);
    }
    if (kind_ == StreetKind::kCountryRoad && rng_.chance(0.5)) {
      // Crash barrier at the edge of the shoulder.
      Frontage rail{{x0, s * (curb_ + 0.3)}, {1, 0}, {0, s}, x1 - x0};
      const float steel = drawReflectivity(Material::kFenceMetal, rng_);
      frontBox(rail, 1.0, x1 - x0 - 1.0, -0.02, 0.02, 0.45, 0.78, kFence, Material::kPoleMetal,
               steel);
      for (double u = 1.0; u < x1 - x0 - 1.0; u += 2.0) {
        const Eigen::Vector2d p = at(rail, u, 0.05);
        addStatic(ScenePrimitive::box(V(p.x(), p.y(), 0.35), V(0.05, 0.05, 0.35), 0.0, kFence,
                                      Material::kPoleMetal, steel));
      }
    }
  }
}

void StreetBuilder::grassStripTrees(int side) {
  const double s = side == 1 ? 1.0 : -1.0;
  const double y = s * (road_half_ + 0.5 * park_w_);
  for (const ParkingStrip& strip : parking_[side]) {
    if (strip.use != StripUse::kGrass) continue;
    const Frontage f{{strip.x0, y}, {1, 0}, {0, s}, strip.x1 - strip.x0};
    for (double u = rng_.uniform(2.0, 6.0); u < f.length - 2.0; u += rng_.uniform(7.0, 12.0)) {
      if (nearCrossing(strip.x0 + u, 3.0)) continue;
      if (rng_.chance(0.75)) {
        addTree(strip.x0 + u, y, rng_.uniform(0.8, 1.15));
      } else {
        addBush(f, u, 0.0);
      }
    }
  }
}

void StreetBuilder::fillLots(const Frontage& f, double block_depth, BlockKind kind) {
  double u = 0.0;
  while (u < f.length - 4.0) {
    const double len = std::min(rng_.uniform(10.0, 24.0), f.length - u);
    // Corner lots of the main street are shallow, so that the houses along the crossing street
    // start near the corner (looking down a side street shows houses at 15-30 m, not an empty
    // gap of 30 m).
    const bool main_street = std::abs(f.along.y()) < 0.5;
    const double max_depth = main_street && (nearCrossing(at(f, u, 0).x(), kCornerLotDepth) ||
                                             nearCrossing(at(f, u + len, 0).x(), kCornerLotDepth))
                                 ? std::min(block_depth, kCornerLotDepth)
                                 : block_depth;
    const double pick = rng_.uniform();
    switch (kind) {
      case BlockKind::kHouses:
        if (pick < 0.85) {
          buildingLot(f, u, u + len, max_depth, false);
        } else {
          gardenLot(f, u, u + len, max_depth);
        }
        break;
      case BlockKind::kTownCentre:
        if (pick < 0.75) {
          buildingLot(f, u, u + len, max_depth, true);
        } else if (pick < 0.9) {
          plazaLot(f, u, u + len, max_depth);
        } else {
          parkingLot(f, u, u + len);
        }
        break;
      case BlockKind::kFields:
        fieldLot(f, u, u + len, max_depth);
        break;
      case BlockKind::kWoodland:
        woodlandLot(f, u, u + len, max_depth);
        break;
      case BlockKind::kCarPark:
        if (pick < 0.8) {
          parkingLot(f, u, u + len);
        } else {
          buildingLot(f, u, u + len, max_depth, true);
        }
        break;
    }
    u += len;
  }
}

double StreetBuilder::frontBoundary(const Frontage& f, double u0, double u1, double v) {
  const double pick = rng_.uniform();
  const double gate = rng_.uniform(u0 + 1.0, std::max(u0 + 1.5, u1 - 3.0));
  for (const auto& [a, b] : {std::pair<double, double>{u0 + 0.2, gate},
                             std::pair<double, double>{gate + 1.5, u1 - 0.2}}) {
    if (b - a < 0.5) continue;
    if (pick < 0.2) {
      addHedge(f, a, b, v + 0.3);
    } else if (pick < 0.85) {
      addFence(f, a, b, v + 0.1);
    } else if (pick < 0.97) {
      addWall(f, a, b, v + 0.15);
    }
  }
  return gate;
}

void StreetBuilder::buildingLot(const Frontage& f, double u0, double u1, double max_depth,
                                bool town) {
  const double setback = town ? (rng_.chance(0.6) ? rng_.uniform(0.0, 0.8) : rng_.uniform(1.5, 4.0))
                              : rng_.uniform(1.0, 2.8);
  if (setback >= 1.0) {
    paintFront(f, u0, u1, 0.0, setback,
               rng_.chance(town ? 0.3 : 0.85) ? GroundKind::kTerrain : GroundKind::kOtherGround);
    // A paved path from the gate to the door.
    const double gate = frontBoundary(f, u0, u1, 0.0);
    paintFront(f, gate, gate + 1.5, 0.0, setback + 0.01, GroundKind::kOtherGround);
    for (int i = rng_.integer(town ? 0 : 2, town ? 2 : 5); i > 0; --i) {
      addBush(f, rng_.uniform(u0 + 1, u1 - 1), rng_.uniform(0.6, setback - 0.3));
    }
    if (!town && rng_.chance(0.35)) {
      const Eigen::Vector2d p = at(f, rng_.uniform(u0 + 1.5, u1 - 1.5), 0.5 * setback);
      addTree(p.x(), p.y(), rng_.uniform(0.6, 0.9));
    }
  } else {
    paintFront(f, u0, u1, 0.0, setback + 0.01, GroundKind::kOtherGround);
  }
  const double g0 = rng_.chance(0.6) ? 0.0 : rng_.uniform(0.8, 2.5);
  const double g1 = rng_.chance(0.6) ? 0.0 : rng_.uniform(0.8, 2.5);
  const double depth = rng_.uniform(9.0, std::max(9.5, max_depth - setback + 2.0));
  const double height = town ? rng_.uniform(8.0, 21.0) : rng_.uniform(6.0, 13.0);
  addBuilding(f, u0 + g0, u1 - g1, setback, setback + depth, height);
  // Gaps between houses: side gardens with a bush, and a fence between neighbours' front
  // gardens.
  if (!town && g1 > 1.5) addBush(f, u1 - 0.5 * g1, setback + rng_.uniform(1.0, 4.0));
  if (setback >= 1.0 && rng_.chance(0.75)) {
    const Frontage side{at(f, u1, 0.3), f.away, -f.along, setback};
    addFence(side, 0.0, setback + 0.5, 0.0);
  }
}

void StreetBuilder::gardenLot(const Frontage& f, double u0, double u1, double max_depth) {
  paintFront(f, u0, u1, 0.0, max_depth, GroundKind::kTerrain);
  frontBoundary(f, u0, u1, 0.0);  // a garden without a path to a door
  const int trees = rng_.integer(2, 5);
  for (int i = 0; i < trees; ++i) {
    const Eigen::Vector2d p = at(f, rng_.uniform(u0 + 2, u1 - 2), rng_.uniform(3.0, max_depth));
    addTree(p.x(), p.y(), rng_.uniform(0.8, 1.3));
  }
  for (int i = rng_.integer(2, 6); i > 0; --i) {
    addBush(f, rng_.uniform(u0 + 1, u1 - 1), rng_.uniform(1.0, max_depth - 2));
  }
  if (rng_.chance(0.6)) {
    const double v0 = rng_.uniform(3.5, 6.5);
    addBuilding(f, u0 + rng_.uniform(1, 3), u1 - rng_.uniform(1, 3), v0, v0 + rng_.uniform(8, 12),
                rng_.uniform(4, 9));
  }
}

void StreetBuilder::parkingLot(const Frontage& f, double u0, double u1) {
  const double depth = 12.0;
  paintFront(f, u0, u1, 0.0, depth, GroundKind::kParking);
  paintFront(f, u0, u1, depth, depth + 1.5, GroundKind::kOtherGround);
  addFence(f, u0, u1, depth + 0.5);
  if (rng_.chance(0.5)) addHedge(f, u0 + 0.3, u1 - 0.3, depth + 1.2);
  const double heading = yawOf(f) + (f.away.y() > 0 || f.away.x() > 0 ? 0.5 : -0.5) * kPi;
  for (double u = u0 + 1.5; u < u1 - 1.5; u += rng_.uniform(2.5, 2.9)) {
    if (!rng_.chance(0.5)) continue;
    const Eigen::Vector2d p = at(f, u, rng_.uniform(6.5, 7.5));
    addCar(V(p.x(), p.y(), 0), heading + (rng_.chance(0.5) ? 0.0 : kPi) + rng_.normal(0, 0.04),
           0.0);
  }
}

void StreetBuilder::plazaLot(const Frontage& f, double u0, double u1, double max_depth) {
  paintFront(f, u0, u1, 0.0, max_depth, GroundKind::kOtherGround);
  for (double u = u0 + 1.0; u < u1 - 1.0; u += rng_.uniform(3.0, 6.0)) {
    const Eigen::Vector2d p = at(f, u, 0.5);
    addPole(p.x(), p.y(), 0.06, rng_.uniform(0.8, 1.0));  // bollards
  }
  if (rng_.chance(0.7)) {
    const Eigen::Vector2d p = at(f, rng_.uniform(u0 + 2, u1 - 2), rng_.uniform(3, 8));
    addTree(p.x(), p.y(), rng_.uniform(0.8, 1.2));
  }
  const double v0 = rng_.uniform(4.0, std::min(10.0, max_depth - 2));
  addBuilding(f, u0 + 0.5, u1 - 0.5, v0, v0 + rng_.uniform(8, 14), rng_.uniform(6, 18));
}

void StreetBuilder::fieldLot(const Frontage& f, double u0, double u1, double max_depth) {
  paintFront(f, u0, u1, 0.0, 4.0 * max_depth, GroundKind::kTerrain);
  const double pick = rng_.uniform();
  if (pick < 0.6) {
    addFence(f, u0 + 0.2, u1 - 0.2, 0.4);
  } else if (pick < 0.9) {
    addHedge(f, u0 + 0.2, u1 - 0.2, 0.6);
  }
  for (int i = rng_.integer(0, 3); i > 0; --i) {
    addBush(f, rng_.uniform(u0 + 1, u1 - 1), rng_.uniform(2.0, max_depth));
  }
  // A tree line or the edge of a wood closes the view at the back of the field.
  const double back = rng_.uniform(25.0, 55.0);
  for (double u = u0 + rng_.uniform(0.5, 3.0); u < u1; u += rng_.uniform(3.0, 6.0)) {
    const Eigen::Vector2d p = at(f, u, back + rng_.uniform(-2.0, 2.0));
    addTree(p.x(), p.y(), rng_.uniform(0.9, 1.4));
  }
  if (rng_.chance(0.15)) {
    const double v0 = rng_.uniform(10.0, 20.0);
    addBuilding(f, u0 + 1.0, std::min(u1 - 1.0, u0 + 14.0), v0, v0 + rng_.uniform(8, 12),
                rng_.uniform(4, 8));
  }
}

void StreetBuilder::woodlandLot(const Frontage& f, double u0, double u1, double max_depth) {
  paintFront(f, u0, u1, 0.0, 2.0 * max_depth, GroundKind::kTerrain);
  if (rng_.chance(0.35)) addFence(f, u0 + 0.2, u1 - 0.2, 0.3);
  // Undergrowth along the edge, then trees in loose rows.
  for (double u = u0 + rng_.uniform(0.3, 1.5); u < u1 - 0.5; u += rng_.uniform(1.2, 3.0)) {
    addBush(f, u, rng_.uniform(0.8, 2.5));
  }
  for (double v = rng_.uniform(2.0, 4.0); v < 1.6 * max_depth; v += rng_.uniform(3.0, 5.5)) {
    for (double u = u0 + rng_.uniform(0.5, 3.0); u < u1 - 0.5; u += rng_.uniform(3.0, 5.5)) {
      const Eigen::Vector2d p = at(f, u, v + rng_.uniform(-1.0, 1.0));
      if (rng_.chance(0.3)) {
        addConifer(p.x(), p.y(), rng_.uniform(0.8, 1.3));
      } else {
        addTree(p.x(), p.y(), rng_.uniform(0.8, 1.4));
      }
    }
  }
}

}  // namespace lps::street
