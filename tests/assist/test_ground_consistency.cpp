// dropGroundInconsistentLabels on a hand-made labelling: every combination of ground mask and
// class kind, worked out by hand.

#include <gtest/gtest.h>

#include "model/assist/GroundConsistency.h"

namespace lps {
namespace {

TEST(GroundConsistency, KeepsGroundClassesOnGroundAndTheRestOffIt) {
  // raw classes: road 40, sidewalk 48, terrain 72, car 10 (instance 3), building 50, vegetation
  // 70, unlabelled 0.
  PanopticLabels labels(10);
  const uint32_t car = PanopticLabels::compose(10, 3);
  const uint32_t values[10] = {40, 48, 72, car, 50, 40, car, 50, 70, 70};
  const std::vector<uint8_t> ground = {1, 1, 0, 1, 0, 0, 0, 1, 1, 0};
  for (std::size_t i = 0; i < 10; ++i) labels.set(i, values[i]);
  auto dropped = dropGroundInconsistentLabels(labels, ground);
  ASSERT_TRUE(dropped) << dropped.error().message;
  // Dropped: terrain off the ground (2), car on it (3), road off it (5), building on it (7).
  EXPECT_EQ(*dropped, 4u);
  const uint32_t expected[10] = {40, 48, 0, 0, 50, 0, car, 0, 70, 70};
  for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(labels.values()[i], expected[i]) << "point " << i;
}

TEST(GroundConsistency, RefusesAMaskOfAnotherSize) {
  PanopticLabels labels(3);
  auto dropped = dropGroundInconsistentLabels(labels, {1, 0});
  ASSERT_FALSE(dropped);
  EXPECT_NE(dropped.error().message.find("2 points"), std::string::npos);
}

}  // namespace
}  // namespace lps
