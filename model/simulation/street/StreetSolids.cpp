// The static solids of a street scene (buildings, vegetation, fences and walls, poles, signs,
// lamps) and how they are put onto the ground's relief.

#include <algorithm>
#include <cmath>

#include "model/simulation/street/StreetBuilder.h"

namespace lps::street {
namespace {

constexpr double kMaxPiece = 2.5;  // metres: long solids are split so they follow the relief
constexpr double kSink = 0.15;     // metres that ground-standing solids reach below the ground

double bottomOf(const ScenePrimitive& p) { return p.center.z() - p.half_size.z(); }

// Extends a box or cylinder that stands on the ground downwards by `depth`.
void sinkBase(ScenePrimitive& p, double depth) {
  if (p.shape == PrimitiveShape::kEllipsoid || bottomOf(p) > 0.01) return;
  p.half_size.z() += 0.5 * depth;
  p.center.z() -= 0.5 * depth;
}

}  // namespace

void StreetBuilder::addStatic(const ScenePrimitive& p) { pending_.push_back({p, open_group_}); }

void StreetBuilder::addBoxXY(double x0, double y0, double x1, double y1, double z0, double z1,
                             uint16_t sem, Material m, float r) {
  addStatic(ScenePrimitive::box(V(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * (z0 + z1)),
                                V(0.5 * (x1 - x0), 0.5 * (y1 - y0), 0.5 * (z1 - z0)), 0.0, sem, m,
                                r));
}

double StreetBuilder::yawOf(const Frontage& f) { return std::atan2(f.along.y(), f.along.x()); }

void StreetBuilder::frontBox(const Frontage& f, double u0, double u1, double v0, double v1,
                             double z0, double z1, uint16_t sem, Material m, float r) {
  const Eigen::Vector2d c = at(f, 0.5 * (u0 + u1), 0.5 * (v0 + v1));
  addStatic(ScenePrimitive::box(
      V(c.x(), c.y(), 0.5 * (z0 + z1)),
      V(0.5 * std::abs(u1 - u0), 0.5 * std::abs(v1 - v0), 0.5 * (z1 - z0)), yawOf(f), sem, m, r));
}

void StreetBuilder::paintFront(const Frontage& f, double u0, double u1, double v0, double v1,
                               GroundKind k) {
  const Eigen::Vector2d a = at(f, u0, v0), b = at(f, u1, v1);
  scene_.ground.paint(std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::max(a.x(), b.x()),
                      std::max(a.y(), b.y()), k);
}

void StreetBuilder::addBuilding(const Frontage& f, double u0, double u1, double v0, double v1,
                                double height) {
  if (u1 - u0 < 3.0) return;
  // The building and everything on its facade are lifted together onto the lowest ground
  // under its footprint, so the windows stay on the wall.
  LiftGroup group;
  group.corners[0] = at(f, u0, v0);
  group.corners[1] = at(f, u1, v0);
  group.corners[2] = at(f, u0, v1);
  group.corners[3] = at(f, u1, v1);
  groups_.push_back(group);
  open_group_ = static_cast<int>(groups_.size()) - 1;
  const float wall = drawReflectivity(Material::kFacade, rng_);
  frontBox(f, u0, u1, v0, v1, 0.0, height, kBuilding, Material::kFacade, wall);
  // Plinth and cornice give the facade depth at its foot and top.
  frontBox(f, u0, u1, v0 - 0.06, v0, 0.0, rng_.uniform(0.4, 0.8), kBuilding, Material::kFacade,
           wall * 0.85f);
  if (rng_.chance(0.5)) {
    frontBox(f, u0, u1, v0 - 0.25, v0, height - 0.35, height, kBuilding, Material::kFacade,
             wall * 1.05f);
  }
  // Windows: glass set slightly proud of the facade (the laser mostly passes through), with
  // pilasters between every few of them.
  const float glass = drawReflectivity(Material::kWindowGlass, rng_);
  const double spacing = rng_.uniform(2.4, 3.4), win_w = rng_.uniform(0.9, 1.5);
  const double floor_h = rng_.uniform(2.8, 3.3);
  for (double z = 1.0; z + 1.4 < height - 0.5; z += floor_h) {
    for (double u = u0 + 0.8; u + win_w < u1 - 0.5; u += spacing) {
      frontBox(f, u, u + win_w, v0 - 0.04, v0 + 0.02, z, z + 1.4, kBuilding, Material::kWindowGlass,
               glass);
    }
  }
  if (rng_.chance(0.4)) {
    const double every = spacing * rng_.integer(1, 3);
    for (double u = u0 + 0.8 - 0.5 * (spacing - win_w); u < u1; u += every) {
      frontBox(f, std::max(u0, u - 0.2), std::min(u1, u + 0.2), v0 - 0.12, v0, 0.0, height,
               kBuilding, Material::kFacade, wall);
    }
  }
  // Balconies or a shop awning.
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
  open_group_ = -1;
}

void StreetBuilder::addTree(double x, double y, double scale) {
  const float bark = drawReflectivity(Material::kBark, rng_);
  const float leaves = drawReflectivity(Material::kFoliage, rng_);
  const double trunk_r = rng_.uniform(0.1, 0.22) * scale;
  const double trunk_h = rng_.uniform(1.8, 3.5) * scale;
  const double crown = rng_.uniform(2.0, 3.8) * scale;
  addStatic(ScenePrimitive::cylinder(V(x, y, 0.5 * (trunk_h + crown * 0.6)), trunk_r,
                                     0.5 * (trunk_h + crown * 0.6), kTrunk, Material::kBark, bark));
  const int blobs = rng_.integer(2, 4);
  for (int i = 0; i < blobs; ++i) {
    const double r = crown * rng_.uniform(0.7, 1.0);
    const V c(x + rng_.normal(0, 0.35 * crown), y + rng_.normal(0, 0.35 * crown),
              trunk_h + 0.8 * crown + rng_.normal(0, 0.3 * crown));
    addStatic(
        ScenePrimitive::ellipsoid(c, V(r, r * rng_.uniform(0.8, 1.2), r * rng_.uniform(0.8, 1.2)),
                                  rng_.uniform(0, kPi), kVegetation, Material::kFoliage, leaves));
  }
}

void StreetBuilder::addConifer(double x, double y, double scale) {
  const double height = rng_.uniform(8.0, 16.0) * scale;
  const double base = rng_.uniform(1.8, 3.0) * scale;
  addStatic(ScenePrimitive::cylinder(V(x, y, 0.5 * height), rng_.uniform(0.12, 0.25) * scale,
                                     0.5 * height, kTrunk, Material::kBark,
                                     drawReflectivity(Material::kBark, rng_)));
  const float needles = drawReflectivity(Material::kFoliage, rng_) * 0.9f;
  // Tiers narrowing towards the top, from about a fifth of the height up.
  for (int tier = 0; tier < 4; ++tier) {
    const double share = tier / 4.0;
    const double r = base * (1.0 - 0.7 * share);
    const double z = height * (0.25 + 0.6 * share);
    addStatic(ScenePrimitive::ellipsoid(V(x, y, z), V(r, r, 0.22 * height), 0.0, kVegetation,
                                        Material::kFoliage, needles));
  }
}

void StreetBuilder::addBush(const Frontage& f, double u, double v) {
  const Eigen::Vector2d p = at(f, u, v);
  const double r = rng_.uniform(0.5, 1.5), h = rng_.uniform(0.5, 1.4);
  addStatic(ScenePrimitive::ellipsoid(V(p.x(), p.y(), 0.6 * h), V(r, r * rng_.uniform(0.7, 1.3), h),
                                      rng_.uniform(0, kPi), kVegetation, Material::kFoliage,
                                      drawReflectivity(Material::kFoliage, rng_)));
}

void StreetBuilder::addHedge(const Frontage& f, double u0, double u1, double v) {
  const double h = rng_.uniform(0.9, 2.2), half_w = rng_.uniform(0.35, 0.7);
  const float leaves = drawReflectivity(Material::kFoliage, rng_);
  frontBox(f, u0, u1, v - half_w, v + half_w, 0.0, h, kVegetation, Material::kFoliage, leaves);
  for (double u = u0 + 0.6; u < u1 - 0.6; u += rng_.uniform(1.0, 2.0)) {
    const Eigen::Vector2d p = at(f, u, v);
    addStatic(ScenePrimitive::ellipsoid(V(p.x(), p.y(), h), V(0.7, half_w, 0.25), yawOf(f),
                                        kVegetation, Material::kFoliage, leaves));
  }
}

void StreetBuilder::addFence(const Frontage& f, double u0, double u1, double v) {
  // Solid boards, a wooden lattice or a metal railing, each with its posts.
  const double pick = rng_.uniform();
  const Material panel = pick < 0.4    ? Material::kFenceWood
                         : pick < 0.75 ? Material::kFenceLattice
                                       : Material::kFenceMetal;
  const double h = panel == Material::kFenceMetal ? rng_.uniform(0.9, 1.4) : rng_.uniform(1.0, 2.0);
  const float face = drawReflectivity(panel, rng_);
  frontBox(f, u0, u1, v - 0.03, v + 0.03, 0.05, h, kFence, panel, face);
  if (panel == Material::kFenceMetal) {
    frontBox(f, u0, u1, v - 0.04, v + 0.04, h - 0.06, h, kFence, Material::kPoleMetal, face);
  }
  const double post_every = panel == Material::kFenceMetal ? 2.0 : 2.5;
  for (double u = u0; u <= u1; u += post_every) {
    const Eigen::Vector2d p = at(f, u, v);
    addStatic(ScenePrimitive::cylinder(V(p.x(), p.y(), 0.5 * (h + 0.1)), 0.05, 0.5 * (h + 0.1),
                                       kFence, Material::kFenceWood, face));
  }
}

void StreetBuilder::addWall(const Frontage& f, double u0, double u1, double v) {
  // Low garden walls count as fence in SemanticKITTI.
  const double h = rng_.uniform(0.5, 1.2);
  frontBox(f, u0, u1, v - 0.12, v + 0.12, 0.0, h, kFence, Material::kPavement,
           drawReflectivity(Material::kPavement, rng_) * 0.85f);
}

void StreetBuilder::addPole(double x, double y, double radius, double height) {
  addStatic(ScenePrimitive::cylinder(V(x, y, 0.5 * height), radius, 0.5 * height, kPole,
                                     Material::kPoleMetal,
                                     drawReflectivity(Material::kPoleMetal, rng_)));
}

// Street lamp with its arm reaching over the road (towards -side * y).
void StreetBuilder::addLamp(double x, double y, double side) {
  const double h = rng_.uniform(6.0, 9.0), r = rng_.uniform(0.08, 0.13);
  const float metal = drawReflectivity(Material::kPoleMetal, rng_);
  addStatic(
      ScenePrimitive::cylinder(V(x, y, 0.5 * h), r, 0.5 * h, kPole, Material::kPoleMetal, metal));
  addStatic(ScenePrimitive::box(V(x, y - side * 0.8, h - 0.1), V(0.05, 0.8, 0.05), 0.0, kPole,
                                Material::kPoleMetal, metal));
  addStatic(ScenePrimitive::box(V(x, y - side * 1.6, h - 0.2), V(0.18, 0.3, 0.08), 0.0, kPole,
                                Material::kPoleMetal, metal * 1.2f));
}

// Sign facing traffic that drives along `heading`.
void StreetBuilder::addSign(double x, double y, double heading) {
  const double h = rng_.uniform(2.2, 3.0);
  addPole(x, y, 0.04, h + 0.3);
  const float face = drawReflectivity(Material::kSignFace, rng_);
  const double size = rng_.uniform(0.3, 0.45);
  const V c(x - 0.04 * std::cos(heading), y - 0.04 * std::sin(heading), h);
  if (rng_.chance(0.5)) {
    addStatic(ScenePrimitive::box(c, V(0.02, size, size), heading, kTrafficSign,
                                  Material::kSignFace, face));
  } else {
    addStatic(ScenePrimitive::ellipsoid(c, V(0.025, size, size), heading, kTrafficSign,
                                        Material::kSignFace, face));
  }
  if (rng_.chance(0.35)) {  // a second plate below
    addStatic(ScenePrimitive::box(c - V(0, 0, size + 0.2), V(0.02, size, 0.15), heading,
                                  kTrafficSign, Material::kSignFace,
                                  drawReflectivity(Material::kSignFace, rng_)));
  }
}

void StreetBuilder::addTrafficLight(double x, double y, double heading) {
  addPole(x, y, 0.08, 4.2);
  addStatic(ScenePrimitive::box(V(x - 0.15 * std::cos(heading), y - 0.15 * std::sin(heading), 3.5),
                                V(0.15, 0.2, 0.45), heading, kTrafficSign, Material::kSignFace,
                                drawReflectivity(Material::kSignFace, rng_)));
}

void StreetBuilder::buildStreetFurniture() {
  for (double s : {-1.0, 1.0}) {
    const double heading = s > 0 ? kPi : 0.0;
    // Poles and signs stand at the kerb, or on the verge where there is no sidewalk.
    const double kerb = s * (curb_ + (sidewalk_w_[sideIndex(s)] > 0 ? 0.45 : 0.8));
    for (const auto& [x0, x1] : mainBlocks()) {
      for (double x = x0 + rng_.uniform(3, 15); x < x1 - 2; x += rng_.uniform(24, 34)) {
        addLamp(x, kerb, s);
      }
      for (double x = x0 + rng_.uniform(5, 25); x < x1 - 2; x += rng_.uniform(25, 45)) {
        addSign(x, kerb - s * 0.1, heading);
      }
    }
  }
  if (median_ > 0.0) {
    // The planted median: trees and shrubs between the directions.
    const Frontage median{{x_min_, 0.0}, {1, 0}, {0, 1}, x_max_ - x_min_};
    for (double u = rng_.uniform(1.0, 5.0); u < median.length; u += rng_.uniform(3.0, 9.0)) {
      if (nearCrossing(x_min_ + u, 2.0)) continue;
      if (rng_.chance(0.4)) {
        addTree(x_min_ + u, rng_.uniform(-0.3, 0.3) * median_, rng_.uniform(0.7, 1.0));
      } else {
        addBush(median, u, rng_.uniform(-0.3, 0.3) * median_);
      }
    }
  }
  for (const auto& c : crosses_) {
    for (double sx : {-1.0, 1.0}) {
      for (double sy : {-1.0, 1.0}) {
        const double x = c.x + sx * (c.half_width + 0.5), y = sy * (curb_ + 0.5);
        // Main-street traffic approaching this corner faces the light (country tracks: a sign).
        if (kind_ != StreetKind::kCountryRoad) addTrafficLight(x, y, sx < 0 ? 0.0 : kPi);
        if (rng_.chance(0.7)) addSign(x + sx * 2.0, y + sy * 0.3, sy < 0 ? kPi / 2 : -kPi / 2);
      }
    }
  }
}

void StreetBuilder::placeOnRelief() {
  const GroundRelief& relief = scene_.relief;
  scene_.static_parts.reserve(pending_.size() * 2);
  for (const PendingSolid& pending : pending_) {
    ScenePrimitive p = pending.solid;
    if (pending.group >= 0) {
      const LiftGroup& g = groups_[static_cast<std::size_t>(pending.group)];
      double low = relief.height(g.corners[0].x(), g.corners[0].y()), high = low;
      for (const Eigen::Vector2d& c : g.corners) {
        const double h = relief.height(c.x(), c.y());
        low = std::min(low, h);
        high = std::max(high, h);
      }
      sinkBase(p, high - low + kSink);
      p.center.z() += low;
      scene_.static_parts.push_back(p);
      continue;
    }
    if (p.shape != PrimitiveShape::kBox ||
        std::max(p.half_size.x(), p.half_size.y()) <= 0.5 * kMaxPiece) {
      sinkBase(p, kSink);
      p.center.z() += relief.height(p.center.x(), p.center.y());
      scene_.static_parts.push_back(p);
      continue;
    }
    // Long boxes (sidewalks, hedges, fences) in pieces, each on the ground below it.
    const int nx = static_cast<int>(std::ceil(2.0 * p.half_size.x() / kMaxPiece));
    const int ny = static_cast<int>(std::ceil(2.0 * p.half_size.y() / kMaxPiece));
    const Eigen::Vector2d ax(std::cos(p.yaw), std::sin(p.yaw)), ay(-ax.y(), ax.x());
    for (int i = 0; i < nx; ++i) {
      for (int j = 0; j < ny; ++j) {
        ScenePrimitive piece = p;
        piece.half_size.x() = p.half_size.x() / nx;
        piece.half_size.y() = p.half_size.y() / ny;
        const Eigen::Vector2d offset = (-p.half_size.x() + (2 * i + 1) * piece.half_size.x()) * ax +
                                       (-p.half_size.y() + (2 * j + 1) * piece.half_size.y()) * ay;
        piece.center.x() += offset.x();
        piece.center.y() += offset.y();
        Eigen::Vector2d gradient;
        const double h = relief.height(piece.center.x(), piece.center.y(), gradient);
        // Deep enough that a piece's lower corner does not float over the slope.
        sinkBase(piece, kSink + gradient.norm() * kMaxPiece);
        piece.center.z() += h;
        scene_.static_parts.push_back(piece);
      }
    }
  }
  pending_.clear();
}

}  // namespace lps::street
