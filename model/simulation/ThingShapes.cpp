#include "model/simulation/ThingShapes.h"

#include <algorithm>

namespace lps {
namespace {

using V = Eigen::Vector3d;

ScenePrimitive box(const V& c, const V& h, uint32_t label, Material m, float r) {
  return ScenePrimitive::box(c, h, 0.0, label, m, r);
}
ScenePrimitive blob(const V& c, const V& radii, uint32_t label, Material m, float r) {
  return ScenePrimitive::ellipsoid(c, radii, 0.0, label, m, r);
}
ScenePrimitive rod(double x, double y, double z0, double z1, double radius, uint32_t label,
                   Material m, float r) {
  return ScenePrimitive::cylinder(V(x, y, 0.5 * (z0 + z1)), radius, 0.5 * (z1 - z0), label, m, r);
}

void addWheels(std::vector<ScenePrimitive>& parts, double axle_x, double half_track, double radius,
               double width, uint32_t label, SimRandom& rng) {
  const float tyre = drawReflectivity(Material::kTyre, rng);
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      parts.push_back(blob(V(sx * axle_x, sy * half_track, radius), V(radius, width, radius), label,
                           Material::kTyre, tyre));
    }
  }
}

// Per body type, indexed by CarBody: length and width ranges (m), body height, cabin length as
// a share of the car's, cabin height, cabin shift backwards (share of length), ground clearance.
struct CarProportions {
  double length_min, length_max, width_min, width_max;
  double body_height, cabin_share, cabin_height, cabin_shift, clearance;
};
constexpr CarProportions kCarProportions[] = {
    {4.3, 4.9, 1.75, 1.88, 0.60, 0.48, 0.55, 0.10, 0.28},  // sedan
    {3.7, 4.3, 1.68, 1.80, 0.62, 0.58, 0.60, 0.17, 0.28},  // hatchback
    {4.4, 4.9, 1.85, 1.98, 0.78, 0.62, 0.62, 0.14, 0.36},  // SUV
    {4.8, 5.4, 1.90, 2.00, 0.90, 0.76, 0.95, 0.10, 0.36},  // van
};

}  // namespace

float drawReflectivity(Material material, SimRandom& rng) {
  const SurfaceMaterial& m = surfaceMaterial(material);
  return static_cast<float>(std::clamp(rng.normal(m.reflectivity, m.object_spread), 0.02, 0.98));
}

std::vector<ScenePrimitive> carParts(CarBody body, uint32_t label, SimRandom& rng) {
  const CarProportions& shape = kCarProportions[static_cast<int>(body)];
  const double length = rng.uniform(shape.length_min, shape.length_max);
  const double width = rng.uniform(shape.width_min, shape.width_max);
  const double body_h = shape.body_height, cabin_share = shape.cabin_share;
  const double cabin_h = shape.cabin_height, shift = shape.cabin_shift;
  const double clearance = shape.clearance;
  const float paint = drawReflectivity(Material::kCarPaint, rng);
  const float glass = drawReflectivity(Material::kCarGlass, rng);
  const float plate = drawReflectivity(Material::kLicencePlate, rng);
  const float light = drawReflectivity(Material::kTailLight, rng);
  std::vector<ScenePrimitive> parts;
  const double hl = 0.5 * length, hw = 0.5 * width;
  const double body_mid = clearance + 0.5 * body_h;
  // Lower body with rounded bumpers at both ends.
  parts.push_back(
      box(V(0, 0, body_mid), V(hl - 0.3, hw, 0.5 * body_h), label, Material::kCarPaint, paint));
  for (double s : {-1.0, 1.0}) {
    parts.push_back(blob(V(s * (hl - 0.45), 0, body_mid), V(0.45, hw - 0.02, 0.5 * body_h + 0.04),
                         label, Material::kCarPaint, paint));
  }
  // Cabin: a half ellipsoid of glass (windscreen slopes come for free) under a painted roof.
  const double cabin_top = clearance + body_h;
  const double cabin_x = -shift * length;
  const double cabin_hl = 0.5 * cabin_share * length;
  parts.push_back(blob(V(cabin_x, 0, cabin_top), V(cabin_hl + 0.25, hw - 0.08, cabin_h), label,
                       Material::kCarGlass, glass));
  parts.push_back(blob(V(cabin_x, 0, cabin_top + 0.03), V(cabin_hl * 0.8, hw - 0.18, cabin_h),
                       label, Material::kCarPaint, paint));
  addWheels(parts, hl - 0.85, hw - 0.1, 0.32, 0.11, label, rng);
  // Licence plates and rear reflectors: the bright returns of real car point clouds.
  for (double s : {-1.0, 1.0}) {
    parts.push_back(box(V(s * (hl + 0.05), 0, clearance + 0.2), V(0.012, 0.26, 0.06), label,
                        Material::kLicencePlate, plate));
  }
  for (double sy : {-1.0, 1.0}) {
    parts.push_back(box(V(-(hl - 0.2), sy * (hw - 0.17), clearance + 0.5 * body_h + 0.1),
                        V(0.03, 0.12, 0.06), label, Material::kTailLight, light));
  }
  return parts;
}

