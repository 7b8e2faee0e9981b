#pragma once
// Click-to-segment measured the way interactive segmentation is: for every labelled thing
// instance with at least `min_points` points, the click robot (nextSimulatedClick) clicks until
// the IoU reaches 0.9 (but at least 5 times) or `max_clicks` is reached; IoU after 1, 3, 5
// clicks and NoC@80/85/90 (clicks until the IoU reaches that, `max_clicks` when never).

#include <string>
#include <vector>

#include "model/assist/ClickSegmentation.h"
#include "model/core/PanopticLabels.h"
#include "model/schema/LabelSchema.h"

namespace lps {

struct InteractiveOptions {
  int max_clicks = 20;
  int min_points = 50;
  ClickSegmentationOptions segmentation;
};

struct InstanceClicks {
  int learning = 0;
  uint32_t points = 0;
  std::vector<double> iou;  // after click 1, 2, ..., max_clicks (the last value repeated)
  int clicks = 0;           // clicks made (the robot stops early)
  double seconds = 0;       // time in segmentFromClicks, over those clicks
  double slowest = 0;       // seconds of the slowest of them
  int clicksTo(double threshold, int max_clicks) const;
};

std::vector<InstanceClicks> evaluateClicks(const PointGraph& graph, const PanopticLabels& labels,
                                           const LabelSchema& schema,
                                           const InteractiveOptions& options = {});

struct InteractiveSummary {
  std::string name;
  std::size_t instances = 0;
  double iou_at_1 = 0, iou_at_3 = 0, iou_at_5 = 0;
  double noc_80 = 0, noc_85 = 0, noc_90 = 0;
  double ms_per_click = 0, max_ms_per_click = 0;
};

// Means over `instances` (all when learning < 0, else those of that class).
InteractiveSummary summarise(const std::vector<InstanceClicks>& instances, int learning,
                             int max_clicks, const std::string& name);

}  // namespace lps
