#include "model/metrics/PanopticEvaluator.h"

#include <algorithm>
#include <string>
#include <utility>

#include "model/metrics/DenseIdMap.h"
#include "model/metrics/ReferenceMean.h"

namespace lps {
namespace {

// The benchmark's segment id is the whole raw label (semantic and instance bits), so raw classes
// that share a learning class (road 40 and lane-marking 60) stay separate segments.
uint64_t segmentKey(int learning_class, uint32_t raw_label) {
  return (static_cast<uint64_t>(learning_class) << 32) | raw_label;
}
int classOfSegment(uint64_t key) { return static_cast<int>(key >> 32); }

struct TruePositive {
  int learning_class;
  uint32_t gt_label;
  uint32_t pred_label;
  double iou;
};

// Per class sum of the TP IoUs in eval_np.py's order: np.unique sorts the (gt, pred) segment id
// pairs by GT raw label, then predicted raw label, and np.sum adds them pairwise.
std::vector<double> iouSumsAsNumpy(std::vector<TruePositive> matches, int num_classes) {
  std::sort(matches.begin(), matches.end(), [](const TruePositive& a, const TruePositive& b) {
    if (a.learning_class != b.learning_class) return a.learning_class < b.learning_class;
    if (a.gt_label != b.gt_label) return a.gt_label < b.gt_label;
    return a.pred_label < b.pred_label;
  });
  std::vector<double> sums(num_classes, 0.0);
  std::vector<double> ious;
  for (std::size_t begin = 0; begin < matches.size();) {
    const int c = matches[begin].learning_class;
    ious.clear();
    std::size_t end = begin;
    for (; end < matches.size() && matches[end].learning_class == c; ++end) {
      ious.push_back(matches[end].iou);
    }
    sums[c] = numpyPairwiseSum(ious.data(), ious.size());
    begin = end;
  }
  return sums;
}

// Learning class of a raw label, unknown raw ids counted and evaluated as class 0.
struct ClassLookup {
  const LabelSchema& schema;
  int operator()(uint32_t label, bool& unknown) const {
    const int c = schema.toLearning(PanopticLabels::semanticOf(label));
    unknown = c < 0;
    return unknown ? 0 : c;
  }
};

}  // namespace

PanopticEvaluator::PanopticEvaluator(LabelSchema schema, PanopticEvaluatorOptions options)
    : schema_(std::move(schema)), options_(options), counts_(schema_.numLearningClasses()) {}

Result<PanopticCounts> PanopticEvaluator::countScan(const PanopticLabels& gt,
                                                    const PanopticLabels& pred) const {
  const int n = schema_.numLearningClasses();
  if (n == 0) return badInput("label schema " + schema_.origin() + " has no learning classes");
  if (gt.size() != pred.size()) {
    return badInput("prediction has " + std::to_string(pred.size()) + " labels but the ground " +
                    "truth has " + std::to_string(gt.size()));
  }
  PanopticCounts counts(n);
  counts.scans = 1;
  counts.points = static_cast<int64_t>(gt.size());
  std::vector<bool> ignored(n);
  for (int c = 0; c < n; ++c) ignored[c] = schema_.isIgnored(c);
  const ClassLookup lookup{schema_};

  DenseIdMap gt_segments, pred_segments, pairs(256);
  std::vector<int64_t> gt_area, pred_area, pair_area;
  // Consecutive points mostly share their labels, so the last lookup is remembered.
  uint32_t last_g = 0, last_p = 0;
  bool have_g = false, have_p = false;
  int gc = 0, pc = 0;
  bool g_unknown = false, p_unknown = false, g_ignored = false, p_ignored = false;
  uint32_t g_index = 0, p_index = 0;
  uint64_t last_pair = ~0ull;
  uint32_t pair_index = 0;

  const std::vector<uint32_t>& gv = gt.values();
  const std::vector<uint32_t>& pv = pred.values();
  for (std::size_t i = 0; i < gv.size(); ++i) {
    const uint32_t g = gv[i];
    const uint32_t p = pv[i];
    if (!have_g || g != last_g) {
      have_g = true;
      last_g = g;
      gc = lookup(g, g_unknown);
      g_ignored = ignored[gc];
      if (!g_ignored) {
        g_index = gt_segments.indexOf(segmentKey(gc, g));
        if (g_index == gt_area.size()) gt_area.push_back(0);
      }
    }
    if (!have_p || p != last_p) {
      have_p = true;
      last_p = p;
      pc = lookup(p, p_unknown);
      p_ignored = ignored[pc];
      if (!p_ignored) {
        p_index = pred_segments.indexOf(segmentKey(pc, p));
        if (p_index == pred_area.size()) pred_area.push_back(0);
      }
    }
    if (g_unknown) ++counts.unknown_gt_ids[PanopticLabels::semanticOf(g)];
    if (p_unknown) ++counts.unknown_pred_ids[PanopticLabels::semanticOf(p)];
    if (g_ignored) continue;

    ++counts.evaluated_points;
    ++counts.confusion[static_cast<std::size_t>(pc) * n + gc];
    ++gt_area[g_index];
    if (p_ignored) continue;
    ++pred_area[p_index];
    if (pc != gc) continue;
    const uint64_t pair = (static_cast<uint64_t>(g_index) << 32) | p_index;
    if (pair != last_pair) {
      last_pair = pair;
      pair_index = pairs.indexOf(pair);
      if (pair_index == pair_area.size()) pair_area.push_back(0);
    }
    ++pair_area[pair_index];
  }

  // IoU > 0.5 makes a match unique, so every overlapping pair can be judged on its own.
  std::vector<bool> gt_matched(gt_area.size(), false), pred_matched(pred_area.size(), false);
  std::vector<TruePositive> matches;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const uint64_t pair = pairs.keys()[k];
    const uint32_t gi = static_cast<uint32_t>(pair >> 32);
    const uint32_t pi = static_cast<uint32_t>(pair & 0xFFFFFFFFu);
    const int64_t intersection = pair_area[k];
    const int64_t union_area = gt_area[gi] + pred_area[pi] - intersection;
    const double iou = static_cast<double>(intersection) / static_cast<double>(union_area);
    if (iou <= 0.5) continue;
    const uint64_t gt_key = gt_segments.keys()[gi];
    const int c = classOfSegment(gt_key);
    ++counts.tp[c];
    matches.push_back(TruePositive{c, static_cast<uint32_t>(gt_key & 0xFFFFFFFFu),
                                   static_cast<uint32_t>(pred_segments.keys()[pi] & 0xFFFFFFFFu),
                                   iou});
    gt_matched[gi] = true;
    pred_matched[pi] = true;
  }
  counts.scan_iou_sums[0] = iouSumsAsNumpy(std::move(matches), n);
  for (std::size_t gi = 0; gi < gt_area.size(); ++gi) {
    if (!gt_matched[gi] && gt_area[gi] >= options_.min_points) {
      ++counts.fn[classOfSegment(gt_segments.keys()[gi])];
    }
  }
  for (std::size_t pi = 0; pi < pred_area.size(); ++pi) {
    if (!pred_matched[pi] && pred_area[pi] >= options_.min_points) {
      ++counts.fp[classOfSegment(pred_segments.keys()[pi])];
    }
  }
  return counts;
}

Status PanopticEvaluator::addScan(const PanopticLabels& gt, const PanopticLabels& pred) {
  const int64_t next =
      counts_.scan_iou_sums.empty() ? 0 : counts_.scan_iou_sums.rbegin()->first + 1;
  return addScan(gt, pred, next);
}

Status PanopticEvaluator::addScan(const PanopticLabels& gt, const PanopticLabels& pred,
                                  int64_t scan_position) {
  auto scan = countScan(gt, pred);
  if (!scan) return scan.error();
  return addScanCounts(*scan, scan_position);
}

Status PanopticEvaluator::addScanCounts(const PanopticCounts& scan, int64_t scan_position) {
  return counts_.merge(scan.atScanPosition(scan_position));
}

}  // namespace lps