std::vector<ScenePrimitive> largeVehicleParts(LargeVehicle kind, uint32_t label, SimRandom& rng) {
  std::vector<ScenePrimitive> parts;
  const float paint = drawReflectivity(Material::kCarPaint, rng) + 0.15f;  // lighter fleets
  const float glass = drawReflectivity(Material::kCarGlass, rng);
  const float plate = drawReflectivity(Material::kLicencePlate, rng);
  if (kind == LargeVehicle::kTruck) {
    const double length = rng.uniform(6.5, 9.5), width = rng.uniform(2.3, 2.5);
    const double box_h = rng.uniform(2.6, 3.3);
    const double hl = 0.5 * length, hw = 0.5 * width;
    // Cab at the front with a windscreen band, cargo box behind, chassis between the wheels.
    parts.push_back(box(V(hl - 1.1, 0, 1.7), V(1.1, hw, 1.2), label, Material::kCarPaint, paint));
    parts.push_back(
        box(V(hl - 0.02, 0, 2.2), V(0.03, hw - 0.15, 0.4), label, Material::kCarGlass, glass));
    parts.push_back(box(V(-1.2, 0, 1.0 + 0.5 * box_h), V(hl - 1.2, hw, 0.5 * box_h), label,
                        Material::kCarPaint, paint + 0.05f));
    parts.push_back(
        box(V(0, 0, 0.75), V(hl - 0.2, hw - 0.3, 0.25), label, Material::kCarPaint, paint * 0.6f));
    addWheels(parts, hl - 1.3, hw - 0.25, 0.5, 0.18, label, rng);
    parts.push_back(
        box(V(-(hl - 0.02), 0, 0.75), V(0.01, 0.26, 0.06), label, Material::kLicencePlate, plate));
  } else if (kind == LargeVehicle::kBus) {
    const double length = rng.uniform(10.5, 12.5), hw = 1.27;
    const double hl = 0.5 * length;
    parts.push_back(box(V(0, 0, 1.75), V(hl, hw, 1.4), label, Material::kCarPaint, paint));
    // Window bands along both sides and the windscreen, slightly proud of the body.
    for (double sy : {-1.0, 1.0}) {
      parts.push_back(box(V(0.3, sy * (hw + 0.01), 2.15), V(hl - 1.0, 0.02, 0.5), label,
                          Material::kCarGlass, glass));
    }
    parts.push_back(
        box(V(hl + 0.01, 0, 2.0), V(0.02, hw - 0.1, 0.65), label, Material::kCarGlass, glass));
    addWheels(parts, hl - 2.6, hw - 0.2, 0.5, 0.15, label, rng);
  } else {
    const double length = rng.uniform(5.0, 8.0), hw = 1.2;
    const double hl = 0.5 * length;
    parts.push_back(box(V(0, 0, 2.3), V(hl, hw, 1.4), label, Material::kCarPaint, paint + 0.05f));
    parts.push_back(box(V(hl + 0.8, 0, 0.7), V(0.8, 0.08, 0.06), label, Material::kPoleMetal,
                        paint * 0.5f));  // drawbar
    addWheels(parts, 0.7, hw - 0.2, 0.45, 0.15, label, rng);
    for (double sy : {-1.0, 1.0}) {
      parts.push_back(box(V(-(hl + 0.02), sy * 0.9, 1.0), V(0.02, 0.1, 0.05), label,
                          Material::kTailLight, plate * 0.7f));
    }
  }
  return parts;
}

std::vector<ScenePrimitive> bicycleParts(uint32_t label, SimRandom& rng) {
  std::vector<ScenePrimitive> parts;
  const float frame = drawReflectivity(Material::kBikeFrame, rng);
  const float tyre = drawReflectivity(Material::kTyre, rng) + 0.08f;
  const double wheel_r = rng.uniform(0.32, 0.36), base = rng.uniform(0.5, 0.56);
  for (double s : {-1.0, 1.0}) {
    parts.push_back(
        blob(V(s * base, 0, wheel_r), V(wheel_r, 0.03, wheel_r), label, Material::kTyre, tyre));
  }
  parts.push_back(box(V(0.02, 0, 0.78), V(0.3, 0.02, 0.025), label, Material::kBikeFrame, frame));
  parts.push_back(box(V(-0.12, 0, 0.6), V(0.025, 0.025, 0.25), label, Material::kBikeFrame, frame));
  parts.push_back(box(V(0.15, 0, 0.52), V(0.22, 0.02, 0.03), label, Material::kBikeFrame, frame));
  parts.push_back(box(V(-0.14, 0, 0.92), V(0.12, 0.07, 0.03), label, Material::kClothing,
                      frame));  // saddle
  parts.push_back(box(V(base - 0.1, 0, 0.8), V(0.025, 0.025, 0.2), label, Material::kBikeFrame,
                      frame));  // stem
  parts.push_back(box(V(base - 0.14, 0, 1.02), V(0.025, 0.3, 0.02), label, Material::kBikeFrame,
                      frame));  // handlebar
  return parts;
}

