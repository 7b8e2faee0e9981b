#pragma once
// Panoptic ground truth from lidarseg labels and annotated 3D boxes, as EfficientLPS built its
// nuScenes labels (and as Panoptic nuScenes does):
// - a point inside exactly one box, whose lidarseg class equals that box's class and is a
//   thing class of the schema, belongs to that box's instance;
// - a point inside two or more boxes (of any class) is ambiguous: it becomes label 0 (noise,
//   instance 0), which the evaluation ignores;
// - a point inside one box of a different class keeps its lidarseg class with instance 0: the
//   per-point lidarseg annotation is the finer one (the road under a wheel, a pedestrian
//   leaning on a car), so a box never relabels or claims it;
// - an instance with fewer than min_points points is dropped: its points keep their class
//   with instance 0;
// - the kept instances are numbered 1..N in box order, per scan.
// Every other point keeps its lidarseg class with instance 0.

#include <cstddef>
#include <string>
#include <vector>

#include "model/core/ChainedSetter.h"
#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"
#include "model/core/Scan.h"
#include "model/nuscenes/ObjectBox.h"
#include "model/schema/LabelSchema.h"

namespace lps {

struct PanopticFromBoxesOptions {
  // REFERENCE.md: nuScenes instances with fewer than 15 points are ignored.
  int min_points = 15;
  LPS_SETTER(minPoints, min_points)
};

struct PanopticFromBoxes {
  // semantic = general class, instance = 1..N (0 for stuff and unassigned points)
  PanopticLabels labels;
  std::vector<std::size_t> instance_box;  // instance k came from boxes[instance_box[k - 1]]
  std::size_t points_in_several_boxes = 0;
  std::size_t points_with_other_class = 0;  // inside one box whose class differs
  std::size_t dropped_instances = 0;        // boxes with 1..min_points-1 matching points
};

// Fails when the lidarseg count differs from the scan's point count, or on more than 999
// instances (the limit of the nuScenes panoptic format).
Result<PanopticFromBoxes> panopticFromBoxes(const Scan& scan, const PanopticLabels& lidarseg,
                                            const std::vector<ObjectBox>& boxes,
                                            const LabelSchema& schema,
                                            const PanopticFromBoxesOptions& options = {});

}  // namespace lps
