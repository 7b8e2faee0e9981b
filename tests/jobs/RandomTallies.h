#pragma once
// Labelled scans with fractional TP IoUs, and exact comparisons of panoptic tallies, for the
// tests of tallies that shards exchange.

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/metrics/PanopticCounts.h"

namespace lps::test {

struct LabelledScan {
  PanopticLabels gt, pred;
};

// GT of things (car, person) in instance blocks, stuff, unlabelled points and an id the schema
// does not know; the prediction is the GT with a share of points moved to other classes or
// instances, so TP IoUs are fractions that differ from scan to scan.
inline std::vector<LabelledScan> randomScans(std::size_t count, uint32_t seed) {
  std::mt19937 rng(seed);
  const uint32_t stuff[] = {40, 48, 50, 70, 72};
  std::vector<LabelledScan> scans;
  for (std::size_t s = 0; s < count; ++s) {
    std::vector<uint32_t> gt, pred;
    const std::size_t points = 1500 + rng() % 1000;
    for (std::size_t i = 0; i < points; ++i) {
      const std::size_t block = i / 100;
      uint32_t label;
      if (block % 3 == 0) {
        label = (block % 2 ? 10u : 30u) | static_cast<uint32_t>(block + 1) << 16;
      } else if (block % 7 == 1) {
        label = (i % 50 == 0) ? 7777u : 0u;
      } else {
        label = stuff[block % 5];
      }
      gt.push_back(label);
    }
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double noise = 0.05 + 0.4 * u(rng);
    for (uint32_t label : gt) {
      uint32_t p = label;
      if (u(rng) < noise) p = (rng() % 2) ? stuff[rng() % 5] : (label & 0xFFFF) | (99u << 16);
      pred.push_back(p);
    }
    scans.push_back({PanopticLabels(std::move(gt)), PanopticLabels(std::move(pred))});
  }
  return scans;
}

inline bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline void expectSameCounts(const PanopticCounts& a, const PanopticCounts& b) {
  EXPECT_EQ(a.num_classes, b.num_classes);
  EXPECT_EQ(a.confusion, b.confusion);
  EXPECT_EQ(a.tp, b.tp);
  EXPECT_EQ(a.fp, b.fp);
  EXPECT_EQ(a.fn, b.fn);
  EXPECT_EQ(a.unknown_gt_ids, b.unknown_gt_ids);
  EXPECT_EQ(a.unknown_pred_ids, b.unknown_pred_ids);
  EXPECT_EQ(a.scans, b.scans);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.evaluated_points, b.evaluated_points);
  ASSERT_EQ(a.scan_iou_sums.size(), b.scan_iou_sums.size());
  for (const auto& [position, sums] : a.scan_iou_sums) {
    ASSERT_TRUE(b.scan_iou_sums.count(position)) << position;
    const std::vector<double>& other = b.scan_iou_sums.at(position);
    ASSERT_EQ(sums.size(), other.size());
    for (std::size_t c = 0; c < sums.size(); ++c) {
      EXPECT_TRUE(sameBits(sums[c], other[c])) << "position " << position << " class " << c;
    }
  }
}

}  // namespace lps::test
