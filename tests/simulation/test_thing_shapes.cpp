// Things are made of parts that look like the class: people of legs, torso, arms and head at
// human heights; cars of a body, glass cabin, wheels and licence plates.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "model/simulation/ThingShapes.h"

namespace lps {
namespace {

double top(const std::vector<ScenePrimitive>& parts) {
  double z = 0;
  for (const auto& p : parts) z = std::max(z, p.boundsMax().z());
  return z;
}

std::set<Material> materials(const std::vector<ScenePrimitive>& parts) {
  std::set<Material> out;
  for (const auto& p : parts) out.insert(p.material);
  return out;
}

bool allLabelled(const std::vector<ScenePrimitive>& parts, uint32_t label) {
  return std::all_of(parts.begin(), parts.end(), [&](const auto& p) { return p.label == label; });
}

TEST(ThingShapes, PersonHasLegsTorsoArmsHeadAtHumanHeight) {
  SimRandom rng(3);
  for (int i = 0; i < 20; ++i) {
    const auto parts = personParts(30 | (5u << 16), 0.5, rng);
    ASSERT_EQ(parts.size(), 6u);  // 2 legs, 2 arms, torso, head
    EXPECT_TRUE(allLabelled(parts, 30 | (5u << 16)));
    EXPECT_GE(top(parts), 1.5);
    EXPECT_LE(top(parts), 2.1);
    const auto cylinders = std::count_if(parts.begin(), parts.end(), [](const auto& p) {
      return p.shape == PrimitiveShape::kCylinder;
    });
    EXPECT_EQ(cylinders, 4);
  }
}

TEST(ThingShapes, CarsOfEveryBodyHaveGlassWheelsAndPlates) {
  SimRandom rng(4);
  for (CarBody body : {CarBody::kSedan, CarBody::kHatchback, CarBody::kSuv, CarBody::kVan}) {
    const auto parts = carParts(body, 10 | (1u << 16), rng);
    EXPECT_TRUE(allLabelled(parts, 10 | (1u << 16)));
    const auto m = materials(parts);
    for (Material need :
         {Material::kCarPaint, Material::kCarGlass, Material::kTyre, Material::kLicencePlate}) {
      EXPECT_EQ(m.count(need), 1u);
    }
    EXPECT_GT(partsLength(parts), 3.6);
    EXPECT_LT(partsLength(parts), 5.6);
    EXPECT_GT(top(parts), 1.3);
    EXPECT_LT(top(parts), 2.3);
  }
  // Body types differ in height: a van is taller than a sedan.
  SimRandom a(5), b(5);
  EXPECT_GT(top(carParts(CarBody::kVan, 10, a)), top(carParts(CarBody::kSedan, 10, b)) + 0.3);
}

TEST(ThingShapes, RiderSitsAboveItsVehicle) {
  SimRandom rng(6);
  const auto bike = bicycleParts(11, rng);
  const auto rider = riderParts(false, 31, rng);
  EXPECT_LT(top(bike), 1.1);
  EXPECT_GT(top(rider), 1.5);
  double rider_bottom = 10;
  for (const auto& p : rider) rider_bottom = std::min(rider_bottom, p.boundsMin().z());
  EXPECT_GT(rider_bottom, 0.05);  // feet on the pedals, not on the ground
}

}  // namespace
}  // namespace lps
