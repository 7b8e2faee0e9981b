#include "model/simulation/StreetSceneGenerator.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/simulation/SimRandom.h"
#include "model/simulation/ThingShapes.h"

namespace lps {
namespace {

using V = Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;

// SemanticKITTI raw ids used here.
enum Raw : uint16_t {
  kCar = 10,
  kBicycle = 11,
  kMotorcycle = 15,
  kTruck = 18,
  kOtherVehicle = 20,
  kPerson = 30,
  kBicyclist = 31,
  kMotorcyclist = 32,
  kSidewalk = 48,
  kBuilding = 50,
  kFence = 51,
  kVegetation = 70,
  kTrunk = 71,
  kPole = 80,
  kTrafficSign = 81,
  kMovingCar = 252,
  kMovingBicyclist = 253,
  kMovingPerson = 254,
  kMovingMotorcyclist = 255,
  kMovingBus = 257,
  kMovingTruck = 258,
  kMovingOtherVehicle = 259,
};

// A street edge with lots behind it: u runs along the street, v away from it.
struct Frontage {
  Eigen::Vector2d origin;
  Eigen::Vector2d along;
  Eigen::Vector2d away;
  double length = 0.0;
  double street_heading = 0.0;  // heading of traffic passing this frontage
};

struct CrossStreet {
  double x = 0.0;
  double half_width = 4.0;
};

class StreetBuilder {
 public:
  StreetBuilder(uint64_t seed, const StreetSceneOptions& o) : rng_(seed), o_(o) {}

  SimulatedScene build() {
    chooseLayout();
    scene_.ground = GroundMap(x_min_, -y_extent_, x_max_, y_extent_, 0.1);
    paintRoads();
    buildSidewalks();
    buildFrontages();
    buildStreetFurniture();
    placeParkedVehicles();
    placeTraffic();
    placePeople();
    scene_.ego_start = V(0.0, ego_y_, 0.0);
    scene_.ego_heading = 0.0;
    return std::move(scene_);
  }

 private:
  // ---- layout -------------------------------------------------------------------------------
  void chooseLayout() {
    x_min_ = -o_.margin;
    x_max_ = o_.route_length + o_.margin;
    y_extent_ = o_.margin;
    lanes_ = rng_.chance(0.7) ? 1 : 2;
    lane_w_ = rng_.uniform(3.1, 3.6);
    road_half_ = lanes_ * lane_w_;
    park_w_ = rng_.uniform(2.1, 2.5);
    curb_ = road_half_ + park_w_;
    sidewalk_w_ = rng_.uniform(2.2, 4.0);
    curb_h_ = rng_.uniform(0.1, 0.16);
    for (int s = 0; s < 2; ++s) verge_[s] = rng_.chance(0.7) ? rng_.uniform(1.5, 4.0) : 0.0;
    ego_y_ = -0.42 * lane_w_;  // drivers keep a little left of the lane centre
    // One crossing near the route, often a second one further on or behind.
    CrossStreet first{rng_.uniform(-5.0, o_.route_length + 35.0), rng_.uniform(3.3, 6.0)};
    crosses_.push_back(first);
    if (rng_.chance(0.7)) {
      const double gap = rng_.uniform(65.0, 110.0);
      const double x = rng_.chance(0.5) ? first.x + gap : first.x - gap;
      if (x > x_min_ + 10 && x < x_max_ - 10) crosses_.push_back({x, rng_.uniform(3.3, 5.5)});
    }
    std::sort(crosses_.begin(), crosses_.end(),
              [](const CrossStreet& a, const CrossStreet& b) { return a.x < b.x; });
  }

  double lotFront(int side) const { return curb_ + sidewalk_w_ + verge_[side]; }
  static int sideIndex(double s) { return s > 0 ? 1 : 0; }
  // Intervals of the main street's edge not taken by crossing streets and their sidewalks.
  std::vector<std::pair<double, double>> mainBlocks() const {
    std::vector<std::pair<double, double>> out;
    double x = x_min_;
    for (const auto& c : crosses_) {
      const double lo = c.x - c.half_width - sidewalk_w_;
      if (lo > x) out.push_back({x, lo});
      x = c.x + c.half_width + sidewalk_w_;
    }
    if (x < x_max_) out.push_back({x, x_max_});
    return out;
  }
  bool nearCrossing(double x, double clearance) const {
    for (const auto& c : crosses_) {
      if (std::abs(x - c.x) < c.half_width + sidewalk_w_ + clearance) return true;
    }
    return false;
  }

