#include "model/statistics/Distribution.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace lps {

Distribution::Distribution()
    : mean(std::numeric_limits<double>::quiet_NaN()), p10(mean), p50(mean), p90(mean) {}

std::uint64_t nearestRank(int percent, std::uint64_t n) {
  // Integer arithmetic: 0.1 * n in floating point can land just above an integer.
  const std::uint64_t rank = (static_cast<std::uint64_t>(percent) * n + 99) / 100;
  return std::clamp<std::uint64_t>(rank, 1, n);
}

Distribution describeValues(std::vector<double> values) {
  Distribution d;
  d.count = values.size();
  if (values.empty()) return d;
  std::sort(values.begin(), values.end());
  d.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(d.count);
  d.p10 = values[nearestRank(10, d.count) - 1];
  d.p50 = values[nearestRank(50, d.count) - 1];
  d.p90 = values[nearestRank(90, d.count) - 1];
  return d;
}

}  // namespace lps
