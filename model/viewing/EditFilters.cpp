#include "model/viewing/EditFilters.h"

namespace lps {

bool isEditable(const LidarPoint& point, uint32_t label, bool have_label,
                const ClassVisibility& classes, const EditFilters& filters) {
  const uint32_t semantic = label & 0xFFFFu;
  if (have_label && !classes.isVisible(semantic)) return false;
  if (filters.only_unlabelled && have_label && semantic != 0) return false;
  if (filters.hide_below_height && point.z < filters.ground_height_m) return false;
  if (filters.max_range_m > 0.f && point.range() > filters.max_range_m) return false;
  return true;
}

std::vector<uint8_t> editablePoints(const Scan& scan, const PanopticLabels* labels,
                                    const ClassVisibility& classes, const EditFilters& filters) {
  const std::size_t n = scan.size();
  const bool have = labels && labels->size() == n;
  std::vector<uint8_t> out(n, 1);
  if (!have && filters.hidesNothing()) return out;
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = isEditable(scan.points[i], have ? labels->raw(i) : 0u, have, classes, filters);
  }
  return out;
}

}  // namespace lps