  // ---- ground -------------------------------------------------------------------------------
  void paintRoads() {
    GroundMap& g = scene_.ground;
    const auto blocks = mainBlocks();
    g.paint(x_min_, -road_half_, x_max_, road_half_, GroundKind::kRoad);
    // Parking strips per block and side; where there is none the road is wider.
    for (const auto& [x0, x1] : blocks) {
      for (double s : {-1.0, 1.0}) {
        // Fewer strips on the ego's side: a parked row 2 m away would fill a third of the scan.
        const bool parking = rng_.chance(s < 0 ? 0.35 : 0.65);
        parking_[sideIndex(s)].push_back({x0, x1, parking});
        const double y0 = s > 0 ? road_half_ : -curb_, y1 = s > 0 ? curb_ : -road_half_;
        g.paint(x0, y0, x1, y1, parking ? GroundKind::kParking : GroundKind::kRoad);
      }
    }
    for (const auto& c : crosses_) {
      g.paint(c.x - c.half_width, -y_extent_, c.x + c.half_width, y_extent_, GroundKind::kRoad);
      // Junction area reaches the main street's curbs.
      g.paint(c.x - c.half_width - sidewalk_w_, -curb_, c.x + c.half_width + sidewalk_w_, curb_,
              GroundKind::kRoad);
    }
    paintMarkings();
  }

  void paintMarkings() {
    GroundMap& g = scene_.ground;
    const double w = 0.14;
    for (const auto& [x0, x1] : mainBlocks()) {
      // Centre line (solid), lane separators (dashed), edge lines.
      g.paint(x0, -0.5 * w, x1, 0.5 * w, GroundKind::kLaneMarking);
      for (double s : {-1.0, 1.0}) {
        const double edge = s * (road_half_ - 0.25);
        g.paint(x0, edge - 0.5 * w, x1, edge + 0.5 * w, GroundKind::kLaneMarking);
        if (lanes_ == 2) {
          for (double x = x0; x < x1; x += 9.0) {
            g.paint(x, s * lane_w_ - 0.5 * w, std::min(x + 3.0, x1), s * lane_w_ + 0.5 * w,
                    GroundKind::kLaneMarking);
          }
        }
      }
    }
    for (const auto& c : crosses_) {
      // Zebra crossings on the main street before and after the junction, stop lines.
      for (double sx : {-1.0, 1.0}) {
        const double x_near = c.x + sx * (c.half_width + sidewalk_w_ + 0.5);
        const double x_far = x_near + sx * 3.0;
        for (double y = -road_half_ + 0.3; y < road_half_ - 0.3; y += 1.0) {
          g.paint(std::min(x_near, x_far), y, std::max(x_near, x_far), y + 0.5,
                  GroundKind::kLaneMarking);
        }
        const double stop = x_far + sx * 1.0;
        g.paint(std::min(stop, stop + sx * 0.4), sx < 0 ? -road_half_ : 0.0,
                std::max(stop, stop + sx * 0.4), sx < 0 ? 0.0 : road_half_,
                GroundKind::kLaneMarking);
      }
      g.paint(c.x - 0.5 * w, -y_extent_, c.x + 0.5 * w, -curb_ - sidewalk_w_,
              GroundKind::kLaneMarking);
      g.paint(c.x - 0.5 * w, curb_ + sidewalk_w_, c.x + 0.5 * w, y_extent_,
              GroundKind::kLaneMarking);
    }
  }

  // ---- static solids ------------------------------------------------------------------------
  uint32_t stuff(uint16_t semantic) const { return semantic; }
  void addStatic(const ScenePrimitive& p) { scene_.static_parts.push_back(p); }

  void addBoxXY(double x0, double y0, double x1, double y1, double z0, double z1, uint16_t sem,
                Material m, float r) {
    addStatic(ScenePrimitive::box(V(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * (z0 + z1)),
                                  V(0.5 * (x1 - x0), 0.5 * (y1 - y0), 0.5 * (z1 - z0)), 0.0,
                                  stuff(sem), m, r));
  }

  void buildSidewalks() {
    const float pave = surfaceMaterial(Material::kPavement).reflectivity;
    for (const auto& [x0, x1] : mainBlocks()) {
      for (double s : {-1.0, 1.0}) {
        const double a = s * curb_, b = s * (curb_ + sidewalk_w_);
        addBoxXY(x0, std::min(a, b), x1, std::max(a, b), 0.0, curb_h_, kSidewalk,
                 Material::kPavement, pave);
      }
    }
    for (const auto& c : crosses_) {
      for (double sx : {-1.0, 1.0}) {
        const double a = c.x + sx * c.half_width, b = c.x + sx * (c.half_width + sidewalk_w_);
        for (double sy : {-1.0, 1.0}) {
          const double y0 = sy * curb_, y1 = sy * y_extent_;
          addBoxXY(std::min(a, b), std::min(y0, y1), std::max(a, b), std::max(y0, y1), 0.0, curb_h_,
                   kSidewalk, Material::kPavement, pave);
        }
      }
    }
  }

