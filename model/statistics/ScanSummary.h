#pragma once
// Facts about one scan and its labels, as `lps info` and the GUI's status bar report them.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/projection/ScanProjector.h"
#include "model/schema/LabelSchema.h"

namespace lps {

struct ScanSummary {
  std::size_t points = 0;
  std::size_t non_finite_points = 0;
  int rows = 0;  // rows found by the projection
  int columns = 0;
  std::size_t points_per_row_min = 0;
  std::size_t points_per_row_max = 0;
  double hidden_fraction = 0.0;
  std::vector<std::string> warnings;
  // With labels:
  bool has_labels = false;
  std::map<std::string, std::size_t> class_counts;  // schema name of the raw id -> points
  std::map<uint32_t, std::size_t> unknown_ids;      // raw ids the schema does not know
  std::size_t instances = 0;                        // distinct (semantic, instance > 0)
};

ScanSummary summarizeScan(const Scan& scan, const ProjectedScan& projected);
// Adds the label facts; `labels` must have one value per point.
void summarizeLabels(const PanopticLabels& labels, const LabelSchema& schema, ScanSummary& summary);

}  // namespace lps
