#pragma once
// Which label each ground point gets when an annotator labels the ground in one go: one chosen
// class for all, or, with a network's prediction, the predicted road / sidewalk / terrain /
// parking where the network says so (the chosen class elsewhere). Points the edit filters lock
// are left out.

#include <cstdint>
#include <vector>

#include "model/core/PanopticLabels.h"

namespace lps {

struct GroundLabelPlan {
  std::vector<uint32_t> points;  // ascending
  std::vector<uint32_t> labels;  // raw label per point of `points`, instance 0
};

// The raw classes a predicted ground point may keep: road 40, parking 44, sidewalk 48,
// terrain 72.
bool isSplitGroundClass(uint32_t raw_semantic);

// `prediction` null (or of another size): every ground point gets `chosen_class`. `editable`
// empty: every point may change.
GroundLabelPlan planGroundLabels(const std::vector<uint8_t>& is_ground, uint32_t chosen_class,
                                 const PanopticLabels* prediction,
                                 const std::vector<uint8_t>& editable = {});

}  // namespace lps