  // Local frontage coordinates -> world.
  static Eigen::Vector2d at(const Frontage& f, double u, double v) {
    return f.origin + u * f.along + v * f.away;
  }
  static double yawOf(const Frontage& f) { return std::atan2(f.along.y(), f.along.x()); }
  void frontBox(const Frontage& f, double u0, double u1, double v0, double v1, double z0, double z1,
                uint16_t sem, Material m, float r) {
    const Eigen::Vector2d c = at(f, 0.5 * (u0 + u1), 0.5 * (v0 + v1));
    addStatic(ScenePrimitive::box(V(c.x(), c.y(), 0.5 * (z0 + z1)),
                                  V(0.5 * (u1 - u0), 0.5 * std::abs(v1 - v0), 0.5 * (z1 - z0)),
                                  yawOf(f), stuff(sem), m, r));
  }
  void paintFront(const Frontage& f, double u0, double u1, double v0, double v1, GroundKind k) {
    const Eigen::Vector2d a = at(f, u0, v0), b = at(f, u1, v1);
    scene_.ground.paint(std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::max(a.x(), b.x()),
                        std::max(a.y(), b.y()), k);
  }

  void buildFrontages() {
    for (double s : {-1.0, 1.0}) {
      const int side = sideIndex(s);
      for (const auto& [x0, x1] : mainBlocks()) {
        Frontage f{{x0, s * lotFront(side)}, {1, 0}, {0, s}, x1 - x0, s > 0 ? kPi : 0.0};
        fillLots(f, 24.0);
        // Street trees on the verge or at the kerb side of the sidewalk.
        if (verge_[side] > 0 || rng_.chance(0.8)) {
          const double y =
              verge_[side] > 0 ? s * (curb_ + sidewalk_w_ + 0.5 * verge_[side]) : s * (curb_ + 0.7);
          for (double x = x0 + rng_.uniform(2, 6); x < x1 - 2; x += rng_.uniform(6, 10)) {
            if (!nearCrossing(x, 3.0)) addTree(x, y, rng_.uniform(0.8, 1.1));
          }
          if (verge_[side] > 0) {
            Frontage verge{{x0, s * (curb_ + sidewalk_w_)}, {1, 0}, {0, s}, x1 - x0, 0.0};
            for (double u = rng_.uniform(1, 8); u < x1 - x0 - 1; u += rng_.uniform(4, 12)) {
              if (!nearCrossing(x0 + u, 2.0)) addBush(verge, u, 0.5 * verge_[side]);
            }
          }
        }
      }
    }
    // Frontages along the crossing streets, behind the corner lots.
    for (const auto& c : crosses_) {
      for (double sx : {-1.0, 1.0}) {
        for (double sy : {-1.0, 1.0}) {
          const double start = curb_ + sidewalk_w_ + 26.0;
          Frontage f{{c.x + sx * (c.half_width + sidewalk_w_), sy * start},
                     {0, sy},
                     {sx, 0},
                     y_extent_ - start,
                     0.0};
          fillLots(f, 14.0);
        }
      }
    }
  }

  void fillLots(const Frontage& f, double max_depth) {
    double u = 0.0;
    while (u < f.length - 4.0) {
      const double len = std::min(rng_.uniform(9.0, 26.0), f.length - u);
      const double pick = rng_.uniform();
      if (pick < 0.45) {
        buildingLot(f, u, u + len, max_depth);
      } else if (pick < 0.77) {
        gardenLot(f, u, u + len, max_depth);
      } else if (pick < 0.87) {
        parkingLot(f, u, u + len);
      } else {
        plazaLot(f, u, u + len, max_depth);
      }
      u += len;
    }
  }

  void frontBoundary(const Frontage& f, double u0, double u1) {
    const double pick = rng_.uniform();
    const double gate = rng_.uniform(u0 + 1.0, std::max(u0 + 1.5, u1 - 3.0));
    for (const auto& [a, b] : {std::pair<double, double>{u0 + 0.2, gate},
                               std::pair<double, double>{gate + 1.5, u1 - 0.2}}) {
      if (b - a < 0.5) continue;
      if (pick < 0.45) {
        addHedge(f, a, b, 0.5);
      } else if (pick < 0.88) {
        addFence(f, a, b, 0.3);
      }
    }
  }

