#include "model/workflow/QuickFix.h"

#include <algorithm>
#include <map>

#include "model/annotation/InstanceIds.h"
#include "model/annotation/MovingClasses.h"
#include "model/workflow/VoxelNeighbourhood.h"

namespace lps {

std::optional<InstanceRef> nearestInstance(const Scan& scan, const PanopticLabels& labels,
                                           const std::vector<uint32_t>& points, uint32_t semantic,
                                           uint32_t except_id, float distance) {
  const uint32_t space = instanceSpaceOf(semantic);
  const VoxelNeighbourhood grid(scan.points, distance);
  std::map<uint32_t, std::size_t> near;  // id -> neighbouring points
  for (uint32_t p : points) {
    grid.forEachNeighbour(p, [&](uint32_t j) {
      const uint32_t id = labels.instance(j);
      if (id != 0 && id != except_id && instanceSpaceOf(labels.semantic(j)) == space) ++near[id];
      return true;
    });
  }
  if (near.empty()) return std::nullopt;
  auto best = near.begin();
  for (auto it = near.begin(); it != near.end(); ++it) {
    if (it->second > best->second) best = it;
  }
  return InstanceRef{semantic, best->first};
}

std::optional<QuickFix> quickFixFor(const AnnotationDocument& document,
                                    const ConsistencyProblem& problem,
                                    const ConsistencyOptions& options) {
  if (problem.points.empty() || !problem.semantic) return std::nullopt;
  const uint32_t semantic = *problem.semantic;
  const std::vector<uint32_t> points = problem.points;
  switch (problem.kind) {
    case ProblemKind::kThingWithoutInstance: {
      const auto near = nearestInstance(document.scan(), document.labels(), points, semantic, 0,
                                        options.split_distance);
      if (near) {
        return QuickFix{
            "Add the points to " + document.schema().rawName(semantic) + " " +
                std::to_string(near->id),
            [points, near](AnnotationDocument& d) { return d.addToInstance(points, *near); }};
      }
      // Free ids are unused by every class of the scan, so the fix makes no
      // instance_multiple_classes.
      const std::optional<uint32_t> id = freeInstanceId(document.labels(), semantic);
      if (!id) return std::nullopt;
      return QuickFix{"Give the points a new instance",
                      [points, id](AnnotationDocument& d) { return d.setInstanceId(points, *id); }};
    }
    case ProblemKind::kStuffWithInstance:
      return QuickFix{"Clear the instance id", [points, semantic](AnnotationDocument& d) {
                        return d.assignClass(points, semantic);
                      }};
    case ProblemKind::kIsolatedPoints:
      return QuickFix{"Drop the stray label",
                      [points](AnnotationDocument& d) { return d.assignClass(points, 0); }};
    case ProblemKind::kSmallInstance: {
      const InstanceRef small{semantic, problem.instance};
      const auto near = nearestInstance(document.scan(), document.labels(), points, semantic,
                                        problem.instance, options.split_distance);
      if (!near || problem.instance == 0) return std::nullopt;
      return QuickFix{
          "Merge into " + document.schema().rawName(semantic) + " " + std::to_string(near->id),
          [small, near](AnnotationDocument& d) {
            return d.mergeInstances({*near, small});
          }};
    }
    case ProblemKind::kInstanceSplit: {
      if (problem.instance == 0) return std::nullopt;
      const InstanceRef instance{semantic, problem.instance};
      const float distance = options.split_distance;
      return QuickFix{"Make the distant pieces instances of their own",
                      [instance, distance](AnnotationDocument& d) {
                        // Every piece keeps its points (no minimum size): the largest keeps the
                        // id, the others get free ones, in one undo step.
                        return d.splitInstanceByConnectivity(instance, distance).status();
                      }};
    }
    default:
      return std::nullopt;
  }
}

}  // namespace lps
