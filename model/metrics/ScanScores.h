#pragma once
// Figures of a single scan, for ranking scans worst-first (CLI --per-scan, GUI navigator).
// Unlike the benchmark's means, which average over every evaluated class, a scan's means average
// over the classes that occur in it: PQ over classes with at least one TP, FP or FN, mIoU over
// classes in GT or prediction. Otherwise a scan without, say, motorcyclists would be penalised
// for that alone. A scan where nothing occurs scores 1 (nothing to get wrong).

#include <cstddef>
#include <string>
#include <vector>

#include "model/metrics/PanopticCounts.h"
#include "model/schema/LabelSchema.h"

namespace lps {

struct ScanScore {
  double pq = 1.0;
  double miou = 1.0;
  double pq_things = 1.0;
  double pq_stuff = 1.0;
  int worst_class = -1;  // learning id of the occurring class with the lowest PQ, -1 when none
  std::string worst_class_name;
  double worst_class_pq = 1.0;
};

// `scan` holds one scan's tallies (PanopticEvaluator::countScan).
ScanScore scoreScan(const PanopticCounts& scan, const LabelSchema& schema);

// Indices of `scores`, lowest PQ first; ties broken by mIoU, then by index.
std::vector<std::size_t> rankWorstFirst(const std::vector<ScanScore>& scores);

}  // namespace lps
