// ratioOrZero: counts over counts as the score structs report them.

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>

#include "model/core/Ratio.h"

namespace lps {
namespace {

static_assert(ratioOrZero(1, 4) == 0.25);  // usable where the scores are constants

TEST(RatioOrZero, DividesCountsOfAnyIntegerType) {
  EXPECT_EQ(ratioOrZero(uint64_t{3}, std::size_t{4}), 0.75);
  EXPECT_EQ(ratioOrZero(int64_t{-1}, 8u), -0.125);
  EXPECT_EQ(ratioOrZero(2.5, std::size_t{2}), 1.25);  // a sum over a count: a mean
}

TEST(RatioOrZero, NothingToDivideByIsZero) {
  EXPECT_EQ(ratioOrZero(uint64_t{7}, uint64_t{0}), 0.0);
  EXPECT_EQ(ratioOrZero(0, 0), 0.0);
  EXPECT_EQ(ratioOrZero(1.0, 0.0), 0.0);
}

TEST(RatioOrZero, CountsUpTo2To53AreExact) {
  const uint64_t big = uint64_t{1} << 53;
  EXPECT_EQ(ratioOrZero(big, big / 2), 2.0);
  EXPECT_EQ(ratioOrZero(big - 1, big), 1.0 - 1.0 / 9007199254740992.0);
}

}  // namespace
}  // namespace lps
