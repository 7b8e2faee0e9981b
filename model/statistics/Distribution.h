#pragma once
// Summary of a set of values as `lps stats` reports it: count, mean and the 10/50/90% quantiles.
// Quantiles use the nearest-rank definition: the p% quantile of n sorted values is the
// ceil(p * n / 100)-th smallest (the smallest when that rank is 0). Without values every
// figure but the count is NaN.

#include <cstdint>
#include <vector>

namespace lps {

struct Distribution {
  std::uint64_t count = 0;
  double mean;
  double p10;
  double p50;
  double p90;
  Distribution();
};

// 1-based nearest rank of the p% quantile among n values (n > 0).
std::uint64_t nearestRank(int percent, std::uint64_t n);

// Exact figures of `values` (any order); used where values are few (per scan, per instance).
Distribution describeValues(std::vector<double> values);

}  // namespace lps
