#include "model/statistics/ScanSummary.h"

#include <algorithm>
#include <set>

namespace lps {

ScanSummary summarizeScan(const Scan& scan, const ProjectedScan& projected) {
  ScanSummary s;
  const PixelAssignment& a = projected.assignment;
  s.points = scan.size();
  s.non_finite_points = scan.countNonFinite();
  s.rows = a.rows_found;
  s.columns = a.width;
  s.hidden_fraction = projected.image.hiddenFraction();
  s.warnings = a.warnings;
  std::vector<std::size_t> per_row(a.height, 0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.hasPixel(i)) ++per_row[a.row[i]];
  }
  const int used = std::min(a.rows_found, a.height);
  if (used > 0) {
    s.points_per_row_min = *std::min_element(per_row.begin(), per_row.begin() + used);
    s.points_per_row_max = *std::max_element(per_row.begin(), per_row.begin() + used);
  }
  if (s.non_finite_points > 0) {
    s.warnings.push_back(std::to_string(s.non_finite_points) +
                         " points have NaN or infinite values; they are kept but not projected");
  }
  return s;
}

void summarizeLabels(const PanopticLabels& labels, const LabelSchema& schema, ScanSummary& s) {
  s.has_labels = true;
  std::map<uint32_t, std::size_t> per_raw;
  std::set<uint32_t> instances;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    ++per_raw[labels.semantic(i)];
    if (labels.instance(i) != 0) instances.insert(labels.raw(i));
  }
  for (const auto& [raw, count] : per_raw) {
    if (schema.knowsRaw(raw)) {
      s.class_counts[schema.rawName(raw)] += count;
    } else {
      s.unknown_ids[raw] = count;
    }
  }
  s.instances = instances.size();
  if (!s.unknown_ids.empty()) {
    std::size_t total = 0;
    for (const auto& kv : s.unknown_ids) total += kv.second;
    s.warnings.push_back(std::to_string(total) + " points carry " +
                         std::to_string(s.unknown_ids.size()) +
                         " raw label ids unknown to the schema " + schema.origin());
  }
}

}  // namespace lps
