#pragma once
// The click-to-segment graph of an aggregate's drawn points (one per voxel of its display
// subset, model/aggregation/VoxelDisplaySubset.h): their window-frame positions, with each
// scan's ground (segmentGround, per scan in its own frame, as ClickGroundPrior.h turns it into
// regions) as the region prior of the voxel's drawn point. Built in two steps so that a GUI can
// build it on a worker thread: the builder owns copies of what it reads (the drawn positions, the
// scans' shared points), so the aggregate may go away meanwhile.

#include <functional>

#include "model/aggregation/SequenceAggregate.h"
#include "model/aggregation/VoxelDisplaySubset.h"
#include "model/assist/PointGraph.h"

namespace lps {

std::function<PointGraph()> drawnPointsGraphBuilder(const SequenceAggregate& aggregate,
                                                    const VoxelDisplaySubset& subset,
                                                    const PointGraphOptions& options = {});

}  // namespace lps
