#pragma once
// How well carried labels match a scan's ground truth: the share of all points whose full raw
// label (class and instance) is the same (an uncarried point agrees only where the truth is
// unlabelled too), and the semantic mIoU over the schema's evaluated classes (points the truth
// leaves ignored are not scored; a point left unlabelled counts as missed for its true class;
// classes with neither truth nor prediction do not enter the mean).

#include <string>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"
#include "model/schema/LabelSchema.h"

namespace lps {

struct CarryOverScore {
  double accuracy = 0;  // share of all points with the same full label
  double miou = 0;
  // The same mean without the classes whose true points are all of moving-* classes: labels
  // that are never carried by design.
  double miou_static = 0;
  std::size_t points = 0;
  std::size_t same_label = 0;
  std::vector<std::pair<std::string, double>> class_iou;  // classes that entered the mean
};

Result<CarryOverScore> scoreCarryOver(const PanopticLabels& carried, const PanopticLabels& truth,
                                      const LabelSchema& schema);

}  // namespace lps
