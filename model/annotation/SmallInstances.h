#pragma once
// A minimum instance size: accepting a prediction or splitting by gaps must not leave 1- to
// 3-point "cars". A piece below the size joins the nearest instance of its id space (nearest by
// the closest pair of points) or becomes unlabelled, as the annotator chose.

#include <cstdint>
#include <utility>
#include <vector>

#include "model/annotation/InstanceIds.h"
#include "model/core/ChainedSetter.h"
#include "model/core/PanopticLabels.h"
#include "model/core/Scan.h"

namespace lps {

enum class SmallPieceRule { kJoinNearest, kUnlabel };

struct MinimumInstanceSize {
  uint32_t min_points = 20;  // 0 or 1: every piece is kept
  SmallPieceRule rule = SmallPieceRule::kJoinNearest;
  LPS_SETTER(minPoints, min_points)
  LPS_SETTER(smallPieces, rule)
};

// For each instance in `candidates` with fewer than `size.min_points` points in `labels`: its
// points get the label of the nearest point of another instance of the same id space that is not
// a small candidate itself (join), or 0 (unlabel, or when the space has no such instance). Returns
// (point, new label) ascending by point; instances not in `candidates` never change.
std::vector<std::pair<uint32_t, uint32_t>> smallInstanceRelabels(
    const std::vector<LidarPoint>& points, const PanopticLabels& labels,
    const std::vector<InstanceRef>& candidates, const MinimumInstanceSize& size);

}  // namespace lps