  void buildingLot(const Frontage& f, double u0, double u1, double max_depth) {
    const double setback = rng_.chance(0.4) ? rng_.uniform(0.0, 1.0) : rng_.uniform(1.5, 6.0);
    if (setback >= 1.5) {
      paintFront(f, u0, u1, 0.0, setback,
                 rng_.chance(0.6) ? GroundKind::kTerrain : GroundKind::kOtherGround);
      frontBoundary(f, u0, u1);
      for (int i = rng_.integer(0, 3); i > 0; --i) {
        addBush(f, rng_.uniform(u0 + 1, u1 - 1), rng_.uniform(1.0, setback - 0.3));
      }
    } else {
      paintFront(f, u0, u1, 0.0, setback + 0.01, GroundKind::kOtherGround);
    }
    const double g0 = rng_.chance(0.5) ? 0.0 : rng_.uniform(0.5, 2.5);
    const double g1 = rng_.chance(0.5) ? 0.0 : rng_.uniform(0.5, 2.5);
    const double depth = rng_.uniform(9.0, max_depth - setback + 2.0);
    const double height = rng_.chance(0.3) ? rng_.uniform(4.0, 8.0) : rng_.uniform(8.0, 21.0);
    addBuilding(f, u0 + g0, u1 - g1, setback, setback + depth, height);
  }

  void addBuilding(const Frontage& f, double u0, double u1, double v0, double v1, double height) {
    if (u1 - u0 < 3.0) return;
    const float wall = drawReflectivity(Material::kFacade, rng_);
    frontBox(f, u0, u1, v0, v1, 0.0, height, kBuilding, Material::kFacade, wall);
    // Windows: glass set slightly proud of the facade (the laser mostly passes through).
    const float glass = drawReflectivity(Material::kWindowGlass, rng_);
    const double spacing = rng_.uniform(2.4, 3.4), win_w = rng_.uniform(0.9, 1.5);
    const double floor_h = rng_.uniform(2.8, 3.3);
    for (double z = 1.0; z + 1.4 < height - 0.5; z += floor_h) {
      for (double u = u0 + 0.8; u + win_w < u1 - 0.5; u += spacing) {
        frontBox(f, u, u + win_w, v0 - 0.04, v0 + 0.02, z, z + 1.4, kBuilding,
                 Material::kWindowGlass, glass);
      }
    }
    // Balconies or a shop awning give the facade depth.
    if (rng_.chance(0.35) && height > 7.0) {
      for (double z = floor_h; z < height - 2.0; z += floor_h) {
        for (double u = u0 + 1.0; u + 3.0 < u1; u += rng_.uniform(5.0, 8.0)) {
          frontBox(f, u, u + 3.0, v0 - 1.2, v0, z, z + 0.15, kBuilding, Material::kFacade, wall);
          frontBox(f, u, u + 3.0, v0 - 1.2, v0 - 1.1, z + 0.15, z + 1.05, kBuilding,
                   Material::kFacade, wall * 0.9f);
        }
      }
    } else if (rng_.chance(0.3)) {
      frontBox(f, u0, u1, v0 - 1.5, v0, 3.0, 3.2, kBuilding, Material::kFacade, wall * 1.1f);
    }
    if (rng_.chance(0.4)) {  // roof storey set back
      frontBox(f, u0 + 1.0, u1 - 1.0, v0 + 1.5, v1 - 1.0, height, height + rng_.uniform(2, 3.5),
               kBuilding, Material::kFacade, wall);
    }
  }

  void gardenLot(const Frontage& f, double u0, double u1, double max_depth) {
    paintFront(f, u0, u1, 0.0, max_depth, GroundKind::kTerrain);
    frontBoundary(f, u0, u1);
    const int trees = rng_.integer(2, 5);
    for (int i = 0; i < trees; ++i) {
      const Eigen::Vector2d p = at(f, rng_.uniform(u0 + 2, u1 - 2), rng_.uniform(3.0, max_depth));
      addTree(p.x(), p.y(), rng_.uniform(0.8, 1.3));
    }
    for (int i = rng_.integer(1, 5); i > 0; --i) {
      addBush(f, rng_.uniform(u0 + 1, u1 - 1), rng_.uniform(1.0, max_depth - 2));
    }
    if (rng_.chance(0.5)) {
      const double v0 = rng_.uniform(8.0, 12.0);
      addBuilding(f, u0 + rng_.uniform(1, 3), u1 - rng_.uniform(1, 3), v0, v0 + rng_.uniform(8, 12),
                  rng_.uniform(4, 10));
    }
  }

  void parkingLot(const Frontage& f, double u0, double u1) {
    const double depth = 12.0;
    paintFront(f, u0, u1, 0.0, depth, GroundKind::kParking);
    paintFront(f, u0, u1, depth, depth + 1.5, GroundKind::kOtherGround);
    addFence(f, u0, u1, depth + 0.5);
    const double heading = yawOf(f) + (f.away.y() > 0 || f.away.x() > 0 ? 0.5 : -0.5) * kPi;
    for (double u = u0 + 1.5; u < u1 - 1.5; u += rng_.uniform(2.5, 2.9)) {
      if (!rng_.chance(0.65)) continue;
      const Eigen::Vector2d p = at(f, u, rng_.uniform(6.5, 7.5));
      addCar(V(p.x(), p.y(), 0), heading + (rng_.chance(0.5) ? 0.0 : kPi) + rng_.normal(0, 0.04),
             0.0);
    }
  }

