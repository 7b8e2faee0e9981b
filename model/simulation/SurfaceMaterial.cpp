#include "model/simulation/SurfaceMaterial.h"

#include <array>

namespace lps {
namespace {

// {reflectivity, object spread, return noise, dropout, range jitter, pass through, penetration,
//  zero remission}
constexpr std::array<SurfaceMaterial, static_cast<std::size_t>(Material::kCount)> kMaterials = {{
    {0.20f, 0.03f, 0.04f, 0.005f, 0.f, 0.f, 0.f, 0.1f},        // asphalt
    {0.62f, 0.08f, 0.08f, 0.005f, 0.f, 0.f, 0.f, 0.f},         // lane marking: retroreflective
    {0.30f, 0.03f, 0.04f, 0.005f, 0.f, 0.f, 0.f, 0.01f},       // parking asphalt (lighter, older)
    {0.31f, 0.03f, 0.04f, 0.005f, 0.f, 0.f, 0.f, 0.01f},       // pavement slabs
    {0.30f, 0.04f, 0.05f, 0.005f, 0.02f, 0.f, 0.f, 0.01f},     // gravel
    {0.32f, 0.03f, 0.06f, 0.01f, 0.03f, 0.f, 0.f, 0.02f},      // grass
    {0.44f, 0.06f, 0.07f, 0.005f, 0.f, 0.f, 0.f, 0.01f},       // facade
    {0.30f, 0.08f, 0.06f, 0.3f, 0.f, 0.f, 0.f, 0.1f},          // window glass: returns from inside
    {0.24f, 0.06f, 0.06f, 0.01f, 0.01f, 0.f, 0.f, 0.02f},      // fence wood (solid boards)
    {0.28f, 0.06f, 0.07f, 0.01f, 0.01f, 0.4f, 0.f, 0.02f},     // lattice fence
    {0.24f, 0.08f, 0.08f, 0.02f, 0.f, 0.7f, 0.f, 0.05f},       // metal railing: thin bars
    {0.31f, 0.04f, 0.09f, 0.03f, 0.05f, 0.25f, 0.25f, 0.02f},  // foliage: porous
    {0.27f, 0.03f, 0.07f, 0.01f, 0.01f, 0.f, 0.f, 0.04f},      // bark
    {0.24f, 0.05f, 0.08f, 0.01f, 0.f, 0.f, 0.f, 0.25f},        // pole metal
    {0.34f, 0.12f, 0.15f, 0.01f, 0.f, 0.f, 0.f, 0.02f},        // sign face (some retroreflective)
    {0.24f, 0.08f, 0.06f, 0.02f, 0.f, 0.f, 0.f, 0.4f},         // car paint: often black
    {0.06f, 0.02f, 0.03f, 0.50f, 0.f, 0.f, 0.f, 0.8f},         // car glass
    {0.06f, 0.02f, 0.03f, 0.02f, 0.f, 0.f, 0.f, 0.6f},         // tyre
    {0.88f, 0.05f, 0.06f, 0.f, 0.f, 0.f, 0.f, 0.f},            // licence plate: retroreflective
    {0.60f, 0.10f, 0.08f, 0.f, 0.f, 0.f, 0.f, 0.f},            // tail light reflector
    {0.24f, 0.08f, 0.06f, 0.01f, 0.01f, 0.f, 0.f, 0.1f},       // clothing
    {0.30f, 0.05f, 0.05f, 0.01f, 0.f, 0.f, 0.f, 0.05f},        // skin
    {0.20f, 0.06f, 0.06f, 0.05f, 0.f, 0.f, 0.f, 0.2f},         // bike frame: thin, often missed
}};

}  // namespace

const SurfaceMaterial& surfaceMaterial(Material material) {
  return kMaterials[static_cast<std::size_t>(material)];
}

}  // namespace lps
