#pragma once
// Benchmark figures from accumulated tallies, computed as semantic-kitti-api's eval_np.py and
// evaluate_panoptic.py do: per class SQ = IoU sum / TP, RQ = TP / (TP + FP/2 + FN/2), PQ = SQ*RQ,
// IoU = TP / (TP + FP + FN) (each with the reference's 1e-15 floor on the denominator, so a class
// with nothing in it scores 0), then plain means over the evaluated classes, things and stuff.

#include <cstdint>
#include <string>
#include <vector>

#include "model/metrics/PanopticCounts.h"
#include "model/schema/LabelSchema.h"

namespace lps {

struct ClassScores {
  int learning_id = 0;
  std::string name;
  bool thing = false;
  double pq = 0.0, sq = 0.0, rq = 0.0, iou = 0.0;
  int64_t tp = 0, fp = 0, fn = 0;  // panoptic segment counts
  // Whether the class occurs at all (GT or prediction, after ignoring GT-void points).
  bool present = false;
};

struct PanopticScores {
  double pq = 0.0;         // pq_mean
  double pq_dagger = 0.0;  // mean of PQ over things and IoU over stuff
  double sq = 0.0, rq = 0.0;
  double miou = 0.0;  // iou_mean
  double pq_things = 0.0, sq_things = 0.0, rq_things = 0.0;
  double pq_stuff = 0.0, sq_stuff = 0.0, rq_stuff = 0.0;
  std::vector<ClassScores> classes;  // evaluated classes, ascending learning id
  // Confusion matrix over the evaluated classes (in `classes` order): confusion[pred * k + gt]
  // points, k = classes.size(). Points predicted as an ignored class are not in it (they still
  // count as FN in the IoU); points whose GT class is ignored never count.
  std::vector<int64_t> confusion;
  int64_t scans = 0;

  // nullptr when the class is not evaluated. The pointer points into `classes`, so find() on a
  // temporary does not compile: the scores would be destroyed at the end of the statement.
  const ClassScores* find(const std::string& name) const&;
  const ClassScores* find(int learning_id) const&;
  const ClassScores* find(const std::string& name) const&& = delete;
  const ClassScores* find(int learning_id) const&& = delete;
};

// One class's figures (any learning id, evaluated or not).
ClassScores classScores(const PanopticCounts& counts, const LabelSchema& schema, int learning_id);

PanopticScores panopticScores(const PanopticCounts& counts, const LabelSchema& schema);

}  // namespace lps
