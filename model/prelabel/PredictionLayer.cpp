#include "model/prelabel/PredictionLayer.h"

#include <algorithm>
#include <tuple>

namespace lps {

void PredictionLayer::set(std::size_t scan, ScanPredictionPtr prediction) {
  if (prediction) {
    Entry entry;
    entry.prediction = std::move(prediction);
    scans_[scan] = std::move(entry);
  } else {
    scans_.erase(scan);
  }
}

ScanPredictionPtr PredictionLayer::find(std::size_t scan) const {
  auto it = scans_.find(scan);
  return it == scans_.end() ? nullptr : it->second.prediction;
}

const PredictionUncertainty& PredictionLayer::uncertaintyAt(const Entry& entry,
                                                            float threshold) const {
  if (entry.ranked_threshold != threshold) {
    entry.uncertainty = uncertaintyOf(entry.prediction->confidence, threshold);
    entry.ranked_threshold = threshold;
  }
  return entry.uncertainty;
}

PredictionUncertainty PredictionLayer::uncertainty(std::size_t scan, float threshold) const {
  auto it = scans_.find(scan);
  return it == scans_.end() ? PredictionUncertainty() : uncertaintyAt(it->second, threshold);
}

std::vector<std::size_t> PredictionLayer::scans() const {
  std::vector<std::size_t> out;
  out.reserve(scans_.size());
  for (const auto& entry : scans_) out.push_back(entry.first);
  return out;
}

std::vector<std::size_t> PredictionLayer::byUncertainty(float threshold) const {
  struct Ranked {
    double share, mean;
    std::size_t scan;
  };
  std::vector<Ranked> ranked;
  ranked.reserve(scans_.size());
  for (const auto& [scan, entry] : scans_) {
    const PredictionUncertainty& u = uncertaintyAt(entry, threshold);
    ranked.push_back({u.low_confidence_share, u.mean_confidence, scan});
  }
  std::sort(ranked.begin(), ranked.end(), [](const Ranked& a, const Ranked& b) {
    return std::make_tuple(-a.share, a.mean, a.scan) < std::make_tuple(-b.share, b.mean, b.scan);
  });
  std::vector<std::size_t> out;
  out.reserve(ranked.size());
  for (const Ranked& r : ranked) out.push_back(r.scan);
  return out;
}

std::optional<std::size_t> PredictionLayer::nextUncertain(std::optional<std::size_t> current,
                                                          float threshold) const {
  const std::vector<std::size_t> order = byUncertainty(threshold);
  if (order.empty()) return std::nullopt;
  if (current) {
    auto it = std::find(order.begin(), order.end(), *current);
    if (it != order.end() && std::next(it) != order.end()) return *std::next(it);
  }
  return order.front();
}

}  // namespace lps
