#include "model/nuscenes/PanopticFromBoxes.h"

#include "model/nuscenes/PanopticNpz.h"

namespace lps {
namespace {

constexpr int kNoBox = -1;
constexpr int kSeveralBoxes = -2;

// Per point: the one box holding it, kNoBox or kSeveralBoxes.
std::vector<int> enclosingBox(const Scan& scan, const std::vector<ObjectBox>& boxes) {
  std::vector<int> box_of(scan.size(), kNoBox);
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const ObjectBox& box = boxes[b];
    // A sphere test first: most points are far from any one box and skip the rotation. The
    // slack keeps rounding from ever rejecting a point on the surface that contains() accepts.
    const double r2 = box.boundingRadiusSquared() * (1 + 1e-6) + 1e-9;
    for (std::size_t i = 0; i < scan.size(); ++i) {
      const LidarPoint& p = scan.points[i];
      const double dx = p.x - box.center[0], dy = p.y - box.center[1], dz = p.z - box.center[2];
      if (dx * dx + dy * dy + dz * dz > r2 || !box.contains(p)) continue;
      box_of[i] = box_of[i] == kNoBox ? static_cast<int>(b) : kSeveralBoxes;
    }
  }
  return box_of;
}

}  // namespace

Result<PanopticFromBoxes> panopticFromBoxes(const Scan& scan, const PanopticLabels& lidarseg,
                                            const std::vector<ObjectBox>& boxes,
                                            const LabelSchema& schema,
                                            const PanopticFromBoxesOptions& options) {
  if (lidarseg.size() != scan.size()) {
    return badInput("lidarseg labels hold " + std::to_string(lidarseg.size()) +
                    " points but the scan has " + std::to_string(scan.size()));
  }
  const std::vector<int> box_of = enclosingBox(scan, boxes);
  PanopticFromBoxes out;
  out.labels = PanopticLabels(scan.size());
  std::vector<std::size_t> members(boxes.size(), 0);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const uint32_t cls = lidarseg.semantic(i);
    if (box_of[i] == kSeveralBoxes) {
      ++out.points_in_several_boxes;
      continue;  // label 0
    }
    out.labels.set(i, cls, 0);
    if (box_of[i] == kNoBox) continue;
    const ObjectBox& box = boxes[static_cast<std::size_t>(box_of[i])];
    if (box.general_class != cls) {
      ++out.points_with_other_class;
      continue;
    }
    if (schema.isThing(schema.toLearning(cls))) ++members[static_cast<std::size_t>(box_of[i])];
  }
  std::vector<uint32_t> instance_of_box(boxes.size(), 0);
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    if (members[b] == 0) continue;
    if (members[b] < static_cast<std::size_t>(options.min_points)) {
      ++out.dropped_instances;
      continue;
    }
    out.instance_box.push_back(b);
    instance_of_box[b] = static_cast<uint32_t>(out.instance_box.size());
  }
  if (out.instance_box.size() > kNuScenesMaxInstance) {
    return badInput("the boxes give " + std::to_string(out.instance_box.size()) +
                    " instances; the nuScenes panoptic format allows at most " +
                    std::to_string(kNuScenesMaxInstance) + " per scan");
  }
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (box_of[i] < 0) continue;
    const auto b = static_cast<std::size_t>(box_of[i]);
    // Only matching thing points were counted, so a kept box's class equals the point's.
    if (instance_of_box[b] != 0 && out.labels.semantic(i) == boxes[b].general_class) {
      out.labels.set(i, boxes[b].general_class, instance_of_box[b]);
    }
  }
  return out;
}

}  // namespace lps
