#pragma once
// Click-to-segment: positive and negative clicks on points compete over the PointGraph by
// seeded geodesic growth (multi-source Dijkstra). Every point goes to the click it is cheapest
// to reach from; the selection is what the positive clicks win, up to `max_cost` away (so the
// first click does not take the whole connected scan). Chosen over min-cut or random walks
// because one solve touches only the points near the clicks (well under 100 ms a click on a
// 120k-point scan) and its answer is easy to predict: a click owns its surroundings until
// another click is closer.

#include <cstdint>
#include <vector>

#include "model/assist/PointGraph.h"

namespace lps {

struct Click {
  uint32_t point = 0;
  bool positive = true;
};

struct ClickSegmentationOptions {
  float max_cost = 4.f;  // metres of geodesic cost a positive click reaches at most
};

// Per point 1 = selected. Clicks on points outside the graph are ignored.
std::vector<uint8_t> segmentFromClicks(const PointGraph& graph, const std::vector<Click>& clicks,
                                       const ClickSegmentationOptions& options = {});

// The interactive-segmentation click robot: the next click goes to the centre of the largest
// error region (connected over the graph): positive inside missed truth points, negative inside
// wrongly selected ones. The centre is the region's point farthest (along the graph's edges)
// from the region's border. Returns false when nothing is wrong.
bool nextSimulatedClick(const PointGraph& graph, const std::vector<uint8_t>& truth,
                        const std::vector<uint8_t>& selected, Click& click);

}  // namespace lps
