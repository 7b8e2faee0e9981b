#include "model/assist/ClickSegmentation.h"

#include <limits>
#include <queue>

namespace lps {
namespace {

using Entry = std::pair<float, uint32_t>;  // cost, point
using MinQueue = std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>>;

}  // namespace

std::vector<uint8_t> segmentFromClicks(const PointGraph& g, const std::vector<Click>& clicks,
                                       const ClickSegmentationOptions& o) {
  std::vector<uint8_t> selected(g.size(), 0);
  std::vector<float> cost(g.size(), std::numeric_limits<float>::infinity());
  std::vector<uint8_t> owner(g.size(), 0);  // 1 positive, 2 negative
  MinQueue queue;
  for (const Click& c : clicks) {
    if (c.point >= g.size()) continue;
    // A later click on the same point overrides an earlier one.
    cost[c.point] = 0.f;
    owner[c.point] = c.positive ? 1 : 2;
  }
  for (const Click& c : clicks) {
    if (c.point < g.size()) queue.emplace(0.f, c.point);
  }
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > cost[i]) continue;
    if (owner[i] == 1) selected[i] = 1;
    for (uint32_t e = g.edgeBegin(i); e < g.edgeEnd(i); ++e) {
      const uint32_t j = g.target(e);
      const float nd = d + g.cost(e);
      if (nd > o.max_cost || nd >= cost[j]) continue;
      cost[j] = nd;
      owner[j] = owner[i];
      queue.emplace(nd, j);
    }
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
