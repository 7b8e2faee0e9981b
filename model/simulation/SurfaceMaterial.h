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
  kFenceLattice,
  kFenceMetal,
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
  float reflectivity = 0.3f;      // mean remission at normal incidence, close range
  float object_spread = 0.f;      // std of the reflectivity between objects
  float return_noise = 0.03f;     // std of the remission noise per return
  float dropout = 0.f;            // probability that a return is lost (glass, wet paint)
  float range_jitter = 0.f;       // std along the beam in metres (surface roughness)
  float pass_through = 0.f;       // probability that a beam goes on through (foliage, lattices)
  float penetration_depth = 0.f;  // mean depth in metres at which a porous surface returns
  // Probability that a close return reads remission 0: real KITTI files hold many zeros on dark
  // surfaces (in SemanticKITTI 00/0-2: 45% of car points, 27% of pole points, 12% of road).
  float zero_remission = 0.f;
};

const SurfaceMaterial& surfaceMaterial(Material material);

}  // namespace lps
