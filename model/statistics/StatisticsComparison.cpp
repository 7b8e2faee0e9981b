#include "model/statistics/StatisticsComparison.h"

#include <cmath>
#include <limits>

namespace lps {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void addDistribution(std::vector<Figure>& out, const std::string& prefix, const Distribution& d) {
  out.push_back({prefix + ".mean", d.mean, false});
  out.push_back({prefix + ".p10", d.p10, false});
  out.push_back({prefix + ".p50", d.p50, false});
  out.push_back({prefix + ".p90", d.p90, false});
}

FigureDifference difference(const std::string& key, double value, double other, bool share) {
  FigureDifference d{key, value, other, value - other, kNaN, share};
  if (share && other != 0.0 && std::isfinite(other)) d.relative = (value - other) / other;
  return d;
}

}  // namespace

std::vector<Figure> flattenFigures(const DatasetStatistics& s) {
  std::vector<Figure> out;
  out.push_back({"scans", static_cast<double>(s.scans), false});
  out.push_back({"points", static_cast<double>(s.points), false});
  addDistribution(out, "points_per_scan", s.points_per_scan);
  out.push_back({"zero_remission_share", s.zero_remission_share, true});
  for (const ClassStatistics& c : s.classes) {
    const std::string prefix = "classes." + c.name;
    out.push_back({prefix + ".share", c.share, true});
    out.push_back({prefix + ".points", static_cast<double>(c.points), false});
    addDistribution(out, prefix + ".range", c.range);
    addDistribution(out, prefix + ".remission", c.remission);
    addDistribution(out, prefix + ".height", c.height);
    if (c.thing) {
      out.push_back({prefix + ".instances", static_cast<double>(c.instances), false});
      addDistribution(out, prefix + ".instances_per_scan", c.instances_per_scan);
      addDistribution(out, prefix + ".points_per_instance", c.points_per_instance);
    }
  }
  for (std::size_t r = 0; r < s.row_return_rate.size(); ++r) {
    out.push_back({"row_return_rate." + std::to_string(r), s.row_return_rate[r], true});
  }
  return out;
}

StatisticsComparison::StatisticsComparison(const DatasetStatistics& dataset,
                                           const DatasetStatistics& other) {
  const std::vector<Figure> mine = flattenFigures(dataset);
  std::map<std::string, const Figure*> theirs;
  const std::vector<Figure> other_figures = flattenFigures(other);
  for (const Figure& f : other_figures) theirs[f.key] = &f;
  for (const Figure& f : mine) {
    const auto it = theirs.find(f.key);
    const double o = it == theirs.end() ? kNaN : it->second->value;
    index_[f.key] = differences_.size();
    differences_.push_back(difference(f.key, f.value, o, f.share));
  }
  for (const Figure& f : other_figures) {
    if (index_.count(f.key)) continue;
    index_[f.key] = differences_.size();
    differences_.push_back(difference(f.key, kNaN, f.value, f.share));
  }
}

FigureDifference StatisticsComparison::at(const std::string& key) const {
  const auto it = index_.find(key);
  if (it == index_.end()) return FigureDifference{key, kNaN, kNaN, kNaN, kNaN, false};
  return differences_[it->second];
}

}  // namespace lps
