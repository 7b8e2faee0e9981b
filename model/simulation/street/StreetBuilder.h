#pragma once
// The street scene generator's one class, in several files by concern (layout and ground,
// lots along the frontages, static solids, traffic and people). Private to model/simulation:
// callers use generateStreetScene().

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "model/simulation/SimRandom.h"
#include "model/simulation/SimulatedScene.h"
#include "model/simulation/StreetSceneGenerator.h"
#include "model/simulation/ThingShapes.h"

namespace lps::street {

// SemanticKITTI raw ids used by the generator.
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

constexpr double kPi = 3.14159265358979323846;
// Depth of the main street's lots next to a crossing; the crossing street's own lots start
// behind them.
constexpr double kCornerLotDepth = 10.0;

// A street edge with lots behind it: u runs along the street, v away from it.
struct Frontage {
  Eigen::Vector2d origin;
  Eigen::Vector2d along;
  Eigen::Vector2d away;
  double length = 0.0;
};

struct CrossStreet {
  double x = 0.0;
  double half_width = 4.0;
};

// What lines one block of the main street: the mix of lots behind the sidewalk.
enum class BlockKind { kHouses, kTownCentre, kFields, kWoodland, kCarPark };

// The strip between the driving lanes and the kerb, per block and side: parking bays, more
// road, a wider sidewalk that reaches the lanes, or a grass strip with trees (residential
// streets of Karlsruhe, where KITTI drove, often have one).
enum class StripUse { kParking, kRoad, kSidewalk, kGrass };

struct ParkingStrip {
  double x0 = 0.0, x1 = 0.0;
  StripUse use = StripUse::kRoad;
};

class StreetBuilder {
 public:
  StreetBuilder(uint64_t seed, const StreetSceneOptions& options);
  SimulatedScene build();

 private:
  using V = Eigen::Vector3d;

  // ---- layout and ground (StreetLayout.cpp) ----
  void chooseLayout();
  void chooseCrossSection();
  void chooseCrossings();
  void paintRoads();
  void paintMarkings();
  void buildSidewalks();
  void buildRelief();
  double lotFront(int side) const { return curb_ + sidewalk_w_[side] + verge_[side]; }
  // Junctions and the streets crossing the main one take the wider of its two sidewalks.
  double widestSidewalk() const { return std::max(sidewalk_w_[0], sidewalk_w_[1]); }
  static int sideIndex(double s) { return s > 0 ? 1 : 0; }
  std::vector<std::pair<double, double>> mainBlocks() const;
  bool nearCrossing(double x, double clearance) const;

  // ---- lots (StreetLots.cpp) ----
  void buildFrontages();
  BlockKind chooseBlockKind();
  void fillLots(const Frontage& f, double max_depth, BlockKind kind);
  // Returns where its 1.5 m gate starts along the frontage.
  double frontBoundary(const Frontage& f, double u0, double u1, double v);
  void buildingLot(const Frontage& f, double u0, double u1, double max_depth, bool town);
  void gardenLot(const Frontage& f, double u0, double u1, double max_depth);
  void parkingLot(const Frontage& f, double u0, double u1);
  void plazaLot(const Frontage& f, double u0, double u1, double max_depth);
  void fieldLot(const Frontage& f, double u0, double u1, double max_depth);
  void woodlandLot(const Frontage& f, double u0, double u1, double max_depth);
  void streetTrees(const Frontage& verge, int side, double x0, double x1);
  void grassStripTrees(int side);
  void backdrop(const Frontage& f);
  void closeStreetEnds();

  // ---- static solids (StreetSolids.cpp) ----
  // Static solids are collected standing on z = 0 and put onto the relief once the ground is
  // painted (the relief's bumps depend on where paved ground ends).
  void addStatic(const ScenePrimitive& p);
  void addBoxXY(double x0, double y0, double x1, double y1, double z0, double z1, uint16_t sem,
                Material m, float r);
  static Eigen::Vector2d at(const Frontage& f, double u, double v) {
    return f.origin + u * f.along + v * f.away;
  }
  static double yawOf(const Frontage& f);
  void frontBox(const Frontage& f, double u0, double u1, double v0, double v1, double z0, double z1,
                uint16_t sem, Material m, float r);
  void paintFront(const Frontage& f, double u0, double u1, double v0, double v1, GroundKind k);
  void addBuilding(const Frontage& f, double u0, double u1, double v0, double v1, double height);
  void addTree(double x, double y, double scale);
  void addConifer(double x, double y, double scale);
  void addBush(const Frontage& f, double u, double v);
  void addHedge(const Frontage& f, double u0, double u1, double v);
  void addFence(const Frontage& f, double u0, double u1, double v);
  void addWall(const Frontage& f, double u0, double u1, double v);
  void addPole(double x, double y, double radius, double height);
  void addLamp(double x, double y, double side);
  void addSign(double x, double y, double heading);
  void addTrafficLight(double x, double y, double heading);
  void buildStreetFurniture();
  void placeOnRelief();

  // ---- things (StreetTraffic.cpp) ----
  uint32_t newLabel(uint16_t semantic);
  void addThing(std::vector<ScenePrimitive> parts, uint32_t label, const V& position,
                double heading, double speed);
  CarBody randomBody();
  double addCar(const V& position, double heading, double speed);
  double addLarge(LargeVehicle kind, const V& position, double heading, double speed);
  void addRider(bool motorcycle, const V& position, double heading, double speed);
  void addPerson(const V& position, double heading, double speed);
  void placeParkedVehicles();
  enum class Vehicle { kCar, kBus, kTrailer, kTruck, kMotorcyclist };
  void placeQueue(const std::vector<Vehicle>& queue, double x, double spacing, double heading,
                  double y, double speed);
  void placeTraffic();
  void placePeople();

  SimRandom rng_;
  StreetSceneOptions o_;
  SimulatedScene scene_;
  StreetKind kind_ = StreetKind::kResidential;
  uint32_t next_instance_ = 1;
  double x_min_ = 0, x_max_ = 0, y_extent_ = 0;
  int lanes_ = 1;
  double lane_w_ = 3.3, road_half_ = 3.3, park_w_ = 2.3, curb_ = 5.6;
  double sidewalk_w_[2] = {3.0, 3.0};
  double curb_h_ = 0.12, ego_y_ = -1.6;
  double median_ = 0.0;  // half width of a planted median strip between the directions
  double verge_[2] = {0, 0};
  std::vector<CrossStreet> crosses_;
  std::vector<ParkingStrip> parking_[2];

  // A static solid before it is put on the relief. Solids of one group (a building and its
  // windows) are lifted together by the lowest ground under the group's footprint.
  struct PendingSolid {
    ScenePrimitive solid;
    int group = -1;
  };
  struct LiftGroup {
    Eigen::Vector2d corners[4];
  };
  std::vector<PendingSolid> pending_;
  std::vector<LiftGroup> groups_;
  int open_group_ = -1;
};

}  // namespace lps::street
