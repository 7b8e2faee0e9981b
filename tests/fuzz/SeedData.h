#pragma once
// Small valid inputs shared by the fuzz targets' seed corpora.

#include <cstring>
#include <string>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/core/Scan.h"

namespace lps::fuzz {

// `n` points on a ring 5-10 m around the sensor, remission rising from 0 to 1.
inline std::vector<LidarPoint> ringPoints(std::size_t n) {
  std::vector<LidarPoint> points(n);
  for (std::size_t i = 0; i < n; ++i) {
    const float t = static_cast<float>(i) / static_cast<float>(n);
    points[i] = {5.f + 5.f * t, -3.f + 6.f * t, -1.5f + t, t};
  }
  return points;
}

// Raw bytes of a trivially copyable array.
template <class T>
std::string bytesOf(const std::vector<T>& values) {
  std::string out(values.size() * sizeof(T), '\0');
  if (!values.empty()) std::memcpy(&out[0], values.data(), out.size());
  return out;
}

// `n` SemanticKITTI labels: car instances, road, building, unlabelled.
inline PanopticLabels sampleLabels(std::size_t n) {
  PanopticLabels labels(n);
  const uint32_t kinds[] = {PanopticLabels::compose(10, 1), PanopticLabels::compose(10, 2),
                            PanopticLabels::compose(40, 0), PanopticLabels::compose(50, 0), 0};
  for (std::size_t i = 0; i < n; ++i) labels.values()[i] = kinds[i % 5];
  return labels;
}

}  // namespace lps::fuzz
