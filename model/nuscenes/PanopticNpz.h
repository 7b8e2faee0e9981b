#pragma once
// Panoptic nuScenes label files (`{token}_panoptic.npz`): a zip holding `data.npy`, one uint16
// per point = class * 1000 + instance. Ground truth stores the general class (0..31); challenge
// predictions store the challenge (learning) class (0..16). In memory both are PanopticLabels
// with semantic = that class and instance = the instance index.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"

namespace lps {

constexpr uint32_t kNuScenesPanopticDivisor = 1000;
constexpr uint32_t kNuScenesMaxInstance = kNuScenesPanopticDivisor - 1;
constexpr char kNuScenesPanopticMember[] = "data.npy";

// class * 1000 + instance per point; fails on an instance above 999 or a value above 65535.
Result<std::vector<uint16_t>> encodeNuScenesPanoptic(const PanopticLabels& labels);
// The inverse; fails on a negative value or one above 65535.
Result<PanopticLabels> decodeNuScenesPanoptic(const std::vector<int64_t>& values);

// `expected_points` = 0 skips the count check. Accepts any integer dtype numpy may have
// written (u1/u2/u4/u8, i1/i2/i4/i8) as long as the values fit in uint16.
Result<PanopticLabels> readPanopticNpz(const std::string& path, std::size_t expected_points = 0);

// Writes a deflate-compressed archive with data.npy ('<u2', shape (N,)), atomically.
Status writePanopticNpz(const std::string& path, const PanopticLabels& labels);

}  // namespace lps
