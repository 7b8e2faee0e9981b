#include "model/viewing/InstanceBoxes.h"

#include <algorithm>
#include <map>

namespace lps {

std::vector<InstanceBox> instanceBoxes(const Scan& scan, const PanopticLabels& labels,
                                       const LabelSchema& schema, std::size_t min_points) {
  std::map<uint32_t, InstanceBox> boxes;  // keyed by the full label value
  const std::size_t n = std::min(scan.size(), labels.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (labels.instance(i) == 0 || !scan.points[i].isFinite()) continue;
    const int learning = schema.toLearning(labels.semantic(i));
    if (learning < 0 || !schema.isThing(learning)) continue;
    const LidarPoint& p = scan.points[i];
    const std::array<float, 3> xyz = {p.x, p.y, p.z};
    auto [it, fresh] = boxes.try_emplace(labels.raw(i));
    InstanceBox& box = it->second;
    if (fresh) {
      box.semantic = labels.semantic(i);
      box.instance = labels.instance(i);
      box.min = box.max = xyz;
    }
    for (int a = 0; a < 3; ++a) {
      box.min[a] = std::min(box.min[a], xyz[a]);
      box.max[a] = std::max(box.max[a], xyz[a]);
    }
    ++box.points;
  }
  std::vector<InstanceBox> out;
  for (const auto& [key, box] : boxes) {
    if (box.points >= min_points) out.push_back(box);
  }
  std::sort(out.begin(), out.end(), [](const InstanceBox& a, const InstanceBox& b) {
    return a.semantic != b.semantic ? a.semantic < b.semantic : a.instance < b.instance;
  });
  return out;
}

}  // namespace lps
