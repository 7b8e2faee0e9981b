#pragma once
// Which points accepting a prediction changes, and the labels they get. The annotation document
// applies the result as one undo step with provenance "predicted".

#include <cstdint>
#include <vector>

#include "model/annotation/InstanceIds.h"
#include "model/annotation/SmallInstances.h"
#include "model/core/PanopticLabels.h"

namespace lps {

// Points whose current class is 0 (unlabelled), ascending.
std::vector<uint32_t> unlabelledPoints(const PanopticLabels& labels);
// Every point, ascending.
std::vector<uint32_t> allPoints(std::size_t count);
// The members of every predicted instance (thing id > 0) that one of `points` belongs to, in
// the prediction's labels, ascending: selecting a point of a predicted car accepts the car.
std::vector<uint32_t> predictedInstancesAt(const PanopticLabels& prediction,
                                           const std::vector<uint32_t>& points);
// The points of the given instances in `labels` (the instance panel's selection), ascending.
std::vector<uint32_t> membersOfInstances(const PanopticLabels& labels,
                                         const std::vector<InstanceRef>& instances);
// `points` without those whose flag in `editable` is 0 (`editable` empty = all pass).
std::vector<uint32_t> keepEditable(std::vector<uint32_t> points,
                                   const std::vector<uint8_t>& editable);

// The label each of `points` (ascending, unique) gets: the prediction's, except that a predicted
// instance id already used by a point that keeps its label (of any class: an id names one
// object of the scan) is renamed to a free id, so that accepting never merges a predicted object
// into an existing one. Points of one predicted instance keep sharing one id.
std::vector<uint32_t> acceptedLabels(const PanopticLabels& current,
                                     const PanopticLabels& prediction,
                                     const std::vector<uint32_t>& points);

// The accepted instances (the ids in `labels`, parallel to `points`) with fewer than
// `size.min_points` points once accepted join the nearest instance of their id space in the scan
// as it will be, or become unlabelled (smallInstanceRelabels); `labels` is rewritten in place.
// The network's 1- and 3-point "cars" never become instances.
void enforceMinimumInstanceSize(const std::vector<LidarPoint>& cloud, const PanopticLabels& current,
                                const std::vector<uint32_t>& points, std::vector<uint32_t>& labels,
                                const MinimumInstanceSize& size);

}  // namespace lps
