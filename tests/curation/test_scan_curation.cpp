// Thresholds unlabel exactly the expected points; the candidate table reader and the
// confidence file report bad input.

#include <gtest/gtest.h>

#include "model/curation/CandidateTable.h"
#include "model/curation/CurationSession.h"
#include "model/curation/PointConfidenceFile.h"
#include "tests/curation/ExpectedCuration.h"

namespace lps {
namespace {

TEST(ScanCuration, ThresholdsUnlabelExactlyTheExpectedPoints) {
  test::TempDir dir;
  test::writeHandMadeSet(dir.path());
  auto set = PseudoLabelSet::open(dir.path());
  ASSERT_TRUE(set) << set.message();
  ASSERT_EQ(set->scans().size(), 3u);
  EXPECT_TRUE(set->keepsNetworkOutput());
  EXPECT_EQ(set->generationThresholds().p_limit, 50u);
  CurationSession session(std::move(set.value()));
  const std::vector<CurationThresholds> grid = {
      CurationThresholds().pLimit(50),
      CurationThresholds().pLimit(0),
      CurationThresholds().pLimit(20).softmaxThreshold(0.35),
      CurationThresholds().pLimit(45).softmaxThreshold(0.4).minScore(0.75),
      CurationThresholds().pLimit(10).softmaxThreshold(0.9).minScore(0.5),
      CurationThresholds().pLimit(1000)};
  for (const CurationThresholds& t : grid) {
    session.setThresholds(t);
    for (int scan = 0; scan < 3; ++scan) {
      auto preview = session.preview(static_cast<std::size_t>(scan));
      ASSERT_TRUE(preview) << preview.message();
      const PanopticLabels expected = test::expectedCuratedLabels(scan, t);
      ASSERT_EQ(preview->labels.size(), expected.size());
      for (std::size_t i = 0; i < expected.size(); ++i) {
        ASSERT_EQ(preview->labels.raw(i), expected.raw(i))
            << "scan " << scan << " point " << i << " p_limit " << t.p_limit << " softmax "
            << t.softmax_threshold << " score " << t.min_score;
      }
      int64_t labelled = 0;
      for (uint32_t v : expected.values()) labelled += v != 0;
      EXPECT_EQ(preview->points_labelled, labelled);
    }
  }
}

TEST(ScanCuration, InstanceFiguresAndOutcomesFollowTheRule) {
  const PanopticLabels network = test::handMadeNetworkLabels(0);
  const std::vector<float> conf = test::handMadeConfidence(0);
  std::vector<PseudoCandidate> candidates;
  for (const auto& inst : test::handMadeInstances(0)) {
    PseudoCandidate c;
    c.instance_id = inst.id;
    c.raw_class = inst.raw_class;
    c.class_name = inst.name;
    c.score = inst.score;
    candidates.push_back(c);
  }
  const std::map<uint32_t, InstanceDecision> decisions = {{2, InstanceDecision::kAccept},
                                                          {3, InstanceDecision::kReject}};
  const CurationThresholds t = CurationThresholds().pLimit(50).softmaxThreshold(0.5);
  const CuratedScan out = curateScan({&network, &conf, &candidates, &decisions}, t);
  ASSERT_EQ(out.instances.size(), 3u);
  // Points at or above 0.5 in each instance's range, counted by hand from the pattern.
  for (std::size_t k = 0; k < 3; ++k) {
    const auto inst = test::handMadeInstances(0)[k];
    int64_t survivors = 0;
    double sum = 0;
    for (std::size_t i = inst.first; i < inst.first + inst.count; ++i) {
      if (conf[i] >= 0.5f) {
        ++survivors;
        sum += conf[i];
      }
    }
    EXPECT_EQ(out.instances[k].points, survivors);
    EXPECT_NEAR(out.instances[k].mean_confidence, sum / survivors, 1e-12);
  }
  EXPECT_EQ(out.instances[0].outcome, InstanceOutcome::kBelowPLimit);  // about half of 80 survive
  EXPECT_EQ(out.instances[1].outcome, InstanceOutcome::kAccepted);
  EXPECT_EQ(out.instances[2].outcome, InstanceOutcome::kRejected);
  EXPECT_EQ(out.labels, test::expectedCuratedLabels(0, t, decisions));
  int64_t below = 0;
  for (std::size_t i = 0; i < 270; ++i) below += conf[i] < 0.5f;
  EXPECT_EQ(out.points_below_softmax, below);
}

TEST(PseudoLabelSet, WithoutNetworkOutputStartsFromTheWrittenLabels) {
  test::TempDir dir;
  test::writeHandMadeSet(dir.path(), false);
  auto set = PseudoLabelSet::open(dir.path());
  ASSERT_TRUE(set) << set.message();
  EXPECT_FALSE(set->keepsNetworkOutput());
  CurationSession session(std::move(set.value()));
  // Loosening P_limit cannot bring the person back: the written labels lost it.
  session.setThresholds(CurationThresholds().pLimit(0));
  auto preview = session.preview(1);
  ASSERT_TRUE(preview) << preview.message();
  for (std::size_t i = 80; i < 110; ++i) EXPECT_EQ(preview->labels.raw(i), 0u);
  EXPECT_EQ(preview->labels.raw(0), PanopticLabels::compose(10, 1));
  // No confidence: the softmax threshold has nothing to act on.
  session.setThresholds(CurationThresholds().pLimit(0).softmaxThreshold(0.99));
  EXPECT_EQ(session.preview(1)->points_below_softmax, 0);
}

TEST(CandidateTable, ReportsMissingColumnsAndBadNumbersWithTheLine) {
  auto missing = parseCandidateTable("scan,instance_id,class\n000000,1,car\n", "t.csv");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.message().find("raw_class"), std::string::npos) << missing.message();
  const std::string header = "scan,instance_id,class,raw_class,learning_class,score,points\n";
  auto bad =
      parseCandidateTable(header + "000000,1,car,10,1,0.5,12\n000000,2,car,10,1,x,3\n", "t.csv");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("t.csv:3"), std::string::npos) << bad.message();
  auto short_row = parseCandidateTable(header + "000000,1,car\n", "t.csv");
  EXPECT_FALSE(short_row);
  auto zero_id = parseCandidateTable(header + "000000,0,car,10,1,0.5,12\n", "t.csv");
  EXPECT_FALSE(zero_id);
  auto good = parseCandidateTable(header + "000001,7,person,30,6,0.25,12\n", "t.csv");
  ASSERT_TRUE(good) << good.message();
  ASSERT_EQ(good->size(), 1u);
  EXPECT_EQ((*good)[0].frame, "000001");
  EXPECT_EQ((*good)[0].instance_id, 7u);
  EXPECT_EQ((*good)[0].raw_class, 30u);
  EXPECT_EQ((*good)[0].score, 0.25);
  EXPECT_EQ((*good)[0].points, 12);
}

TEST(PointConfidenceFile, RoundTripsAndRejectsBadFiles) {
  test::TempDir dir;
  const std::vector<float> values = {0.f, 0.25f, 1.f};
  ASSERT_TRUE(writePointConfidenceFile(dir.file("a.conf"), values));
  auto back = readPointConfidenceFile(dir.file("a.conf"), 3);
  ASSERT_TRUE(back) << back.message();
  EXPECT_EQ(*back, values);
  EXPECT_FALSE(readPointConfidenceFile(dir.file("a.conf"), 4));
  test::writeRawFile(dir.file("b.conf"), "abcde", 5);
  EXPECT_FALSE(readPointConfidenceFile(dir.file("b.conf")));
  const float out_of_range[] = {0.5f, 2.f};
  test::writeRawFile(dir.file("c.conf"), out_of_range, sizeof(out_of_range));
  auto c = readPointConfidenceFile(dir.file("c.conf"));
  ASSERT_FALSE(c);
  EXPECT_NE(c.message().find("point 1"), std::string::npos) << c.message();
}

}  // namespace
}  // namespace lps
