// QuantileHistogram and describeValues: nearest-rank quantiles, bins centred on multiples.

#include <gtest/gtest.h>

#include <cmath>

#include "model/statistics/QuantileHistogram.h"

namespace lps {
namespace {

TEST(NearestRank, IsTheCeilingOfTheFractionOfTheCount) {
  EXPECT_EQ(nearestRank(10, 10), 1u);
  EXPECT_EQ(nearestRank(10, 11), 2u);
  EXPECT_EQ(nearestRank(50, 4), 2u);
  EXPECT_EQ(nearestRank(50, 5), 3u);
  EXPECT_EQ(nearestRank(90, 10), 9u);
  EXPECT_EQ(nearestRank(90, 11), 10u);
  EXPECT_EQ(nearestRank(10, 1), 1u);
  EXPECT_EQ(nearestRank(10, 3), 1u);  // rank 0.3 rounds up to the smallest value
}

TEST(DescribeValues, ExactFiguresOfUnsortedValues) {
  const Distribution d = describeValues({9, 1, 5, 3, 7, 2, 8, 4, 6, 10});
  EXPECT_EQ(d.count, 10u);
  EXPECT_DOUBLE_EQ(d.mean, 5.5);
  EXPECT_EQ(d.p10, 1);
  EXPECT_EQ(d.p50, 5);
  EXPECT_EQ(d.p90, 9);
  const Distribution empty = describeValues({});
  EXPECT_EQ(empty.count, 0u);
  EXPECT_TRUE(std::isnan(empty.mean) && std::isnan(empty.p50));
}

TEST(QuantileHistogram, QuantilesAreValuesRoundedToTheBinWidth) {
  QuantileHistogram h(0.0, 1.0, 0.01);
  for (double v : {0.0, 0.0, 0.123, 0.456, 0.4549, 0.999, 0.7}) h.add(v);
  EXPECT_EQ(h.count(), 7u);
  EXPECT_EQ(h.clamped(), 0u);
  // Sorted: 0, 0, 0.123, 0.4549, 0.456, 0.7, 0.999; ranks 1, 4, 7.
  EXPECT_DOUBLE_EQ(h.quantile(10), 0.0);  // zero stays exactly zero: bin 0 is centred on it
  EXPECT_NEAR(h.quantile(50), 0.45, 1e-12);
  EXPECT_NEAR(h.quantile(90), 1.0, 1e-12);
  const Distribution d = h.describe();
  EXPECT_NEAR(d.mean, (0.123 + 0.456 + 0.4549 + 0.999 + 0.7) / 7, 1e-12);
}

TEST(QuantileHistogram, ValuesOutsideTheExtentAreClampedAndCounted) {
  QuantileHistogram h(-1.0, 1.0, 0.5);
  h.add(-7.0);
  h.add(0.2);
  h.add(3.0);
  EXPECT_EQ(h.clamped(), 2u);
  EXPECT_DOUBLE_EQ(h.quantile(10), -1.0);
  EXPECT_DOUBLE_EQ(h.quantile(50), 0.0);
  EXPECT_DOUBLE_EQ(h.quantile(90), 1.0);
  EXPECT_NEAR(h.describe().mean, (-7.0 + 0.2 + 3.0) / 3, 1e-12);  // the mean stays exact
}

TEST(QuantileHistogram, MergeEqualsAddingEverythingToOne) {
  QuantileHistogram a(0.0, 10.0, 0.1), b(0.0, 10.0, 0.1), all(0.0, 10.0, 0.1);
  for (int i = 0; i < 50; ++i) {
    const double v = std::fmod(i * 3.7, 10.0);
    (i % 2 ? a : b).add(v);
    all.add(v);
  }
  a.merge(b);
  for (int p : {10, 50, 90}) EXPECT_EQ(a.quantile(p), all.quantile(p)) << p;
  EXPECT_EQ(a.count(), all.count());
  EXPECT_THROW(a.merge(QuantileHistogram(0.0, 5.0, 0.1)), std::invalid_argument);
}

}  // namespace
}  // namespace lps
