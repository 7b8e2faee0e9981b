#include "model/assist/LabelCarryOver.h"

#include <Eigen/LU>
#include <algorithm>
#include <map>

#include "model/aggregation/WindowRegistration.h"
#include "model/annotation/MovingClasses.h"
#include "model/assist/PointGrid.h"
#include "model/assist/ScanIcp.h"

namespace lps {
namespace {

// Instances share an id space with their moving variant (MovingClasses.h).
uint64_t instanceKey(uint32_t raw) {
  return (static_cast<uint64_t>(instanceSpaceOf(PanopticLabels::semanticOf(raw))) << 32) |
         PanopticLabels::instanceOf(raw);
}

// Per source point: 1 where its label must not be carried.
std::vector<uint8_t> blockedPoints(const std::vector<Eigen::Vector3f>& source,
                                   const PanopticLabels& labels, const PointGrid& target,
                                   const CarryOverOptions& o, CarriedLabels& out) {
  std::vector<uint8_t> blocked(source.size(), 0);
  if (!o.skip_moving) return blocked;
  struct Tally {
    uint32_t points = 0, matched = 0, first_raw = 0;
  };
  std::map<uint64_t, Tally> instances;
  for (std::size_t i = 0; i < source.size(); ++i) {
    const uint32_t raw = labels.raw(i);
    if (isMovingClass(PanopticLabels::semanticOf(raw))) {
      blocked[i] = 1;
      ++out.moving_points;
      continue;
    }
    if (PanopticLabels::instanceOf(raw) == 0 || !source[i].allFinite()) continue;
    Tally& t = instances[instanceKey(raw)];
    if (t.points++ == 0) t.first_raw = raw;
    if (target.nearest(source[i], o.instance_match_distance) >= 0) ++t.matched;
  }
  std::vector<uint64_t> moved;
  for (const auto& [key, t] : instances) {
    if (static_cast<float>(t.matched) < o.instance_match_share * static_cast<float>(t.points)) {
      moved.push_back(key);
      out.moved_instances.push_back(t.first_raw);
    }
  }
  if (moved.empty()) return blocked;
  for (std::size_t i = 0; i < source.size(); ++i) {
    const uint32_t raw = labels.raw(i);
    if (PanopticLabels::instanceOf(raw) == 0) continue;
    if (std::binary_search(moved.begin(), moved.end(), instanceKey(raw))) blocked[i] = 1;
  }
  return blocked;
}

std::vector<Eigen::Vector3f> stretchedHeights(std::vector<Eigen::Vector3f> points,
                                              const CarryOverOptions& o) {
  for (Eigen::Vector3f& p : points) p.z() *= o.height_scale;
  return points;
}

// The label with the largest sum of 1 / (d^2 + 1 cm^2) over the voters that may carry theirs
// (the softening keeps a coincident point from outvoting all others infinitely); `fallback`
// (the nearest point's) when none may. Ties go to the smaller raw label, deterministically.
uint32_t votedLabel(const std::vector<std::pair<float, uint32_t>>& voters,
                    const PanopticLabels& labels, const std::vector<uint8_t>& blocked,
                    uint32_t fallback) {
  std::map<uint32_t, double> votes;
  for (const auto& [d2, j] : voters) {
    if (!blocked[j]) votes[labels.raw(j)] += 1.0 / (d2 + 1e-4);
  }
  uint32_t best = fallback;
  double best_votes = 0;
  for (const auto& [label, v] : votes) {
    if (v > best_votes) best_votes = v, best = label;
  }
  return best;
}

}  // namespace

CarriedLabels carryLabels(const Scan& source, const PanopticLabels& source_labels,
                          const Scan& target, const Eigen::Matrix4d& source_to_target,
                          const CarryOverOptions& o) {
  CarriedLabels out;
  out.labels = PanopticLabels(target.size());
  const std::vector<Eigen::Vector3f> moved_source = transformedPositions(source, source_to_target);
  const std::vector<Eigen::Vector3f> target_points = scanPositions(target);
  const std::vector<uint8_t> blocked = blockedPoints(
      moved_source, source_labels, PointGrid(target_points, o.instance_match_distance), o, out);

  // Cells about the spacing of near points: the nearest search widens where it needs to.
  const PointGrid grid(moved_source, 0.25f);
  const std::vector<Eigen::Vector3f> stretched_source = stretchedHeights(moved_source, o);
  const PointGrid stretched_grid(stretched_source, 0.25f);
  std::vector<std::pair<float, uint32_t>> voters;
  for (std::size_t i = 0; i < target_points.size(); ++i) {
    const Eigen::Vector3f& p = target_points[i];
    if (!p.allFinite()) continue;
    const float reach = o.max_distance + o.range_slope * p.norm();
    const int64_t j = grid.nearest(p, reach);
    if (j < 0 || blocked[j]) continue;
    uint32_t label = source_labels.raw(j);
    if (o.vote_neighbours > 1) {
      const Eigen::Vector3f q(p.x(), p.y(), p.z() * o.height_scale);
      stretched_grid.nearestK(q, static_cast<std::size_t>(o.vote_neighbours), reach, voters);
      label = votedLabel(voters, source_labels, blocked, label);
    }
    out.labels.set(i, label);
    if (label != 0) ++out.carried_points;
  }
  return out;
}

Result<Eigen::Matrix4d> sourceToTargetFromPoses(const Poses& lidar_poses, std::size_t source,
                                                std::size_t target) {
  // The window's frame is its first scan's: the later scan maps into the earlier one.
  const std::size_t first = std::min(source, target), last = std::max(source, target);
  auto window = registerWindow(lidar_poses, first, last);
  if (!window) return window.error();
  const Eigen::Matrix4d later_to_earlier = window->scan_to_window.back();
  if (source == first) return Eigen::Matrix4d(later_to_earlier.inverse());
  return later_to_earlier;
}

Result<std::optional<Eigen::Matrix4d>> sourceToTargetInSequence(const SemanticKittiDataset& dataset,
                                                                const std::string& sequence,
                                                                std::size_t source,
                                                                std::size_t target) {
  const SequenceInfo* info = dataset.sequence(sequence);
  if (!info) return badInput("sequence " + sequence + " is not in dataset " + dataset.root());
  if (info->poses_path.empty()) return std::optional<Eigen::Matrix4d>();
  auto poses = dataset.lidarPoses(sequence);
  if (!poses) return poses.error();
  auto m = sourceToTargetFromPoses(*poses, source, target);
  if (!m) return m.error();
  return std::optional<Eigen::Matrix4d>(*m);
}

}  // namespace lps
