#include "model/annotation/SmallInstances.h"

#include <algorithm>
#include <limits>
#include <map>
#include <set>

#include "model/annotation/MovingClasses.h"

namespace lps {
namespace {

using SpaceId = std::pair<uint32_t, uint32_t>;  // instance space, instance id

SpaceId keyOf(uint32_t label) {
  return {instanceSpaceOf(PanopticLabels::semanticOf(label)), PanopticLabels::instanceOf(label)};
}

float squaredDistance(const LidarPoint& a, const LidarPoint& b) {
  const float dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return dx * dx + dy * dy + dz * dz;
}

}  // namespace

std::vector<std::pair<uint32_t, uint32_t>> smallInstanceRelabels(
    const std::vector<LidarPoint>& points, const PanopticLabels& labels,
    const std::vector<InstanceRef>& candidates, const MinimumInstanceSize& size) {
  std::vector<std::pair<uint32_t, uint32_t>> out;
  if (size.min_points <= 1 || candidates.empty()) return out;
  std::map<SpaceId, std::vector<uint32_t>> members;  // every instance of the scan
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels.instance(i) != 0) members[keyOf(labels.raw(i))].push_back(static_cast<uint32_t>(i));
  }
  std::set<SpaceId> small;
  for (const InstanceRef& ref : candidates) {
    const SpaceId key{instanceSpaceOf(ref.semantic), ref.id};
    auto it = members.find(key);
    if (it != members.end() && it->second.size() < size.min_points) small.insert(key);
  }
  for (const SpaceId& key : small) {
    const std::vector<uint32_t>& piece = members[key];
    uint32_t label = 0;
    if (size.rule == SmallPieceRule::kJoinNearest) {
      // Brute force: a piece has fewer than min_points points, so this is min_points passes over
      // the space's other instances.
      float best = std::numeric_limits<float>::infinity();
      for (const auto& [other, other_points] : members) {
        if (other.first != key.first || other == key || small.count(other)) continue;
        for (uint32_t q : other_points) {
          for (uint32_t p : piece) {
            const float d = squaredDistance(points[p], points[q]);
            if (d < best) best = d, label = labels.raw(q);
          }
        }
      }
    }
    for (uint32_t p : piece) out.push_back({p, label});
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace lps
