#include "model/simulation/SurfaceMaterial.h"

#include <array>

namespace lps {
namespace {

// {reflectivity, object spread, return noise, dropout, range jitter}
constexpr std::array<SurfaceMaterial, static_cast<std::size_t>(Material::kCount)> kMaterials = {{
    {0.19f, 0.03f, 0.04f, 0.005f, 0.f},    // asphalt
    {0.62f, 0.08f, 0.08f, 0.005f, 0.f},    // lane marking: retroreflective paint
    {0.30f, 0.03f, 0.04f, 0.005f, 0.f},    // parking asphalt (lighter, older)
    {0.31f, 0.03f, 0.04f, 0.005f, 0.f},    // pavement slabs
    {0.30f, 0.04f, 0.05f, 0.005f, 0.02f},  // gravel
    {0.32f, 0.03f, 0.06f, 0.01f, 0.03f},   // grass
    {0.40f, 0.10f, 0.06f, 0.005f, 0.f},    // facade
    {0.08f, 0.03f, 0.04f, 0.55f, 0.f},     // window glass: most light goes through
    {0.24f, 0.06f, 0.06f, 0.01f, 0.01f},   // fence wood
    {0.31f, 0.04f, 0.09f, 0.03f, 0.12f},   // foliage: porous, darker than buildings
    {0.27f, 0.03f, 0.07f, 0.01f, 0.01f},   // bark
    {0.21f, 0.05f, 0.08f, 0.01f, 0.f},     // pole metal
    {0.33f, 0.25f, 0.10f, 0.01f, 0.f},     // sign face (some retroreflective)
    {0.12f, 0.06f, 0.05f, 0.02f, 0.f},     // car paint
    {0.04f, 0.02f, 0.03f, 0.50f, 0.f},     // car glass
    {0.05f, 0.02f, 0.03f, 0.02f, 0.f},     // tyre
    {0.88f, 0.05f, 0.06f, 0.f, 0.f},       // licence plate: retroreflective
    {0.60f, 0.10f, 0.08f, 0.f, 0.f},       // tail light reflector
    {0.22f, 0.08f, 0.06f, 0.01f, 0.01f},   // clothing
    {0.30f, 0.05f, 0.05f, 0.01f, 0.f},     // skin
    {0.18f, 0.06f, 0.06f, 0.05f, 0.f},     // bike frame: thin, often missed
}};

}  // namespace

const SurfaceMaterial& surfaceMaterial(Material material) {
  return kMaterials[static_cast<std::size_t>(material)];
}

}  // namespace lps
