#pragma once
// Streaming figures of many values (the points of a dataset) in fixed memory: exact count and
// mean, and quantiles from a histogram whose bins are centred on the multiples of `bin_width`.
// A quantile is the nearest-rank value (see Distribution.h) rounded to the nearest multiple of
// the bin width, so its error is at most half a bin. Values outside [lowest, highest] are counted
// in the first or last bin and reported by clamped(); their quantiles can be off by more.

#include <cstdint>
#include <vector>

#include "model/statistics/Distribution.h"

namespace lps {

class QuantileHistogram {
 public:
  QuantileHistogram(double lowest, double highest, double bin_width);

  void add(double value);
  // Adds another histogram of the same extent and bin width.
  void merge(const QuantileHistogram& other);

  std::uint64_t count() const { return count_; }
  std::uint64_t clamped() const { return clamped_; }
  double binWidth() const { return bin_width_; }
  double quantile(int percent) const;  // NaN without values
  Distribution describe() const;

 private:
  double bin_width_;
  std::int64_t first_bin_;  // bin k holds values that round to k * bin_width
  std::vector<std::uint64_t> bins_;
  std::uint64_t count_ = 0;
  std::uint64_t clamped_ = 0;
  double sum_ = 0.0;
};

}  // namespace lps
