// numpyMean: numpy's summation order.

#include <gtest/gtest.h>

#include <vector>

#include "model/metrics/ReferenceMean.h"

namespace lps {
namespace {

TEST(NumpyMean, SumsSmallListsInOrderAndLongerOnesWithEightAccumulators) {
  // Below 8 values numpy adds left to right: (1e16 + 1) + 1 loses both ones.
  EXPECT_EQ(numpyPairwiseSum(std::vector<double>{1e16, 1.0, 1.0}.data(), 3), 1e16);
  // With 9 values: r0..r7 = the first eight, combined as ((r0+r1)+(r2+r3))+((r4+r5)+(r6+r7)),
  // then + a8. Here (1 + 1) is formed before it meets 1e16, so it survives.
  const std::vector<double> nine = {1e16, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  EXPECT_EQ(numpyPairwiseSum(nine.data(), nine.size()), 1e16 + 2.0);
  double sequential = 0.0;
  for (double v : nine) sequential += v;
  EXPECT_EQ(sequential, 1e16);
  EXPECT_DOUBLE_EQ(numpyMean({1.0, 2.0, 3.0, 4.0}), 2.5);
  EXPECT_EQ(numpyMean({}), 0.0);
}

TEST(NumpyMean, SplitsLongListsInHalvesOfMultiplesOfEight) {
  // 200 values: halves of 96 and 104 (100 rounded down to a multiple of 8). A 1e16 at index 0
  // and 1.0 at indices 96 and 97: the ones meet each other in the second half's accumulators
  // (r0 and r1, summed as r0 + r1) and survive; a left-to-right sum would lose them.
  std::vector<double> v(200, 0.0);
  v[0] = 1e16;
  v[96] = 1.0;
  v[97] = 1.0;
  EXPECT_EQ(numpyPairwiseSum(v.data(), v.size()), 1e16 + 2.0);
  v[97] = 0.0;
  v[98] = 1.0;  // r0 + r2 still meet in ((r0 + r1) + (r2 + r3))
  EXPECT_EQ(numpyPairwiseSum(v.data(), v.size()), 1e16 + 2.0);
}

}  // namespace
}  // namespace lps
