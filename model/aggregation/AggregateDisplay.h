#pragma once
// What the aggregated 3D view draws: the display subset's points as a scan in the window frame,
// and their colours by scan, class or instance (each drawn point shows its voxel's first point).

#include <vector>

#include "model/aggregation/AggregateAnnotation.h"
#include "model/aggregation/SequenceAggregate.h"
#include "model/aggregation/VoxelDisplaySubset.h"
#include "model/core/Scan.h"
#include "model/schema/LabelSchema.h"

namespace lps {

enum class AggregateColouring { kScan, kClass, kInstance };

// Window-frame coordinates with each point's own intensity.
Scan displayScan(const SequenceAggregate& aggregate, const VoxelDisplaySubset& subset);

std::vector<Rgb> displayColours(const AggregateAnnotation& annotation,
                                const VoxelDisplaySubset& subset, AggregateColouring colouring);

}  // namespace lps
