#pragma once
// Per-scan timings of a batch job, gathered from every shard or MPI rank into one summary.
// Timings travel as text with hexadecimal floats, so the summary from gathered timings equals
// the summary the ranks' own numbers give, bit for bit, on any mix of machines.

#include <cstddef>
#include <string>
#include <vector>

#include "model/core/Result.h"

namespace lps {

struct ScanTiming {
  double total_ms = 0;  // the whole scan, wall clock
  double projection_ms = 0, network_ms = 0, fusion_ms = 0, backprojection_ms = 0;
};

struct TimingSummary {
  std::size_t scans = 0;
  double total_mean_ms = 0, total_median_ms = 0;
  double projection_mean_ms = 0, network_mean_ms = 0, fusion_mean_ms = 0,
         backprojection_mean_ms = 0;
};

// Means and the median of the totals; all 0 for no scans.
TimingSummary summariseTimings(const std::vector<ScanTiming>& timings);

// One line per scan: five hexadecimal floats.
std::string serialiseTimings(const std::vector<ScanTiming>& timings);
Result<std::vector<ScanTiming>> parseTimings(const std::string& text);

// Mean and median of a list (0 when empty); the median of an even count is the mean of the two
// middle values.
double meanOf(const std::vector<double>& values);
double medianOf(std::vector<double> values);

}  // namespace lps
