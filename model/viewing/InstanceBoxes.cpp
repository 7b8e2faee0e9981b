#include "model/viewing/InstanceBoxes.h"

#include <algorithm>
#include <map>

#include "model/annotation/PointBounds.h"

namespace lps {

std::vector<InstanceBox> instanceBoxes(const Scan& scan, const PanopticLabels& labels,
                                       const LabelSchema& schema, std::size_t min_points) {
  struct Tally {
    uint32_t semantic = 0, instance = 0;
    PointBounds bounds;
  };
  std::map<uint32_t, Tally> tallies;  // keyed by the full label value
  const std::size_t n = std::min(scan.size(), labels.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (labels.instance(i) == 0 || !scan.points[i].isFinite()) continue;
    const int learning = schema.toLearning(labels.semantic(i));
    if (learning < 0 || !schema.isThing(learning)) continue;
    Tally& tally = tallies[labels.raw(i)];
    tally.semantic = labels.semantic(i);
    tally.instance = labels.instance(i);
    tally.bounds.add(scan.points[i]);
  }
  std::vector<InstanceBox> out;
  for (const auto& [key, tally] : tallies) {
    if (tally.bounds.points < min_points) continue;
    out.push_back(
        {tally.semantic, tally.instance, tally.bounds.min, tally.bounds.max, tally.bounds.points});
  }
  std::sort(out.begin(), out.end(), [](const InstanceBox& a, const InstanceBox& b) {
    return a.semantic != b.semantic ? a.semantic < b.semantic : a.instance < b.instance;
  });
  return out;
}

}  // namespace lps
