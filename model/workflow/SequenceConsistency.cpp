#include "model/workflow/SequenceConsistency.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>

#include "model/annotation/MovingClasses.h"
#include "model/workflow/ScanConsistency.h"

namespace lps {
namespace {

std::string className(const LabelSchema& schema, uint32_t semantic) {
  return schema.knowsRaw(semantic) ? schema.rawName(semantic)
                                   : "raw id " + std::to_string(semantic);
}

bool isStaticLabelled(const LabelSchema& schema, uint32_t semantic) {
  const ClassRole role = classRole(schema, semantic);
  if (role != ClassRole::kStuff && role != ClassRole::kThing) return false;
  const int learning = schema.toLearning(semantic);
  return learning >= 0 && !schema.isIgnored(learning) && !isMovingClass(semantic);
}

// 21 bits per axis, as in VoxelNeighbourhood.
uint64_t voxelKey(const Eigen::Vector3d& p, double edge) {
  constexpr int64_t kBias = 1 << 20;
  constexpr uint64_t kMask = (1u << 21) - 1;
  auto axis = [&](double v) {
    return static_cast<uint64_t>(static_cast<int64_t>(std::floor(v / edge)) + kBias) & kMask;
  };
  return axis(p.x()) | (axis(p.y()) << 21) | (axis(p.z()) << 42);
}

struct VoxelClass {
  uint32_t semantic = 0;
  uint32_t count = 0;
  bool pure = true;
  std::vector<uint32_t> points;  // filled for the current scan only
};

// Static points of one scan per world voxel; `keep_points` stores their indices too.
std::unordered_map<uint64_t, VoxelClass> voxelClasses(const RegisteredLabels& r,
                                                      const LabelSchema& schema, double edge,
                                                      bool keep_points) {
  std::unordered_map<uint64_t, VoxelClass> voxels;
  std::unordered_map<uint32_t, bool> is_static;  // per raw class, looked up once
  for (std::size_t i = 0; i < r.labels->size(); ++i) {
    const uint32_t s = r.labels->semantic(i);
    auto st = is_static.find(s);
    if (st == is_static.end()) st = is_static.emplace(s, isStaticLabelled(schema, s)).first;
    if (!st->second) continue;
    const LidarPoint& p = r.scan->points[i];
    if (!p.isFinite()) continue;
    const Eigen::Vector3d world = (r.pose * Eigen::Vector4d(p.x, p.y, p.z, 1.0)).head<3>();
    VoxelClass& v = voxels[voxelKey(world, edge)];
    if (v.count == 0)
      v.semantic = s;
    else if (v.semantic != s)
      v.pure = false;
    ++v.count;
    if (keep_points) v.points.push_back(static_cast<uint32_t>(i));
  }
  return voxels;
}

}  // namespace

std::vector<ConsistencyProblem> InstanceClassTracker::addScan(const PanopticLabels& labels,
                                                              const std::string& scan_name) {
  std::map<uint32_t, std::map<uint32_t, std::vector<uint32_t>>> by_id;  // id -> class -> points
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const uint32_t id = labels.instance(i), s = labels.semantic(i);
    if (id == 0 || classRole(schema_, s) != ClassRole::kThing) continue;
    by_id[id][s].push_back(static_cast<uint32_t>(i));
  }
  std::vector<ConsistencyProblem> out;
  for (const auto& [id, by_class] : by_id) {
    uint32_t majority = by_class.begin()->first;
    for (const auto& [s, points] : by_class) {
      if (points.size() > by_class.at(majority).size()) majority = s;
    }
    auto it = last_.find(id);
    if (it != last_.end() && instanceSpaceOf(it->second.semantic) != instanceSpaceOf(majority)) {
      ConsistencyProblem p;
      p.kind = ProblemKind::kInstanceClassChange;
      p.scan = scan_name;
      for (const auto& [s, points] : by_class) {
        if (instanceSpaceOf(s) == instanceSpaceOf(majority))
          p.points.insert(p.points.end(), points.begin(), points.end());
      }
      std::sort(p.points.begin(), p.points.end());
      p.instance = id;
      p.semantic = majority;
      p.other_semantic = it->second.semantic;
      p.detail = "instance " + std::to_string(id) + " is " + className(schema_, majority) +
                 " here but was " + className(schema_, it->second.semantic) + " in " +
                 it->second.scan;
      out.push_back(std::move(p));
    }
    last_[id] = Seen{majority, scan_name};
  }
  return out;
}

std::vector<ConsistencyProblem> classFlicker(const RegisteredLabels& previous,
                                             const RegisteredLabels& current,
                                             const LabelSchema& schema,
                                             const ConsistencyOptions& options,
                                             const std::string& scan_name,
                                             const std::string& previous_name) {
  const double edge = options.flicker_voxel > 0.f ? options.flicker_voxel : 1e-3;
  const auto before = voxelClasses(previous, schema, edge, false);
  const auto now = voxelClasses(current, schema, edge, true);
  std::map<std::pair<uint32_t, uint32_t>, std::vector<uint32_t>> flips;  // (now, before) -> points
  for (const auto& [key, v] : now) {
    if (!v.pure || v.count < options.flicker_min_points) continue;
    const auto it = before.find(key);
    if (it == before.end()) continue;
    const VoxelClass& b = it->second;
    if (!b.pure || b.count < options.flicker_min_points || b.semantic == v.semantic) continue;
    auto& points = flips[{v.semantic, b.semantic}];
    points.insert(points.end(), v.points.begin(), v.points.end());
  }
  std::vector<ConsistencyProblem> out;
  for (auto& [classes, points] : flips) {
    ConsistencyProblem p;
    p.kind = ProblemKind::kClassFlicker;
    p.scan = scan_name;
    std::sort(points.begin(), points.end());
    p.detail = std::to_string(points.size()) + " " + className(schema, classes.first) +
               " points lie where " + previous_name + " has " + className(schema, classes.second);
    p.points = std::move(points);
    p.semantic = classes.first;
    p.other_semantic = classes.second;
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace lps
