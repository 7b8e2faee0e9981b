#include "model/statistics/QuantileHistogram.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace lps {

QuantileHistogram::QuantileHistogram(double lowest, double highest, double bin_width)
    : bin_width_(bin_width) {
  if (!(bin_width > 0.0) || !(highest > lowest)) {
    throw std::invalid_argument("QuantileHistogram: empty extent or bin width");
  }
  first_bin_ = std::llround(lowest / bin_width);
  const std::int64_t last_bin = std::llround(highest / bin_width);
  bins_.assign(static_cast<std::size_t>(last_bin - first_bin_ + 1), 0);
}

void QuantileHistogram::add(double value) {
  std::int64_t k = std::llround(value / bin_width_) - first_bin_;
  const std::int64_t last = static_cast<std::int64_t>(bins_.size()) - 1;
  if (k < 0 || k > last) {
    ++clamped_;
    k = k < 0 ? 0 : last;
  }
  ++bins_[static_cast<std::size_t>(k)];
  ++count_;
  sum_ += value;
}

void QuantileHistogram::merge(const QuantileHistogram& other) {
  if (other.bins_.size() != bins_.size() || other.first_bin_ != first_bin_ ||
      other.bin_width_ != bin_width_) {
    throw std::invalid_argument("QuantileHistogram::merge: different bins");
  }
  for (std::size_t k = 0; k < bins_.size(); ++k) bins_[k] += other.bins_[k];
  count_ += other.count_;
  clamped_ += other.clamped_;
  sum_ += other.sum_;
}

double QuantileHistogram::quantile(int percent) const {
  if (count_ == 0) return std::numeric_limits<double>::quiet_NaN();
  const std::uint64_t rank = nearestRank(percent, count_);
  std::uint64_t seen = 0;
  for (std::size_t k = 0; k < bins_.size(); ++k) {
    seen += bins_[k];
    if (seen >= rank)
      return static_cast<double>(first_bin_ + static_cast<std::int64_t>(k)) * bin_width_;
  }
  return static_cast<double>(first_bin_ + static_cast<std::int64_t>(bins_.size()) - 1) * bin_width_;
}

Distribution QuantileHistogram::describe() const {
  Distribution d;
  d.count = count_;
  if (count_ == 0) return d;
  d.mean = sum_ / static_cast<double>(count_);
  d.p10 = quantile(10);
  d.p50 = quantile(50);
  d.p90 = quantile(90);
  return d;
}

}  // namespace lps
