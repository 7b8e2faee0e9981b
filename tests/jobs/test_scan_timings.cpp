// Per-scan timing aggregation and its exchange format between ranks.

#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "model/jobs/ScanTimings.h"

namespace lps {
namespace {

TEST(ScanTimings, SummaryByHand) {
  const std::vector<ScanTiming> t = {
      {3, 1, 2, 0, 0}, {1, 0, 1, 0, 0}, {2, 0, 1, 1, 0}, {10, 2, 4, 1, 3}};
  const TimingSummary s = summariseTimings(t);
  EXPECT_EQ(s.scans, 4u);
  EXPECT_DOUBLE_EQ(s.total_mean_ms, 4.0);
  EXPECT_DOUBLE_EQ(s.total_median_ms, 2.5);  // (2 + 3) / 2
  EXPECT_DOUBLE_EQ(s.projection_mean_ms, 0.75);
  EXPECT_DOUBLE_EQ(s.network_mean_ms, 2.0);
  EXPECT_DOUBLE_EQ(s.fusion_mean_ms, 0.5);
  EXPECT_DOUBLE_EQ(s.backprojection_mean_ms, 0.75);
  const TimingSummary odd = summariseTimings({t[0], t[1], t[3]});
  EXPECT_DOUBLE_EQ(odd.total_median_ms, 3.0);
  const TimingSummary none = summariseTimings({});
  EXPECT_EQ(none.scans, 0u);
  EXPECT_EQ(none.total_mean_ms, 0.0);
  EXPECT_EQ(none.total_median_ms, 0.0);
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(ScanTimings, ExchangeKeepsEveryBit) {
  const std::vector<ScanTiming> t = {
      {0.1, 1.0 / 3.0, 2e-300, std::numeric_limits<double>::denorm_min(), 123456789.123456789},
      {0, -0.0, 1e300, 7.25, 0.3}};
  auto back = parseTimings(serialiseTimings(t));
  ASSERT_TRUE(back) << back.message();
  ASSERT_EQ(back->size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_TRUE(sameBits((*back)[i].total_ms, t[i].total_ms)) << i;
    EXPECT_TRUE(sameBits((*back)[i].projection_ms, t[i].projection_ms)) << i;
    EXPECT_TRUE(sameBits((*back)[i].network_ms, t[i].network_ms)) << i;
    EXPECT_TRUE(sameBits((*back)[i].fusion_ms, t[i].fusion_ms)) << i;
    EXPECT_TRUE(sameBits((*back)[i].backprojection_ms, t[i].backprojection_ms)) << i;
  }
  auto empty = parseTimings(serialiseTimings({}));
  ASSERT_TRUE(empty);
  EXPECT_TRUE(empty->empty());
}

TEST(ScanTimings, MalformedLinesAreErrors) {
  for (const char* bad : {"1 2 3\n", "1 2 3 4 x\n", "1 2 3 4 5 6\n", "0x1p+0 0 0 0 0 junk\n"}) {
    auto r = parseTimings(bad);
    ASSERT_FALSE(r) << bad;
    EXPECT_NE(r.message().find("line 1"), std::string::npos) << r.message();
  }
}

}  // namespace
}  // namespace lps
