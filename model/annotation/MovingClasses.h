#pragma once
// SemanticKITTI's moving thing classes (raw 252-259) and their static counterparts. An annotator
// toggles "moving" on an object; the instance id stays, because both ids share one id space.

#include <cstdint>
#include <optional>

namespace lps {

// The moving raw id of a static thing class (car 10 -> 252), none for classes without one.
std::optional<uint32_t> movingVariantOf(uint32_t static_raw);
// The static raw id of a moving class (252 -> car 10), none when `raw` is not a moving class.
std::optional<uint32_t> staticVariantOf(uint32_t moving_raw);
inline bool isMovingClass(uint32_t raw) { return staticVariantOf(raw).has_value(); }

// The id space an instance id lives in: the static class, so that car and moving car share one.
inline uint32_t instanceSpaceOf(uint32_t raw) { return staticVariantOf(raw).value_or(raw); }

}  // namespace lps
