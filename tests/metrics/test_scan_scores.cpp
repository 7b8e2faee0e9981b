// Per-scan scores and worst-first ranking.

#include <gtest/gtest.h>

#include "model/metrics/PanopticEvaluator.h"
#include "model/metrics/ScanScores.h"
#include "tests/metrics/MetricsTestSupport.h"

namespace lps {
namespace {

constexpr uint32_t kGrass = 1, kSky = 2, kPerson = 3;

ScanScore score(const test::LabelPair& s) {
  const PanopticEvaluator e(test::selfTestSchema());
  auto counts = e.countScan(s.gtLabels(), s.predLabels());
  EXPECT_TRUE(counts.isOk());
  return scoreScan(*counts, test::selfTestSchema());
}

TEST(ScanScores, AverageOverTheClassesThatOccurInTheScan) {
  test::LabelPair s;
  s.add(100, kGrass, 0, kGrass, 0);                                    // grass PQ 1
  s.add(100, kPerson, 5, kPerson, 1).add(60, kPerson, 5, kPerson, 2);  // merged persons
  const ScanScore r = score(s);
  const double person_pq = (100.0 / 160.0) * (1.0 / 1.5);
  EXPECT_DOUBLE_EQ(r.pq, (1.0 + person_pq) / 2);  // sky and dog do not occur
  EXPECT_DOUBLE_EQ(r.pq_things, person_pq);
  EXPECT_DOUBLE_EQ(r.pq_stuff, 1.0);
  EXPECT_DOUBLE_EQ(r.miou, 1.0);
  EXPECT_EQ(r.worst_class_name, "person");
  EXPECT_DOUBLE_EQ(r.worst_class_pq, person_pq);
}

TEST(ScanScores, RankWorstFirst) {
  test::LabelPair perfect, half, bad;
  perfect.add(100, kGrass, 0, kGrass, 0);
  // Grass IoU 100/140 and sky IoU 60/100: both matched, neither perfect.
  half.add(100, kGrass, 0, kGrass, 0).add(40, kGrass, 0, kSky, 0).add(60, kSky, 0, kSky, 0);
  bad.add(100, kSky, 0, kGrass, 0);
  const std::vector<ScanScore> scores = {score(perfect), score(bad), score(half)};
  EXPECT_EQ(scores[0].pq, 1.0);
  EXPECT_EQ(scores[1].pq, 0.0);
  EXPECT_DOUBLE_EQ(scores[2].pq, (100.0 / 140.0 + 60.0 / 100.0) / 2);
  EXPECT_EQ(rankWorstFirst(scores), (std::vector<std::size_t>{1, 2, 0}));
  EXPECT_EQ(scores[1].worst_class, 1);  // grass comes first among the zero-PQ classes
}

TEST(ScanScores, EmptyScanHasNothingWrong) {
  const ScanScore r = score(test::LabelPair{});
  EXPECT_EQ(r.pq, 1.0);
  EXPECT_EQ(r.worst_class, -1);
}

}  // namespace
}  // namespace lps
