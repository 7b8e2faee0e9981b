#pragma once
// How well object clusters recover the labelled thing instances: a ground-truth instance (a
// thing class with an instance id, at least `min_points` points) is recovered when one cluster
// matches it with IoU > 0.5 (then that cluster is the only one that can). An instance that is
// not recovered is over-segmented when no cluster holds more than half of it (it fell apart),
// and under-segmented otherwise (its main cluster is mostly something else: it was merged).

#include <cstdint>
#include <string>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/core/Ratio.h"
#include "model/core/Result.h"
#include "model/schema/LabelSchema.h"

namespace lps {

struct ThingClassRecall {
  int learning = 0;
  std::string name;
  uint64_t instances = 0;
  uint64_t recovered = 0;
  uint64_t over_segmented = 0;
  uint64_t under_segmented = 0;
  double recall() const { return ratioOrZero(recovered, instances); }
};

struct ClusterScore {
  std::vector<ThingClassRecall> classes;  // every thing class of the schema, ascending
  ThingClassRecall all;                   // summed over classes
  ClusterScore& operator+=(const ClusterScore& other);
};

// `clusters` per point (0 = none), same size as `labels`.
Result<ClusterScore> scoreClusters(const std::vector<uint32_t>& clusters,
                                   const PanopticLabels& labels, const LabelSchema& schema,
                                   int min_points = 50);

}  // namespace lps