  void plazaLot(const Frontage& f, double u0, double u1, double max_depth) {
    paintFront(f, u0, u1, 0.0, max_depth, GroundKind::kOtherGround);
    for (double u = u0 + 1.0; u < u1 - 1.0; u += rng_.uniform(3.0, 6.0)) {
      const Eigen::Vector2d p = at(f, u, 0.5);
      addPole(p.x(), p.y(), 0.06, rng_.uniform(0.8, 1.0));  // bollards
    }
    if (rng_.chance(0.6)) {
      const Eigen::Vector2d p = at(f, rng_.uniform(u0 + 2, u1 - 2), rng_.uniform(3, 8));
      addTree(p.x(), p.y(), rng_.uniform(0.8, 1.2));
    }
    const double v0 = rng_.uniform(9.0, max_depth - 2);
    addBuilding(f, u0 + 0.5, u1 - 0.5, v0, v0 + rng_.uniform(8, 14), rng_.uniform(6, 18));
  }

  // ---- vegetation, fences, poles ------------------------------------------------------------
  void addTree(double x, double y, double scale) {
    const float bark = drawReflectivity(Material::kBark, rng_);
    const float leaves = drawReflectivity(Material::kFoliage, rng_);
    const double trunk_r = rng_.uniform(0.1, 0.22) * scale;
    const double trunk_h = rng_.uniform(2.2, 4.0) * scale;
    const double crown = rng_.uniform(2.0, 3.8) * scale;
    addStatic(ScenePrimitive::cylinder(V(x, y, 0.5 * (trunk_h + crown * 0.6)), trunk_r,
                                       0.5 * (trunk_h + crown * 0.6), stuff(kTrunk),
                                       Material::kBark, bark));
    const int blobs = rng_.integer(2, 4);
    for (int i = 0; i < blobs; ++i) {
      const double r = crown * rng_.uniform(0.7, 1.0);
      const V c(x + rng_.normal(0, 0.35 * crown), y + rng_.normal(0, 0.35 * crown),
                trunk_h + 0.8 * crown + rng_.normal(0, 0.3 * crown));
      addStatic(ScenePrimitive::ellipsoid(
          c, V(r, r * rng_.uniform(0.8, 1.2), r * rng_.uniform(0.8, 1.2)), rng_.uniform(0, kPi),
          stuff(kVegetation), Material::kFoliage, leaves));
    }
  }

  void addBush(const Frontage& f, double u, double v) {
    const Eigen::Vector2d p = at(f, u, v);
    const double r = rng_.uniform(0.5, 1.4), h = rng_.uniform(0.5, 1.2);
    addStatic(ScenePrimitive::ellipsoid(
        V(p.x(), p.y(), 0.6 * h), V(r, r * rng_.uniform(0.7, 1.3), h), rng_.uniform(0, kPi),
        stuff(kVegetation), Material::kFoliage, drawReflectivity(Material::kFoliage, rng_)));
  }

  void addHedge(const Frontage& f, double u0, double u1, double v) {
    const double h = rng_.uniform(0.8, 2.0), half_w = rng_.uniform(0.3, 0.6);
    const float leaves = drawReflectivity(Material::kFoliage, rng_);
    frontBox(f, u0, u1, v - half_w, v + half_w, 0.0, h, kVegetation, Material::kFoliage, leaves);
    for (double u = u0 + 0.6; u < u1 - 0.6; u += rng_.uniform(1.0, 2.0)) {
      const Eigen::Vector2d p = at(f, u, v);
      addStatic(ScenePrimitive::ellipsoid(V(p.x(), p.y(), h), V(0.7, half_w, 0.25), yawOf(f),
                                          stuff(kVegetation), Material::kFoliage, leaves));
    }
  }

  void addFence(const Frontage& f, double u0, double u1, double v) {
    const double h = rng_.uniform(0.9, 1.9);
    const float wood = drawReflectivity(Material::kFenceWood, rng_);
    frontBox(f, u0, u1, v - 0.03, v + 0.03, 0.05, h, kFence, Material::kFenceWood, wood);
    for (double u = u0; u <= u1; u += 2.5) {
      const Eigen::Vector2d p = at(f, u, v);
      addStatic(ScenePrimitive::cylinder(V(p.x(), p.y(), 0.5 * (h + 0.1)), 0.05, 0.5 * (h + 0.1),
                                         stuff(kFence), Material::kFenceWood, wood));
    }
  }

