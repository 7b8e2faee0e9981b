#pragma once
// Click-to-segment: positive and negative clicks on points compete over the PointGraph by
// seeded geodesic growth (multi-source Dijkstra). The selection reaches `max_cost` of plain
// geodesic cost from the positive clicks (so the first click does not take the whole connected
// scan); there every point goes to the click it is cheapest to reach from (among the clicks that
// reach it, each within `max_cost`), where a path costs the sum of its edges' costs to the power
// `boundary_power`. With the power one a negative click took everything nearer to it than to the
// positive clicks: a click just past an object's border took back the half of the object next
// to it. With the fourth power one dear
// edge (a gap, a bend, a change of region) outweighs hundreds of cheap ones, so the border
// between a positive and a negative click falls at the strongest boundary between them, not
// halfway (between the geodesic split, power 1, and the weakest-link cut of watershed methods,
// power infinity); on an even surface it is still the geodesic split. Chosen over min-cut or
// random walks because one solve touches only the points near the clicks (well under 100 ms a
// click on a 120k-point scan) and its answer is easy to predict.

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
  // Which click a point goes to: the cheapest by the sum of edge costs to this power (1 = plain
  // geodesic). 4 was the best of 1, 2, 4 and the weakest-link cut on the simulated seed-5
  // sequence (README).
  float boundary_power = 4.f;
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
