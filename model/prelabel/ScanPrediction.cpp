#include "model/prelabel/ScanPrediction.h"

namespace lps {

PredictionUncertainty uncertaintyOf(const std::vector<float>& confidence, float threshold) {
  PredictionUncertainty u;
  if (confidence.empty()) return u;
  double sum = 0.0;
  for (float c : confidence) {
    sum += c;
    if (c < threshold) ++u.low_confidence_points;
  }
  u.mean_confidence = sum / static_cast<double>(confidence.size());
  u.low_confidence_share =
      static_cast<double>(u.low_confidence_points) / static_cast<double>(confidence.size());
  return u;
}

std::vector<uint8_t> lowConfidenceMask(const std::vector<float>& confidence, float threshold) {
  std::vector<uint8_t> mask(confidence.size());
  for (std::size_t i = 0; i < confidence.size(); ++i) mask[i] = confidence[i] < threshold;
  return mask;
}

}  // namespace lps
