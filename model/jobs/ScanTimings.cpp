#include "model/jobs/ScanTimings.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <sstream>

namespace lps {

double meanOf(const std::vector<double>& values) {
  if (values.empty()) return 0.0;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

double medianOf(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

TimingSummary summariseTimings(const std::vector<ScanTiming>& timings) {
  std::vector<double> total, projection, network, fusion, backprojection;
  for (const ScanTiming& t : timings) {
    total.push_back(t.total_ms);
    projection.push_back(t.projection_ms);
    network.push_back(t.network_ms);
    fusion.push_back(t.fusion_ms);
    backprojection.push_back(t.backprojection_ms);
  }
  TimingSummary s;
  s.scans = timings.size();
  s.total_mean_ms = meanOf(total);
  s.total_median_ms = medianOf(total);
  s.projection_mean_ms = meanOf(projection);
  s.network_mean_ms = meanOf(network);
  s.fusion_mean_ms = meanOf(fusion);
  s.backprojection_mean_ms = meanOf(backprojection);
  return s;
}

std::string serialiseTimings(const std::vector<ScanTiming>& timings) {
  std::string text;
  char line[256];
  for (const ScanTiming& t : timings) {
    std::snprintf(line, sizeof line, "%a %a %a %a %a\n", t.total_ms, t.projection_ms, t.network_ms,
                  t.fusion_ms, t.backprojection_ms);
    text += line;
  }
  return text;
}

Result<std::vector<ScanTiming>> parseTimings(const std::string& text) {
  std::vector<ScanTiming> timings;
  std::istringstream lines(text);
  std::string line;
  std::size_t number = 0;
  while (std::getline(lines, line)) {
    ++number;
    if (line.empty()) continue;
    double v[5];
    const char* p = line.c_str();
    for (double& value : v) {
      char* end = nullptr;
      value = std::strtod(p, &end);
      if (end == p) {
        return badInput("scan timings line " + std::to_string(number) +
                        ": expected 5 numbers, got '" + line + "'");
      }
      p = end;
    }
    while (*p == ' ' || *p == '\r' || *p == '\t') ++p;
    if (*p != '\0') {
      return badInput("scan timings line " + std::to_string(number) + ": unexpected '" +
                      std::string(p) + "' after 5 numbers");
    }
    timings.push_back(ScanTiming{v[0], v[1], v[2], v[3], v[4]});
  }
  return timings;
}

}  // namespace lps
