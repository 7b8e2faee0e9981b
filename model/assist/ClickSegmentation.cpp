#include "model/assist/ClickSegmentation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace lps {
namespace {

using Entry = std::pair<float, uint32_t>;  // cost, point
using MinQueue = std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>>;

// An edge's cost to `power`; the usual powers without std::pow, which dominates a solve.
float weight(float cost, float power) {
  if (power == 1.f) return cost;
  if (power == 4.f) return (cost * cost) * (cost * cost);
  return std::pow(cost, power);
}

// Multi-source Dijkstra from the clicks (only the positive ones where `positive_only`), an edge
// weighing its cost to the power `power`. With `within` the search stays on the points where it
// is set (and the clicks); without it, up to `max_cost`. `source` gets the index of the click
// each point is cheapest to reach from (-1 where none reaches).
std::vector<float> cheapestClick(const PointGraph& g, const std::vector<Click>& clicks,
                                 bool positive_only, float power, float max_cost,
                                 const std::vector<uint8_t>* within, std::vector<int32_t>& source) {
  std::vector<float> cost(g.size(), std::numeric_limits<float>::infinity());
  source.assign(g.size(), -1);
  MinQueue queue;
  for (std::size_t k = 0; k < clicks.size(); ++k) {
    const Click& c = clicks[k];
    if (c.point >= g.size() || (positive_only && !c.positive)) continue;
    cost[c.point] = 0.f;
    source[c.point] = static_cast<int32_t>(k);
    queue.emplace(0.f, c.point);
  }
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > cost[i]) continue;
    for (uint32_t e = g.edgeBegin(i); e < g.edgeEnd(i); ++e) {
      const uint32_t j = g.target(e);
      const float nd = d + weight(g.cost(e), power);
      if ((within ? !(*within)[j] : nd > max_cost) || nd >= cost[j]) continue;
      cost[j] = nd;
      source[j] = source[i];
      queue.emplace(nd, j);
    }
  }
  return cost;
}

}  // namespace

std::vector<uint8_t> segmentFromClicks(const PointGraph& g, const std::vector<Click>& all_clicks,
                                       const ClickSegmentationOptions& o) {
  // A later click on the same point overrides an earlier one: the earlier one neither reaches
  // nor competes.
  std::vector<Click> clicks;
  for (std::size_t k = 0; k < all_clicks.size(); ++k) {
    const auto later = std::find_if(all_clicks.begin() + k + 1, all_clicks.end(),
                                    [&](const Click& c) { return c.point == all_clicks[k].point; });
    if (later == all_clicks.end()) clicks.push_back(all_clicks[k]);
  }
  // Where the positive clicks reach, and where any click does: a negative click competes
  // within its own reach, as a positive one does.
  const auto reachOf = [&](bool positive_only) {
    std::vector<int32_t> unused;
    const std::vector<float> cost =
        cheapestClick(g, clicks, positive_only, 1.f, o.max_cost, nullptr, unused);
    std::vector<uint8_t> within(g.size(), 0);
    for (std::size_t i = 0; i < g.size(); ++i) within[i] = cost[i] <= o.max_cost;
    return within;
  };
  const std::vector<uint8_t> positive_reach = reachOf(true), any_reach = reachOf(false);
  std::vector<int32_t> owner;
  (void)cheapestClick(g, clicks, false, o.boundary_power, 0.f, &any_reach, owner);  // owners only
  std::vector<uint8_t> selected(g.size(), 0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    selected[i] = positive_reach[i] && owner[i] >= 0 && clicks[owner[i]].positive;
  }
  return selected;
}

bool nextSimulatedClick(const PointGraph& g, const std::vector<uint8_t>& truth,
                        const std::vector<uint8_t>& selected, Click& click) {
  const std::size_t n = g.size();
  // Error kind per point: 1 missed, 2 wrongly selected, 0 right.
  std::vector<uint8_t> kind(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (truth[i] && !selected[i]) kind[i] = 1;
    if (!truth[i] && selected[i]) kind[i] = 2;
  }
  // Connected error regions (same kind, joined by graph edges); keep the largest.
  std::vector<uint32_t> component(n, 0);
  std::vector<uint32_t> best, members, stack;
  uint32_t next_id = 0;
  for (uint32_t s = 0; s < n; ++s) {
    if (!kind[s] || component[s]) continue;
    ++next_id;
    members.clear();
    stack.assign(1, s);
    component[s] = next_id;
    while (!stack.empty()) {
      const uint32_t i = stack.back();
      stack.pop_back();
      members.push_back(i);
      for (uint32_t e = g.edgeBegin(i); e < g.edgeEnd(i); ++e) {
        const uint32_t j = g.target(e);
        if (kind[j] == kind[s] && !component[j]) {
          component[j] = next_id;
          stack.push_back(j);
        }
      }
    }
    if (members.size() > best.size()) best = members;
  }
  if (best.empty()) return false;

  // Distance from the region's border (points with a neighbour outside it), along edges.
  const uint32_t id = component[best[0]];
  std::vector<float> depth(n, std::numeric_limits<float>::infinity());
  MinQueue queue;
  for (uint32_t i : best) {
    for (uint32_t e = g.edgeBegin(i); e < g.edgeEnd(i); ++e) {
      if (component[g.target(e)] != id) {
        depth[i] = 0.f;
        queue.emplace(0.f, i);
        break;
      }
    }
  }
  uint32_t centre = best[0];
  if (queue.empty()) {
    // The region has no border in the graph (an isolated object): its first point in a
    // breadth-first order from a border would be arbitrary, so take the point most connected.
    for (uint32_t i : best) {
      if (g.edgeEnd(i) - g.edgeBegin(i) > g.edgeEnd(centre) - g.edgeBegin(centre)) centre = i;
    }
  } else {
    float deepest = -1.f;
    while (!queue.empty()) {
      const auto [d, i] = queue.top();
      queue.pop();
      if (d > depth[i]) continue;
      if (d > deepest || (d == deepest && i < centre)) deepest = d, centre = i;
      for (uint32_t e = g.edgeBegin(i); e < g.edgeEnd(i); ++e) {
        const uint32_t j = g.target(e);
        if (component[j] != id) continue;
        const float nd = d + g.length(e);
        if (nd < depth[j]) {
          depth[j] = nd;
          queue.emplace(nd, j);
        }
      }
    }
  }
  click.point = centre;
  click.positive = kind[centre] == 1;
  return true;
}

}  // namespace lps
