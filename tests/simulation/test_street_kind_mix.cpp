// The street-kind mix: kinds by quantile, and a dataset's kinds in the mix's proportions.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "model/simulation/StreetKindMix.h"

namespace lps {
namespace {

std::map<StreetKind, int> countKinds(const std::vector<StreetKind>& kinds) {
  std::map<StreetKind, int> n;
  for (StreetKind k : kinds) ++n[k];
  return n;
}

TEST(StreetKindMix, QuantilesFollowTheShares) {
  EXPECT_EQ(streetKindAtQuantile(0.0), StreetKind::kResidential);
  EXPECT_EQ(streetKindAtQuantile(0.669), StreetKind::kResidential);
  EXPECT_EQ(streetKindAtQuantile(0.671), StreetKind::kAvenue);
  EXPECT_EQ(streetKindAtQuantile(0.769), StreetKind::kAvenue);
  EXPECT_EQ(streetKindAtQuantile(0.771), StreetKind::kCountryRoad);
  EXPECT_EQ(streetKindAtQuantile(0.999), StreetKind::kCountryRoad);
  EXPECT_NEAR(streetKindShare(StreetKind::kResidential) + streetKindShare(StreetKind::kAvenue) +
                  streetKindShare(StreetKind::kCountryRoad),
              1.0, 1e-12);
}

TEST(StreetKindMix, TenSequencesHoldEachKindFloorOrCeilOfItsShare) {
  for (uint64_t seed = 1; seed <= 200; ++seed) {
    const auto kinds = stratifiedStreetKinds(10, seed);
    ASSERT_EQ(kinds.size(), 10u);
    const auto n = countKinds(kinds);
    for (StreetKind k : {StreetKind::kResidential, StreetKind::kAvenue, StreetKind::kCountryRoad}) {
      const double expected = 10.0 * streetKindShare(k);
      const int got = n.count(k) ? n.at(k) : 0;
      EXPECT_GE(got, static_cast<int>(std::floor(expected))) << "seed " << seed;
      EXPECT_LE(got, static_cast<int>(std::ceil(expected))) << "seed " << seed;
    }
  }
}

TEST(StreetKindMix, SameSeedSameOrderAndTheOrderIsShuffled) {
  EXPECT_EQ(stratifiedStreetKinds(10, 7), stratifiedStreetKinds(10, 7));
  // Systematic sampling alone would put every residential street first; the shuffle moves the
  // others to the front for some seeds.
  int first_not_residential = 0;
  for (uint64_t seed = 1; seed <= 100; ++seed) {
    if (stratifiedStreetKinds(10, seed).front() != StreetKind::kResidential)
      ++first_not_residential;
  }
  EXPECT_GT(first_not_residential, 15);
  EXPECT_LT(first_not_residential, 50);
}

TEST(StreetKindMix, OneSequenceIsAPlainDrawFromTheMix) {
  std::map<StreetKind, int> n;
  const int draws = 4000;
  for (uint64_t seed = 0; seed < draws; ++seed) ++n[stratifiedStreetKinds(1, seed).front()];
  for (StreetKind k : {StreetKind::kResidential, StreetKind::kAvenue, StreetKind::kCountryRoad}) {
    // Binomial standard deviation at 4000 draws is under 0.75 percentage points.
    EXPECT_NEAR(n[k] / static_cast<double>(draws), streetKindShare(k), 0.03);
  }
}

}  // namespace
}  // namespace lps