  void addPole(double x, double y, double radius, double height) {
    addStatic(ScenePrimitive::cylinder(V(x, y, 0.5 * height), radius, 0.5 * height, stuff(kPole),
                                       Material::kPoleMetal,
                                       drawReflectivity(Material::kPoleMetal, rng_)));
  }

  // Street lamp with its arm reaching over the road (towards -side * y).
  void addLamp(double x, double y, double side) {
    const double h = rng_.uniform(6.0, 9.0), r = rng_.uniform(0.08, 0.13);
    const float metal = drawReflectivity(Material::kPoleMetal, rng_);
    addStatic(ScenePrimitive::cylinder(V(x, y, 0.5 * h), r, 0.5 * h, stuff(kPole),
                                       Material::kPoleMetal, metal));
    addStatic(ScenePrimitive::box(V(x, y - side * 0.8, h - 0.1), V(0.05, 0.8, 0.05), 0.0,
                                  stuff(kPole), Material::kPoleMetal, metal));
    addStatic(ScenePrimitive::box(V(x, y - side * 1.6, h - 0.2), V(0.18, 0.3, 0.08), 0.0,
                                  stuff(kPole), Material::kPoleMetal, metal * 1.2f));
  }

  // Sign facing traffic that drives along `heading`.
  void addSign(double x, double y, double heading) {
    const double h = rng_.uniform(2.2, 3.0);
    addPole(x, y, 0.04, h + 0.3);
    const float face = drawReflectivity(Material::kSignFace, rng_);
    const double size = rng_.uniform(0.3, 0.45);
    const V c(x - 0.04 * std::cos(heading), y - 0.04 * std::sin(heading), h);
    if (rng_.chance(0.5)) {
      addStatic(ScenePrimitive::box(c, V(0.02, size, size), heading, stuff(kTrafficSign),
                                    Material::kSignFace, face));
    } else {
      addStatic(ScenePrimitive::ellipsoid(c, V(0.025, size, size), heading, stuff(kTrafficSign),
                                          Material::kSignFace, face));
    }
    if (rng_.chance(0.35)) {  // a second plate below
      addStatic(ScenePrimitive::box(c - V(0, 0, size + 0.2), V(0.02, size, 0.15), heading,
                                    stuff(kTrafficSign), Material::kSignFace,
                                    drawReflectivity(Material::kSignFace, rng_)));
    }
  }

  void addTrafficLight(double x, double y, double heading) {
    addPole(x, y, 0.08, 4.2);
    addStatic(
        ScenePrimitive::box(V(x - 0.15 * std::cos(heading), y - 0.15 * std::sin(heading), 3.5),
                            V(0.15, 0.2, 0.45), heading, stuff(kTrafficSign), Material::kSignFace,
                            drawReflectivity(Material::kSignFace, rng_)));
  }

  void buildStreetFurniture() {
    for (double s : {-1.0, 1.0}) {
      const double heading = s > 0 ? kPi : 0.0;
      for (const auto& [x0, x1] : mainBlocks()) {
        for (double x = x0 + rng_.uniform(3, 15); x < x1 - 2; x += rng_.uniform(24, 34)) {
          addLamp(x, s * (curb_ + 0.45), s);
        }
        for (double x = x0 + rng_.uniform(5, 25); x < x1 - 2; x += rng_.uniform(25, 45)) {
          addSign(x, s * (curb_ + 0.35), heading);
        }
      }
    }
    for (const auto& c : crosses_) {
      for (double sx : {-1.0, 1.0}) {
        for (double sy : {-1.0, 1.0}) {
          const double x = c.x + sx * (c.half_width + 0.5), y = sy * (curb_ + 0.5);
          // Main-street traffic approaching this corner faces the light.
          addTrafficLight(x, y, sx < 0 ? 0.0 : kPi);
          if (rng_.chance(0.7)) addSign(x + sx * 2.0, y + sy * 0.3, sy < 0 ? kPi / 2 : -kPi / 2);
        }
      }
    }
  }

  // ---- things ---------------------------------------------------------------------------------
  uint32_t newLabel(uint16_t semantic) {
    return PanopticLabels::compose(semantic, next_instance_++);
  }

  void addThing(std::vector<ScenePrimitive> parts, uint32_t label, const V& position,
                double heading, double speed) {
    SceneThing t;
    t.label = label;
    t.parts = std::move(parts);
    t.position = position;
    t.heading = heading;
    t.speed = speed;
    scene_.things.push_back(std::move(t));
  }

  CarBody randomBody() {
    const double p = rng_.uniform();
    return p < 0.4   ? CarBody::kSedan
           : p < 0.7 ? CarBody::kHatchback
           : p < 0.9 ? CarBody::kSuv
                     : CarBody::kVan;
  }

