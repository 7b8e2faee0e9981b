#pragma once
// A neighbourhood graph over a point set for click-to-segment: every point joins its nearest
// neighbours within a radius (both ways, so the graph is symmetric). An edge's cost is its
// length, stretched where the surface bends (normals apart) and raised by a fixed penalty where
// it crosses between regions a prior tells apart (ground / not ground, or a network's classes),
// so that a selection grows along an object's surface and stops where it meets something else.
// Points the prior is unsure of (`uncertain`) cost less to cross into or out of: a click still
// reaches them, but a click on one cannot take back the object behind it for free.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace lps {

struct PointGraphOptions {
  float radius = 0.5f;          // metres
  int neighbours = 8;           // nearest within the radius, before symmetrising
  float normal_weight = 2.f;    // cost x (1 + weight (1 - |n_a . n_b|))
  float region_penalty = 10.f;  // metres of cost to cross between regions
  float normal_radius = 0.5f;   // PCA neighbourhood of the normals (<= radius)
  // Cost to cross between regions where either end is uncertain: half the 4 m reach of a click
  // (ClickSegmentation.h), so a click near such a point still takes it.
  float uncertain_penalty = 2.f;
};

class PointGraph {
 public:
  // `region` per point (any ids; empty = one region); `uncertain` per point (empty = none) marks
  // the points whose region the prior is unsure of. Non-finite points get no edges.
  static PointGraph build(const std::vector<Eigen::Vector3f>& points,
                          const std::vector<uint32_t>& region, const PointGraphOptions& o = {},
                          const std::vector<uint8_t>& uncertain = {});

  std::size_t size() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  // Edges of point i: [edgeBegin(i), edgeEnd(i)).
  uint32_t edgeBegin(uint32_t i) const { return offsets_[i]; }
  uint32_t edgeEnd(uint32_t i) const { return offsets_[i + 1]; }
  uint32_t target(uint32_t e) const { return targets_[e]; }
  float cost(uint32_t e) const { return costs_[e]; }
  float length(uint32_t e) const { return lengths_[e]; }
  std::size_t edgeCount() const { return targets_.size(); }

 private:
  std::vector<uint32_t> offsets_;
  std::vector<uint32_t> targets_;
  std::vector<float> costs_;
  std::vector<float> lengths_;
};

}  // namespace lps
