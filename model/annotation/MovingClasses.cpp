#include "model/annotation/MovingClasses.h"

#include <array>
#include <utility>

namespace lps {
namespace {

// (static, moving) raw ids from the SemanticKITTI label config.
constexpr std::array<std::pair<uint32_t, uint32_t>, 8> kMovingPairs = {{
    {10, 252},  // car
    {31, 253},  // bicyclist
    {30, 254},  // person
    {32, 255},  // motorcyclist
    {16, 256},  // on-rails
    {13, 257},  // bus
    {18, 258},  // truck
    {20, 259},  // other-vehicle
}};

}  // namespace

std::optional<uint32_t> movingVariantOf(uint32_t static_raw) {
  for (const auto& [still, moving] : kMovingPairs) {
    if (still == static_raw) return moving;
  }
  return std::nullopt;
}

std::optional<uint32_t> staticVariantOf(uint32_t moving_raw) {
  for (const auto& [still, moving] : kMovingPairs) {
    if (moving == moving_raw) return still;
  }
  return std::nullopt;
}

}  // namespace lps