  double addCar(const V& position, double heading, double speed) {
    const uint32_t label = newLabel(speed > 0 ? kMovingCar : kCar);
    auto parts = carParts(randomBody(), label, rng_);
    const double length = partsLength(parts);
    addThing(std::move(parts), label, position, heading, speed);
    return length;
  }

  double addLarge(LargeVehicle kind, const V& position, double heading, double speed) {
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

  void addRider(bool motorcycle, const V& position, double heading, double speed) {
    const uint32_t vehicle = newLabel(motorcycle ? kMotorcycle : kBicycle);
    addThing(motorcycle ? motorcycleParts(vehicle, rng_) : bicycleParts(vehicle, rng_), vehicle,
             position, heading, speed);
    const uint16_t rider_sem = motorcycle ? (speed > 0 ? kMovingMotorcyclist : kMotorcyclist)
                                          : (speed > 0 ? kMovingBicyclist : kBicyclist);
    const uint32_t rider = newLabel(rider_sem);
    addThing(riderParts(motorcycle, rider, rng_), rider, position, heading, speed);
  }

  void addPerson(const V& position, double heading, double speed) {
    const uint32_t label = newLabel(speed > 0 ? kMovingPerson : kPerson);
    addThing(personParts(label, speed > 0 ? rng_.uniform(-1, 1) : rng_.uniform(-0.3, 0.3), rng_),
             label, position, heading, speed);
  }

  void placeParkedVehicles() {
    truck_placed_ = false;
    for (double s : {-1.0, 1.0}) {
      const double heading = s > 0 ? kPi : 0.0;
      // Parked close to the kerb, as people do.
      const double y = s * (curb_ - 1.0);
      for (const auto& strip : parking_[sideIndex(s)]) {
        if (!strip.has_parking) continue;
        double x = strip.x0 + rng_.uniform(0.5, 3.0);
        while (x < strip.x1 - 5.5) {
          const double pick = rng_.uniform();
          // The one guaranteed truck stands ahead on the far side, not beside the ego.
          const bool truck_spot = s > 0 && x > o_.route_length + 12.0;
          double length = 4.5;
          const V at_slot(x + 3.0, y - s * std::abs(rng_.normal(0, 0.08)), 0.0);
          if (!truck_placed_ && truck_spot && pick < 0.5) {
            length = addLarge(LargeVehicle::kTruck, at_slot + V(2.0, 0, 0), heading, 0.0) + 1.0;
            truck_placed_ = true;
          } else if (pick < 0.78) {
            length = addCar(at_slot, heading + rng_.normal(0, 0.03), 0.0);
          } else if (pick < 0.81) {
            length = addLarge(rng_.chance(0.5) ? LargeVehicle::kTrailer : LargeVehicle::kTruck,
                              at_slot + V(2.5, 0, 0), heading, 0.0) +
                     1.0;
          } else if (pick < 0.85) {
            const uint32_t label = newLabel(kMotorcycle);
            addThing(motorcycleParts(label, rng_), label, at_slot - V(1.5, 0, 0),
                     heading + rng_.normal(0.3, 0.1), 0.0);
            length = 1.5;
          }
          x += length + rng_.uniform(0.6, 2.5);
        }
      }
    }
    // Kerbside parking along the crossing streets.
    for (const auto& c : crosses_) {
      for (double sx : {-1.0, 1.0}) {
        for (double sy : {-1.0, 1.0}) {
          const double x = c.x + sx * (c.half_width - 1.1);
          for (double d = curb_ + sidewalk_w_ + rng_.uniform(8, 14); d < 60.0;
               d += rng_.uniform(5.5, 9.0)) {
            if (rng_.chance(0.5)) {
              addCar(V(x + rng_.normal(0, 0.08), sy * d, 0),
                     sx * sy > 0 ? kPi / 2 : -kPi / 2 + rng_.normal(0, 0.03), 0.0);
            }
          }
        }
      }
    }
    // Parked bicycles in small groups at the back of the sidewalks, a parked motorcycle.
    for (int g = 0; g < 2; ++g) {
      const double s = g % 2 == 0 ? -1.0 : 1.0;
      double x = rng_.uniform(-5.0, o_.route_length + 25.0);
      if (nearCrossing(x, 1.0)) x += 15.0;
      const double y = s * (curb_ + sidewalk_w_ - 0.8);
      for (int i = rng_.integer(2, 4); i > 0; --i, x += 0.65) {
        const uint32_t label = newLabel(kBicycle);
        addThing(bicycleParts(label, rng_), label, V(x, y, curb_h_),
                 s * kPi / 2 + rng_.normal(0, 0.05), 0.0);
      }
    }
    const double mx = rng_.uniform(o_.route_length + 5.0, o_.route_length + 30.0);
    const uint32_t label = newLabel(kMotorcycle);
    addThing(motorcycleParts(label, rng_), label, V(mx, -(curb_ + 0.8), curb_h_),
             rng_.normal(0.4, 0.2), 0.0);
  }

  // Vehicles in one lane form a queue: same speed, gaps between them, so none overlap.
  enum class Vehicle { kCar, kBus, kTrailer, kTruck, kMotorcyclist };

  // `spacing` = +1 lines the queue up towards +x from `x`, -1 towards -x.
  void placeQueue(const std::vector<Vehicle>& queue, double x, double spacing, double heading,
                  double y, double speed) {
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

  void placeTraffic() {
    const double oncoming_y = 0.5 * lane_w_ + (lanes_ == 2 && rng_.chance(0.5) ? lane_w_ : 0.0);
    // Oncoming queue passes the ego during the sequence; it starts with the motorcyclist(s) so
    // that they are close and seen, then cars, a bus or trailer and sometimes a truck.
    std::vector<Vehicle> oncoming(std::max(0, o_.motorcyclists), Vehicle::kMotorcyclist);
    for (int i = 0; i < (o_.moving_cars + 1) / 2; ++i) oncoming.push_back(Vehicle::kCar);
    const std::size_t large_at = std::min<std::size_t>(oncoming.size(), 2);
    oncoming.insert(oncoming.begin() + static_cast<std::ptrdiff_t>(large_at),
                    rng_.chance(0.6) ? Vehicle::kBus : Vehicle::kTrailer);
    // Every sequence gets a truck: parked ahead, or else at the end of the oncoming queue.
    if (!truck_placed_ || rng_.chance(0.5)) oncoming.push_back(Vehicle::kTruck);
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
    for (int i = 0; i < o_.bicyclists; ++i) {
      const double s = i % 2 == 0 ? -1.0 : 1.0;
      const double speed = rng_.uniform(3.0, 6.0);
      const double x =
          s < 0 ? rng_.uniform(8.0, 25.0) + std::max(0.0, o_.ego_speed - speed) * duration
                : rng_.uniform(5.0, o_.route_length + 30.0);
      addRider(false, V(x, s * (road_half_ - 0.7), 0), s > 0 ? kPi : 0.0, speed);
    }
  }

  void placePeople() {
    int placed = 0;
    // A group waiting at each crossing near the route, walkers along the sidewalks.
    for (const auto& c : crosses_) {
      if (placed >= o_.pedestrians) break;
      const double sx = rng_.chance(0.5) ? -1.0 : 1.0, sy = rng_.chance(0.5) ? -1.0 : 1.0;
      const V corner(c.x + sx * (c.half_width + 0.5 * sidewalk_w_), sy * (curb_ + 1.0), curb_h_);
      for (int i = rng_.integer(3, 7); i > 0 && placed < o_.pedestrians; --i, ++placed) {
        addPerson(corner + V(rng_.normal(0, 0.9), sy * rng_.uniform(0, 2.5), 0),
                  rng_.uniform(0, 2 * kPi), 0.0);
      }
    }
    while (placed < o_.pedestrians) {
      const double s = rng_.chance(0.5) ? -1.0 : 1.0;
      const double x = rng_.uniform(-25.0, o_.route_length + 45.0);
      const double y = s * (curb_ + rng_.uniform(0.6, sidewalk_w_ - 0.4));
      const bool walking = rng_.chance(0.6);
      const double heading = rng_.chance(0.5) ? 0.0 : kPi;
      addPerson(V(x, y, curb_h_), walking ? heading : rng_.uniform(0, 2 * kPi),
                walking ? rng_.uniform(1.0, 1.6) : 0.0);
      ++placed;
    }
  }

  struct ParkingStrip {
    double x0, x1;
    bool has_parking;
  };

  SimRandom rng_;
  StreetSceneOptions o_;
  SimulatedScene scene_;
  uint32_t next_instance_ = 1;
  bool truck_placed_ = false;
  double x_min_ = 0, x_max_ = 0, y_extent_ = 0;
  int lanes_ = 1;
  double lane_w_ = 3.3, road_half_ = 3.3, park_w_ = 2.3, curb_ = 5.6, sidewalk_w_ = 3.0;
  double curb_h_ = 0.12, ego_y_ = -1.6;
  double verge_[2] = {0, 0};
  std::vector<CrossStreet> crosses_;
  std::vector<ParkingStrip> parking_[2];
};

}  // namespace

SimulatedScene generateStreetScene(uint64_t seed, const StreetSceneOptions& options) {
  return StreetBuilder(seed, options).build();
}

}  // namespace lps
