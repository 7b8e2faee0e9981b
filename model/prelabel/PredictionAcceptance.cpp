#include "model/prelabel/PredictionAcceptance.h"

#include <algorithm>
#include <map>
#include <set>
#include <utility>

#include "model/annotation/MovingClasses.h"

namespace lps {
namespace {

using SpaceId = std::pair<uint32_t, uint32_t>;  // instance space, instance id

}  // namespace

std::vector<uint32_t> unlabelledPoints(const PanopticLabels& labels) {
  std::vector<uint32_t> out;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels.semantic(i) == 0) out.push_back(static_cast<uint32_t>(i));
  }
  return out;
}

std::vector<uint32_t> allPoints(std::size_t count) {
  std::vector<uint32_t> out(count);
  for (std::size_t i = 0; i < count; ++i) out[i] = static_cast<uint32_t>(i);
  return out;
}

std::vector<uint32_t> predictedInstancesAt(const PanopticLabels& prediction,
                                           const std::vector<uint32_t>& points) {
  std::set<SpaceId> wanted;
  for (uint32_t p : points) {
    if (p >= prediction.size() || prediction.instance(p) == 0) continue;
    wanted.insert({instanceSpaceOf(prediction.semantic(p)), prediction.instance(p)});
  }
  std::vector<uint32_t> out;
  if (wanted.empty()) return out;
  for (std::size_t i = 0; i < prediction.size(); ++i) {
    if (prediction.instance(i) == 0) continue;
    if (wanted.count({instanceSpaceOf(prediction.semantic(i)), prediction.instance(i)})) {
      out.push_back(static_cast<uint32_t>(i));
    }
  }
  return out;
}

std::vector<uint32_t> membersOfInstances(const PanopticLabels& labels,
                                         const std::vector<InstanceRef>& instances) {
  std::vector<uint32_t> out;
  for (const InstanceRef& ref : instances) {
    const std::vector<uint32_t> members = instanceMembers(labels, ref);
    out.insert(out.end(), members.begin(), members.end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<uint32_t> keepEditable(std::vector<uint32_t> points,
                                   const std::vector<uint8_t>& editable) {
  if (editable.empty()) return points;
  points.erase(std::remove_if(points.begin(), points.end(),
                              [&](uint32_t p) { return p >= editable.size() || !editable[p]; }),
               points.end());
  return points;
}

void enforceMinimumInstanceSize(const std::vector<LidarPoint>& cloud, const PanopticLabels& current,
                                const std::vector<uint32_t>& points, std::vector<uint32_t>& labels,
                                const MinimumInstanceSize& size) {
  if (size.min_points <= 1 || points.size() != labels.size() || cloud.size() != current.size()) {
    return;
  }
  PanopticLabels after = current;
  std::set<SpaceId> accepted;
  std::vector<InstanceRef> candidates;
  for (std::size_t k = 0; k < points.size(); ++k) {
    after.set(points[k], labels[k]);
    const uint32_t id = PanopticLabels::instanceOf(labels[k]);
    const uint32_t semantic = PanopticLabels::semanticOf(labels[k]);
    if (id != 0 && accepted.insert({instanceSpaceOf(semantic), id}).second) {
      candidates.push_back({semantic, id});
    }
  }
  const auto relabels = smallInstanceRelabels(cloud, after, candidates, size);
  if (relabels.empty()) return;
  // Both lists are ascending by point: one merge pass.
  std::size_t k = 0;
  for (const auto& [p, label] : relabels) {
    while (k < points.size() && points[k] < p) ++k;
    if (k < points.size() && points[k] == p) labels[k] = label;
  }
}

std::vector<uint32_t> acceptedLabels(const PanopticLabels& current,
                                     const PanopticLabels& prediction,
                                     const std::vector<uint32_t>& points) {
  // Ids in use by the points that keep their labels, whatever their class: one id names one
  // object of the scan (InstanceIds.h), so a predicted car must not take a kept person's id.
  std::vector<uint8_t> changing(current.size(), 0);
  for (uint32_t p : points) changing[p] = 1;
  std::vector<uint8_t> kept(kMaxInstanceId + 1, 0), predicted_id(kMaxInstanceId + 1, 0);
  for (std::size_t i = 0; i < current.size(); ++i) {
    if (!changing[i]) kept[current.instance(i)] = 1;
  }
  std::set<SpaceId> predicted;
  for (uint32_t p : points) {
    if (prediction.instance(p) != 0) {
      predicted.insert({instanceSpaceOf(prediction.semantic(p)), prediction.instance(p)});
      predicted_id[prediction.instance(p)] = 1;
    }
  }
  // A clashing id moves to the lowest id that neither side uses.
  std::map<SpaceId, uint32_t> renamed;
  uint32_t candidate = 1;
  for (const SpaceId& id : predicted) {
    if (!kept[id.second]) continue;
    while (candidate <= kMaxInstanceId && (kept[candidate] || predicted_id[candidate])) {
      ++candidate;
    }
    if (candidate > kMaxInstanceId) continue;  // no id left: keep it (cannot happen in practice)
    renamed[id] = candidate;
    kept[candidate] = 1;
  }
  std::vector<uint32_t> out;
  out.reserve(points.size());
  for (uint32_t p : points) {
    uint32_t label = prediction.raw(p);
    if (prediction.instance(p) != 0) {
      auto it = renamed.find({instanceSpaceOf(prediction.semantic(p)), prediction.instance(p)});
      if (it != renamed.end()) label = PanopticLabels::compose(prediction.semantic(p), it->second);
    }
    out.push_back(label);
  }
  return out;
}

}  // namespace lps
