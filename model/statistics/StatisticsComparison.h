#pragma once
// `lps stats --compare`: two datasets' figures side by side with their differences. Every
// figure has a stable dotted key that follows the JSON of `lps stats --json`
// ("classes.road.share", "classes.car.range.p50", "row_return_rate.12", ...).

#include <map>
#include <string>
#include <vector>

#include "model/statistics/DatasetStatistics.h"

namespace lps {

struct Figure {
  std::string key;
  double value;
  bool share;  // a fraction of a whole (class share, return rate, zero-remission share)
};

// Every figure of `s` in report order: totals, then per class, then per row.
std::vector<Figure> flattenFigures(const DatasetStatistics& s);

struct FigureDifference {
  std::string key;
  double value;     // DATASET
  double other;     // OTHER_DATASET, the reference
  double absolute;  // value - other
  double relative;  // (value - other) / other for shares; NaN otherwise or when other is 0
  bool share;
};

class StatisticsComparison {
 public:
  // Keys of either dataset; a key only one has (e.g. rows beyond the other's) gets NaN for the
  // missing side and its differences.
  StatisticsComparison(const DatasetStatistics& dataset, const DatasetStatistics& other);

  const std::vector<FigureDifference>& differences() const { return differences_; }
  // NaN-filled entry when the key is unknown.
  FigureDifference at(const std::string& key) const;

 private:
  std::vector<FigureDifference> differences_;
  std::map<std::string, std::size_t> index_;
};

}  // namespace lps
