#pragma once
// Panoptic evaluation tallies of one shard of an evaluation, as text, so shards evaluated by
// separate processes (array jobs, MPI ranks) combine into the figures of one single pass.
//
// Each scan's TP IoU sums keep the scan's position in the whole evaluation's sorted list, and
// doubles are written as hexadecimal floats: parsing gives back the same bits, and merging
// shards gives PanopticCounts equal to a single process's, so every figure is equal exactly.
//
// Format (one item per line, "lps-panoptic-tallies 1" first):
//   schema NAME / min_points M / evaluation_scans S (scans in the whole evaluation) /
//   classes C / scans / points / evaluated_points / confusion C*C ints / tp, fp, fn C ints /
//   unknown_gt and unknown_pred: count, then id points pairs /
//   scan_iou_sums count, then per line: position and C hexadecimal floats.

#include <cstdint>
#include <string>
#include <vector>

#include "model/core/Result.h"
#include "model/metrics/PanopticCounts.h"

namespace lps {

struct PanopticTallies {
  std::string schema_name;
  int min_points = 0;
  int64_t evaluation_scans = 0;  // scans in the whole evaluation, over all shards
  PanopticCounts counts;

  // True when the tallies hold every scan position 0 .. evaluation_scans - 1.
  bool complete() const;
};

// A double as C99 hexadecimal text ("%a"): strtod reads it back bit for bit, which is what makes
// gathered tallies equal a single pass.
std::string hexDouble(double v);

std::string serialisePanopticTallies(const PanopticTallies& tallies);
// `source` names the file (or rank) in error messages.
Result<PanopticTallies> parsePanopticTallies(const std::string& text, const std::string& source);

// Adds `part` to `whole`: both must come from the same evaluation (schema, min_points, scan
// count, classes) and hold different scan positions (the same shard twice is an error).
Status mergePanopticTallies(PanopticTallies& whole, const PanopticTallies& part,
                            const std::string& part_source);

}  // namespace lps