std::vector<ScenePrimitive> motorcycleParts(uint32_t label, SimRandom& rng) {
  std::vector<ScenePrimitive> parts;
  const float paint = drawReflectivity(Material::kCarPaint, rng) + 0.05f;
  const float tyre = drawReflectivity(Material::kTyre, rng);
  const float plate = drawReflectivity(Material::kLicencePlate, rng);
  const double wheel_r = rng.uniform(0.3, 0.34), base = rng.uniform(0.68, 0.75);
  for (double s : {-1.0, 1.0}) {
    parts.push_back(
        blob(V(s * base, 0, wheel_r), V(wheel_r, 0.07, wheel_r), label, Material::kTyre, tyre));
  }
  parts.push_back(blob(V(0.05, 0, 0.6), V(0.62, 0.2, 0.24), label, Material::kCarPaint, paint));
  parts.push_back(blob(V(0.25, 0, 0.85), V(0.28, 0.17, 0.13), label, Material::kCarPaint,
                       paint));  // tank
  parts.push_back(box(V(-0.3, 0, 0.82), V(0.3, 0.14, 0.05), label, Material::kClothing, paint));
  parts.push_back(
      box(V(base - 0.15, 0, 1.05), V(0.03, 0.36, 0.025), label, Material::kBikeFrame, paint));
  parts.push_back(
      box(V(-(base + 0.05), 0, 0.72), V(0.01, 0.1, 0.06), label, Material::kLicencePlate, plate));
  return parts;
}

std::vector<ScenePrimitive> personParts(uint32_t label, double stride, SimRandom& rng) {
  std::vector<ScenePrimitive> parts;
  const double h = rng.uniform(1.55, 1.95);
  const float cloth = drawReflectivity(Material::kClothing, rng);
  const float trousers = drawReflectivity(Material::kClothing, rng);
  const float skin = drawReflectivity(Material::kSkin, rng);
  const double hip = 0.48 * h, shoulder = 0.82 * h;
  const double step = 0.16 * stride;
  for (double sy : {-1.0, 1.0}) {
    const double dx = sy * step;
    parts.push_back(rod(dx, sy * 0.1, 0.0, hip, 0.075, label, Material::kClothing, trousers));
    parts.push_back(rod(-dx, sy * 0.255, 0.45 * h, shoulder, 0.045, label, Material::kClothing,
                        cloth));  // arms swing against the legs
  }
  parts.push_back(blob(V(0, 0, 0.5 * (hip + shoulder)), V(0.13, 0.2, 0.5 * (shoulder - hip) + 0.05),
                       label, Material::kClothing, cloth));
  parts.push_back(blob(V(0, 0, 0.93 * h), V(0.1, 0.085, 0.115), label, Material::kSkin, skin));
  return parts;
}

std::vector<ScenePrimitive> riderParts(bool on_motorcycle, uint32_t label, SimRandom& rng) {
  std::vector<ScenePrimitive> parts;
  const float cloth = drawReflectivity(Material::kClothing, rng);
  const float skin = drawReflectivity(Material::kSkin, rng);
  const double seat = on_motorcycle ? 0.86 : 0.95;
  const double seat_x = on_motorcycle ? -0.25 : -0.14;
  const double lean = on_motorcycle ? 0.18 : 0.22;
  for (double sy : {-1.0, 1.0}) {
    parts.push_back(rod(seat_x + 0.18, sy * 0.16, on_motorcycle ? 0.35 : 0.15, seat, 0.07, label,
                        Material::kClothing, cloth));  // legs down to the pedals / pegs
    parts.push_back(blob(V(seat_x + lean + 0.22, sy * 0.2, seat + 0.4), V(0.24, 0.045, 0.05), label,
                         Material::kClothing, cloth));  // arms
  }
  parts.push_back(blob(V(seat_x + lean * 0.6, 0, seat + 0.33), V(0.2, 0.19, 0.3), label,
                       Material::kClothing, cloth));
  const Material head = on_motorcycle ? Material::kCarPaint : Material::kSkin;  // helmet
  parts.push_back(blob(V(seat_x + lean + 0.05, 0, seat + 0.75), V(0.12, 0.1, 0.12), label, head,
                       on_motorcycle ? cloth + 0.1f : skin));
  return parts;
}

double partsLength(const std::vector<ScenePrimitive>& parts) {
  double lo = 0.0, hi = 0.0;
  for (const auto& p : parts) {
    lo = std::min(lo, p.boundsMin().x());
    hi = std::max(hi, p.boundsMax().x());
  }
  return hi - lo;
}

}  // namespace lps
