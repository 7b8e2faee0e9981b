#pragma once
// The mean network confidence of each instance, for the instance panel's column: low values
// point the annotator at the objects the model was unsure of.

#include <vector>

#include "model/annotation/InstanceIds.h"
#include "model/core/PanopticLabels.h"

namespace lps {

// One value per entry of `instances` (as listInstances gives them): the mean of `confidence`
// over the instance's points, NaN for an instance without points. Empty when `confidence` does
// not hold one value per point (no model has run). One pass over the points.
std::vector<double> meanInstanceConfidence(const PanopticLabels& labels,
                                           const std::vector<InstanceSummary>& instances,
                                           const std::vector<float>& confidence);

}  // namespace lps
