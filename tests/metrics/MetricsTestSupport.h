#pragma once
// Small schemas and label builders for the metrics tests.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/schema/LabelSchema.h"

namespace lps::test {

// eval_np.py's self-test classes: 0 ignore, 1 grass, 2 sky (stuff), 3 person, 4 dog (things).
// Raw ids equal learning ids.
inline LabelSchema selfTestSchema() {
  const std::string yaml = R"(
name: self-test
labels: {0: ignore, 1: grass, 2: sky, 3: person, 4: dog}
color_map: {0: [0, 0, 0], 1: [0, 255, 0], 2: [255, 0, 0], 3: [0, 0, 255], 4: [0, 255, 255]}
learning_map: {0: 0, 1: 1, 2: 2, 3: 3, 4: 4}
learning_map_inv: {0: 0, 1: 1, 2: 2, 3: 3, 4: 4}
learning_ignore: {0: true, 1: false, 2: false, 3: false, 4: false}
things: [3, 4]
)";
  auto schema = LabelSchema::parse(yaml, "self-test");
  EXPECT_TRUE(schema.isOk()) << (schema.isOk() ? "" : schema.message());
  return *schema;
}

// Ground truth and prediction built run by run.
struct LabelPair {
  std::vector<uint32_t> gt, pred;
  // `count` points with prediction (pred_sem, pred_inst) and GT (gt_sem, gt_inst).
  LabelPair& add(int count, uint32_t pred_sem, uint32_t pred_inst, uint32_t gt_sem,
                 uint32_t gt_inst) {
    for (int i = 0; i < count; ++i) {
      pred.push_back(PanopticLabels::compose(pred_sem, pred_inst));
      gt.push_back(PanopticLabels::compose(gt_sem, gt_inst));
    }
    return *this;
  }
  PanopticLabels gtLabels() const { return PanopticLabels(gt); }
  PanopticLabels predLabels() const { return PanopticLabels(pred); }
};

}  // namespace lps::test
