#include "model/aggregation/InstanceLinking.h"

#include <algorithm>
#include <tuple>

#include "model/annotation/InstanceIds.h"
#include "model/annotation/MovingClasses.h"

namespace lps {
namespace {

struct Box {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f);
  Eigen::Vector3f hi = Eigen::Vector3f::Constant(-1e30f);
  void add(const Eigen::Vector3f& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  Eigen::Vector3f centre() const { return 0.5f * (lo + hi); }
  Box grown(float margin) const { return {lo.array() - margin, hi.array() + margin}; }
  Box shifted(const Eigen::Vector3f& d) const { return {lo + d, hi + d}; }
  float volume() const { return (hi - lo).cwiseMax(0.f).prod(); }
};

float iou(const Box& a, const Box& b) {
  Box inter{a.lo.cwiseMax(b.lo), a.hi.cwiseMin(b.hi)};
  const float overlap = inter.volume();
  if (overlap <= 0.f) return 0.f;
  return overlap / (a.volume() + b.volume() - overlap);
}

struct ScanInstance {
  ScanInstanceKey key;
  Box box;
};

// The thing instances of one scan with their boxes in the window frame.
std::vector<ScanInstance> scanInstances(const SequenceAggregate& aggregate, std::size_t s,
                                        const PanopticLabels& labels, const LabelSchema& schema) {
  std::map<ScanInstanceKey, Box> boxes;
  const auto& positions = aggregate.positions();
  const uint32_t offset = aggregate.scanOffsets()[s];
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const uint32_t id = labels.instance(i);
    if (id == 0) continue;
    const uint32_t semantic = labels.semantic(i);
    if (!schema.isThing(schema.toLearning(semantic))) continue;
    const Eigen::Vector3f& p = positions[offset + i];
    if (!p.allFinite()) continue;
    boxes[{instanceSpaceOf(semantic), id}].add(p);
  }
  std::vector<ScanInstance> out;
  for (const auto& [key, box] : boxes) out.push_back({key, box});
  return out;
}

struct Track {
  uint32_t space = 0;
  Box box;
  Eigen::Vector3f motion = Eigen::Vector3f::Zero();  // box centre change per scan
  std::size_t last_scan = 0;
  std::vector<std::pair<std::size_t, ScanInstanceKey>> members;
};

// Track ids: the id most members have, unless an earlier track has it; then a fresh one.
void assignTrackIds(const std::vector<Track>& tracks, InstanceLinks& links) {
  std::vector<uint32_t> preferred(tracks.size(), 0);
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    std::map<uint32_t, std::size_t> votes;
    for (const auto& member : tracks[t].members) ++votes[member.second.second];
    std::size_t best = 0;
    for (const auto& [id, count] : votes) {
      if (count > best) {
        best = count;
        preferred[t] = id;
      }
    }
  }
  std::vector<bool> taken(kMaxInstanceId + 1, false);
  std::vector<uint32_t> id_of(tracks.size(), 0);
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    if (taken[preferred[t]]) continue;
    id_of[t] = preferred[t];
    taken[preferred[t]] = true;
  }
  uint32_t next = 1;
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    if (id_of[t] != 0) continue;
    while (next <= kMaxInstanceId && taken[next]) ++next;
    // More than 65535 objects in one window: the rest keep their scan ids (not linked).
    id_of[t] = next <= kMaxInstanceId ? next : preferred[t];
    if (next <= kMaxInstanceId) taken[next] = true;
  }
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    for (const auto& [scan, key] : tracks[t].members) links.sequence_id[scan][key] = id_of[t];
  }
}

}  // namespace

InstanceLinks linkInstances(const SequenceAggregate& aggregate,
                            const std::vector<const PanopticLabels*>& labels,
                            const LabelSchema& schema, const InstanceLinkingOptions& options) {
  InstanceLinks links;
  const std::size_t scans = std::min(aggregate.scanCount(), labels.size());
  links.sequence_id.resize(aggregate.scanCount());
  std::vector<Track> tracks;
  for (std::size_t s = 0; s < scans; ++s) {
    if (!labels[s] || labels[s]->size() != aggregate.scan(s).size()) continue;
    const std::vector<ScanInstance> instances = scanInstances(aggregate, s, *labels[s], schema);
    // Candidate pairs of a live track and an instance of this scan, best overlap first.
    std::vector<std::tuple<float, std::size_t, std::size_t>> pairs;
    for (std::size_t t = 0; t < tracks.size(); ++t) {
      const Track& track = tracks[t];
      const std::size_t gap = s - track.last_scan;
      if (gap > static_cast<std::size_t>(options.max_gap) + 1) continue;
      // Overlap is measured where the track would be with its last motion; the centre distance
      // also from where it was, since a parked car's box shifts as its visible side changes,
      // which reads as motion but is none.
      const Box boxes[2] = {
          track.box.shifted(track.motion * static_cast<float>(gap)).grown(options.box_margin),
          track.box.grown(options.box_margin)};
      const float gate = options.max_centre_step * static_cast<float>(gap);
      for (std::size_t k = 0; k < instances.size(); ++k) {
        if (options.same_class_only && instances[k].key.first != track.space) continue;
        const Box candidate = instances[k].box.grown(options.box_margin);
        const float overlap = iou(boxes[0], candidate);
        if (overlap >= options.min_iou && overlap > 0.f) {
          pairs.emplace_back(overlap, t, k);
          continue;
        }
        // Scores below zero rank after every overlap, nearer centres first.
        const float distance = std::min((candidate.centre() - boxes[0].centre()).norm(),
                                        (candidate.centre() - boxes[1].centre()).norm());
        if (distance <= gate) pairs.emplace_back(-1.f - distance, t, k);
      }
    }
    std::sort(pairs.begin(), pairs.end(),
              [](const auto& a, const auto& b) { return std::get<0>(a) > std::get<0>(b); });
    std::vector<bool> track_used(tracks.size(), false), instance_used(instances.size(), false);
    for (const auto& [overlap, t, k] : pairs) {
      if (track_used[t] || instance_used[k]) continue;
      track_used[t] = instance_used[k] = true;
      Track& track = tracks[t];
      const float gap = static_cast<float>(s - track.last_scan);
      track.motion = (instances[k].box.centre() - track.box.centre()) / gap;
      track.box = instances[k].box;
      track.last_scan = s;
      track.members.emplace_back(s, instances[k].key);
    }
    for (std::size_t k = 0; k < instances.size(); ++k) {
      if (instance_used[k]) continue;
      Track track;
      track.space = instances[k].key.first;
      track.box = instances[k].box;
      track.last_scan = s;
      track.members.emplace_back(s, instances[k].key);
      tracks.push_back(std::move(track));
    }
  }
  links.track_count = tracks.size();
  assignTrackIds(tracks, links);
  return links;
}

}  // namespace lps
