#include "model/assist/InteractiveScore.h"

#include <algorithm>
#include <chrono>
#include <map>

#include "model/core/Ratio.h"

namespace lps {

int InstanceClicks::clicksTo(double threshold, int max_clicks) const {
  for (std::size_t k = 0; k < iou.size(); ++k) {
    if (iou[k] >= threshold) return static_cast<int>(k) + 1;
  }
  return max_clicks;
}

std::vector<InstanceClicks> evaluateClicks(const PointGraph& graph, const PanopticLabels& labels,
                                           const LabelSchema& schema, const InteractiveOptions& o) {
  // Instance key: learning class and id, as ClusterScore counts them.
  std::map<std::pair<int, uint32_t>, std::vector<uint32_t>> instances;
  for (std::size_t i = 0; i < labels.size() && i < graph.size(); ++i) {
    if (labels.instance(i) == 0) continue;
    const int learning = schema.toLearning(labels.semantic(i));
    if (learning < 0 || !schema.isThing(learning)) continue;
    instances[{learning, labels.instance(i)}].push_back(static_cast<uint32_t>(i));
  }
  std::vector<InstanceClicks> out;
  std::vector<uint8_t> truth(graph.size(), 0);
  for (const auto& [key, points] : instances) {
    if (static_cast<int>(points.size()) < o.min_points) continue;
    for (uint32_t i : points) truth[i] = 1;
    InstanceClicks r;
    r.learning = key.first;
    r.points = static_cast<uint32_t>(points.size());
    std::vector<Click> clicks;
    std::vector<uint8_t> selected(graph.size(), 0);
    double iou = 0;
    while (static_cast<int>(clicks.size()) < o.max_clicks) {
      Click c;
      if (!nextSimulatedClick(graph, truth, selected, c)) break;  // perfect
      clicks.push_back(c);
      const auto start = std::chrono::steady_clock::now();
      selected = segmentFromClicks(graph, clicks, o.segmentation);
      const double took =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      r.seconds += took;
      r.slowest = std::max(r.slowest, took);
      std::size_t inter = 0, uni = 0;
      for (std::size_t i = 0; i < truth.size(); ++i) {
        inter += truth[i] && selected[i];
        uni += truth[i] || selected[i];
      }
      iou = ratioOrZero(inter, uni);
      r.iou.push_back(iou);
      if (iou >= 0.9 && r.iou.size() >= 5) break;
    }
    r.clicks = static_cast<int>(clicks.size());
    r.iou.resize(o.max_clicks, r.iou.empty() ? 1.0 : r.iou.back());
    for (uint32_t i : points) truth[i] = 0;
    out.push_back(std::move(r));
  }
  return out;
}

InteractiveSummary summarise(const std::vector<InstanceClicks>& instances, int learning,
                             int max_clicks, const std::string& name) {
  InteractiveSummary s;
  s.name = name;
  double seconds = 0;
  std::size_t clicks = 0;
  for (const InstanceClicks& r : instances) {
    if (learning >= 0 && r.learning != learning) continue;
    ++s.instances;
    s.iou_at_1 += r.iou[0];
    s.iou_at_3 += r.iou[std::min(2, max_clicks - 1)];
    s.iou_at_5 += r.iou[std::min(4, max_clicks - 1)];
    s.noc_80 += r.clicksTo(0.80, max_clicks);
    s.noc_85 += r.clicksTo(0.85, max_clicks);
    s.noc_90 += r.clicksTo(0.90, max_clicks);
    seconds += r.seconds;
    clicks += r.clicks;
    s.max_ms_per_click = std::max(s.max_ms_per_click, 1000 * r.slowest);
  }
  if (s.instances) {
    const double n = static_cast<double>(s.instances);
    for (double* v : {&s.iou_at_1, &s.iou_at_3, &s.iou_at_5, &s.noc_80, &s.noc_85, &s.noc_90}) {
      *v /= n;
    }
  }
  s.ms_per_click = ratioOrZero(1000 * seconds, clicks);
  return s;
}

}  // namespace lps
