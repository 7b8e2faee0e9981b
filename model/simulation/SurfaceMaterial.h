#pragma once
// How a simulated surface returns laser light: mean reflectivity (KITTI remission scale), the
// spread between objects of that material, the per-return noise, how often a return is lost and
// how rough the surface is along the beam. Means are tuned so that per-class remission roughly
// matches the real SemanticKITTI scan in ../shared/data (road ~0.21, building ~0.43, car ~0.15).

#include <cstdint>

namespace lps {

enum class Material : uint8_t {
  kAsphalt,
  kLaneMarking,
  kParkingAsphalt,
  kPavement,
  kGravel,
  kGrass,
  kFacade,
  kWindowGlass,
  kFenceWood,
  kFoliage,
  kBark,
  kPoleMetal,
  kSignFace,
  kCarPaint,
  kCarGlass,
  kTyre,
  kLicencePlate,
  kTailLight,
  kClothing,
  kSkin,
  kBikeFrame,
  kCount
};

struct SurfaceMaterial {
  float reflectivity = 0.3f;   // mean remission at normal incidence, close range
  float object_spread = 0.f;   // std of the reflectivity between objects
  float return_noise = 0.03f;  // std of the remission noise per return
  float dropout = 0.f;         // probability that a return is lost (glass, wet paint)
  float range_jitter = 0.f;    // std along the beam in metres (foliage is porous)
};

const SurfaceMaterial& surfaceMaterial(Material material);

}  // namespace lps
