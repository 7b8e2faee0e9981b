// PanopticEvaluator against eval_np.py's self-test and hand-worked cases.

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <type_traits>
#include <utility>

#include "model/metrics/PanopticEvaluator.h"
#include "tests/metrics/BruteForcePanoptic.h"
#include "tests/metrics/MetricsTestSupport.h"

namespace lps {
namespace {

using test::LabelPair;
using test::selfTestSchema;

constexpr uint32_t kIgnore = 0, kGrass = 1, kSky = 2, kPerson = 3, kDog = 4;

// The scan of eval_np.py's __main__ (REFERENCE.md section 8).
LabelPair selfTestScan() {
  LabelPair s;
  s.add(50, kIgnore, 0, kIgnore, 0);
  s.add(40, kGrass, 0, kGrass, 0).add(10, kSky, 0, kGrass, 0);
  s.add(40, kSky, 0, kSky, 0).add(10, kGrass, 0, kSky, 0);
  s.add(50, kPerson, 35, kDog, 22);
  s.add(150, kPerson, 8, kPerson, 33).add(50, kPerson, 8, kPerson, 42);
  s.add(100, kPerson, 95, kPerson, 11);
  return s;
}

PanopticScores evaluate(const LabelPair& scan, int min_points) {
  PanopticEvaluator e(selfTestSchema(), PanopticEvaluatorOptions().minPoints(min_points));
  const Status added = e.addScan(scan.gtLabels(), scan.predLabels());
  EXPECT_TRUE(added.isOk()) << (added.isOk() ? "" : added.message());
  return e.results();
}

// Whether `find(Key)` compiles on an expression of type Scores (a named object or a temporary).
template <typename Scores, typename Key, typename = void>
struct FindCompiles : std::false_type {};
template <typename Scores, typename Key>
struct FindCompiles<Scores, Key,
                    std::void_t<decltype(std::declval<Scores>().find(std::declval<Key>()))>>
    : std::true_type {};

// find() returns a pointer into the scores' classes: on a temporary it would dangle at the end of
// the statement (seven tests once read destroyed scores that way), so it must not compile.
static_assert(FindCompiles<const PanopticScores&, std::string>::value);
static_assert(FindCompiles<PanopticScores&, int>::value);
static_assert(!FindCompiles<PanopticScores, std::string>::value);
static_assert(!FindCompiles<PanopticScores, int>::value);
static_assert(!FindCompiles<const PanopticScores&&, const char*>::value);

TEST(PanopticEvaluator, FindOnNamedScoresPointsIntoTheirClasses) {
  const PanopticScores s = evaluate(selfTestScan(), 1);
  ASSERT_FALSE(s.classes.empty());
  for (const ClassScores& c : s.classes) {
    EXPECT_EQ(s.find(c.name), &c) << c.name;
    EXPECT_EQ(s.find(c.learning_id), &c) << c.name;
  }
  EXPECT_EQ(s.find("no such class"), nullptr);
  EXPECT_EQ(s.find(-1), nullptr);
}

TEST(PanopticEvaluator, ReproducesTheReferenceSelfTest) {
  const PanopticScores s = evaluate(selfTestScan(), 1);
  EXPECT_DOUBLE_EQ(s.pq, 0.47916666666666663);
  EXPECT_DOUBLE_EQ(s.sq, 0.5520833333333333);
  EXPECT_DOUBLE_EQ(s.rq, 0.6666666666666666);
  EXPECT_DOUBLE_EQ(s.miou, 0.5476190476190476);
  // Bit for bit, not only within 4 ulps.
  EXPECT_EQ(s.pq, 0.47916666666666663);
  EXPECT_EQ(s.sq, 0.5520833333333333);
  EXPECT_EQ(s.rq, 0.6666666666666666);
  EXPECT_EQ(s.miou, 0.5476190476190476);

  ASSERT_EQ(s.classes.size(), 4u);
  for (const char* name : {"grass", "sky"}) {
    const ClassScores* c = s.find(name);
    ASSERT_NE(c, nullptr) << name;
    EXPECT_DOUBLE_EQ(c->pq, 0.6666666666666666) << name;
    EXPECT_DOUBLE_EQ(c->sq, 0.6666666666666666) << name;
    EXPECT_DOUBLE_EQ(c->rq, 1.0) << name;
    EXPECT_DOUBLE_EQ(c->iou, 0.6666666666666666) << name;
  }
  const ClassScores* person = s.find("person");
  ASSERT_NE(person, nullptr);
  EXPECT_DOUBLE_EQ(person->pq, 0.5833333333333333);
  EXPECT_DOUBLE_EQ(person->sq, 0.875);
  EXPECT_DOUBLE_EQ(person->rq, 0.6666666666666666);
  EXPECT_DOUBLE_EQ(person->iou, 0.8571428571428571);
  // Pred 8 matches GT 33 (IoU 0.75), pred 95 matches GT 11; GT 42 is FN, pred 35 (on the dog) FP.
  EXPECT_EQ(person->tp, 2);
  EXPECT_EQ(person->fp, 1);
  EXPECT_EQ(person->fn, 1);
  const ClassScores* dog = s.find("dog");
  ASSERT_NE(dog, nullptr);
  EXPECT_EQ(dog->pq, 0.0);
  EXPECT_EQ(dog->sq, 0.0);
  EXPECT_EQ(dog->rq, 0.0);
  EXPECT_EQ(dog->iou, 0.0);
  EXPECT_EQ(dog->fn, 1);
}

TEST(PanopticEvaluator, ConfusionMatrixOverTheEvaluatedClasses) {
  const PanopticScores s = evaluate(selfTestScan(), 1);
  // Rows predicted, columns GT, classes grass, sky, person, dog.
  const std::vector<int64_t> expected = {40, 10, 0,   0,   //
                                         10, 40, 0,   0,   //
                                         0,  0,  300, 50,  //
                                         0,  0,  0,   0};
  EXPECT_EQ(s.confusion, expected);
}

TEST(PanopticEvaluator, ThingsAndStuffMeansFollowTheSchema) {
  const PanopticScores s = evaluate(selfTestScan(), 1);
  const double person_pq = s.find("person")->pq, dog_pq = s.find("dog")->pq;
  const double grass = s.find("grass")->pq, sky = s.find("sky")->pq;
  EXPECT_DOUBLE_EQ(s.pq_things, (person_pq + dog_pq) / 2);
  EXPECT_DOUBLE_EQ(s.pq_stuff, (grass + sky) / 2);
  EXPECT_DOUBLE_EQ(s.sq_things, (0.875 + 0.0) / 2);
  EXPECT_DOUBLE_EQ(s.rq_things, (2.0 / 3.0 + 0.0) / 2);
  EXPECT_DOUBLE_EQ(s.sq_stuff, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.rq_stuff, 1.0);
  // PQ-dagger: PQ of things, IoU of stuff.
  EXPECT_DOUBLE_EQ(s.pq_dagger,
                   (person_pq + dog_pq + s.find("grass")->iou + s.find("sky")->iou) / 4);
  EXPECT_TRUE(s.find("person")->thing);
  EXPECT_FALSE(s.find("grass")->thing);
}

TEST(PanopticEvaluator, PerfectPredictionScoresOneEverywhere) {
  LabelPair s;
  s.add(30, kIgnore, 0, kIgnore, 0)
      .add(200, kGrass, 0, kGrass, 0)
      .add(120, kSky, 0, kSky, 0)
      .add(60, kPerson, 1, kPerson, 1)
      .add(5, kPerson, 2, kPerson, 2)  // tiny, still a TP
      .add(70, kDog, 9, kDog, 9);
  const PanopticScores r = evaluate(s, 50);
  for (double v : {r.pq, r.sq, r.rq, r.miou, r.pq_dagger, r.pq_things, r.sq_things, r.rq_things,
                   r.pq_stuff, r.sq_stuff, r.rq_stuff}) {
    EXPECT_EQ(v, 1.0);
  }
  for (const ClassScores& c : r.classes) {
    EXPECT_EQ(c.pq, 1.0) << c.name;
    EXPECT_EQ(c.iou, 1.0) << c.name;
    EXPECT_EQ(c.fp + c.fn, 0) << c.name;
  }
  EXPECT_EQ(r.find("person")->tp, 2);
}

TEST(PanopticEvaluator, UnmatchedGtSegmentsBelowMinPointsAreNoFalseNegatives) {
  LabelPair s;
  s.add(100, kGrass, 0, kGrass, 0);
  s.add(49, kGrass, 0, kPerson, 1);  // missed person, 49 points: not counted
  s.add(50, kGrass, 0, kPerson, 2);  // missed person, 50 points: FN
  const PanopticScores r = evaluate(s, 50);
  const ClassScores* person = r.find("person");
  EXPECT_EQ(person->tp, 0);
  EXPECT_EQ(person->fn, 1);
  EXPECT_EQ(person->fp, 0);
  // Grass: GT 100, predicted 199 -> IoU 100/199 > 0.5, a TP.
  const ClassScores* grass = r.find("grass");
  EXPECT_EQ(grass->tp, 1);
  EXPECT_DOUBLE_EQ(grass->sq, 100.0 / 199.0);
  EXPECT_DOUBLE_EQ(grass->iou, 100.0 / 199.0);
}

TEST(PanopticEvaluator, UnmatchedPredictedSegmentsBelowMinPointsAreNoFalsePositives) {
  LabelPair s;
  s.add(300, kGrass, 0, kGrass, 0);
  s.add(49, kPerson, 7, kGrass, 0);  // hallucinated person, 49 points: not counted
  s.add(51, kPerson, 8, kGrass, 0);  // 51 points: FP
  const PanopticScores r = evaluate(s, 50);
  const ClassScores* person = r.find("person");
  EXPECT_EQ(person->fp, 1);
  EXPECT_EQ(person->fn, 0);
  EXPECT_EQ(person->pq, 0.0);
  const ClassScores* grass = r.find("grass");
  EXPECT_EQ(grass->tp, 1);
  EXPECT_DOUBLE_EQ(grass->sq, 300.0 / 400.0);
}

TEST(PanopticEvaluator, MinPointsAppliesToStuffAndIouOfExactlyHalfIsNoMatch) {
  LabelPair s;
  // Sky GT 200, predicted sky on 100 of them: IoU exactly 0.5 -> FN and FP, no TP.
  s.add(100, kSky, 0, kSky, 0).add(100, kGrass, 0, kSky, 0);
  // Grass predicted only on sky points above: a 100-point grass FP; a 40-point GT grass segment
  // predicted as sky is no FN (below 50) and adds 40 to the sky prediction.
  s.add(40, kSky, 0, kGrass, 0);
  const PanopticScores r = evaluate(s, 50);
  const ClassScores* sky = r.find("sky");
  // Sky prediction is now 140 points, 100 of them on the 200 GT: IoU 100/240 < 0.5.
  EXPECT_EQ(sky->tp, 0);
  EXPECT_EQ(sky->fn, 1);
  EXPECT_EQ(sky->fp, 1);
  const ClassScores* grass = r.find("grass");
  EXPECT_EQ(grass->tp, 0);
  EXPECT_EQ(grass->fp, 1);
  EXPECT_EQ(grass->fn, 0);

  LabelPair half;
  half.add(100, kSky, 0, kSky, 0).add(100, kGrass, 0, kSky, 0);
  const PanopticScores half_scores = evaluate(half, 50);
  const ClassScores* half_sky = half_scores.find("sky");
  EXPECT_EQ(half_sky->tp, 0);  // 100 / 200 = 0.5 is not > 0.5
  EXPECT_EQ(half_sky->fn, 1);
  LabelPair above;
  above.add(101, kSky, 0, kSky, 0).add(99, kGrass, 0, kSky, 0);
  const PanopticScores above_scores = evaluate(above, 50);
  EXPECT_EQ(above_scores.find("sky")->tp, 1);
}

TEST(PanopticEvaluator, GtIgnoredPointsAreRemovedBeforeSegmentsAreCounted) {
  LabelPair s;
  s.add(60, kPerson, 1, kPerson, 1);
  // The same predicted instance spills onto 60 unlabelled points: not part of its area.
  s.add(60, kPerson, 1, kIgnore, 0);
  // 10 person points predicted as the ignored class: semantic FN, and the GT segment grows.
  s.add(10, kIgnore, 0, kPerson, 1);
  const PanopticScores r = evaluate(s, 50);
  const ClassScores* person = r.find("person");
  EXPECT_EQ(person->tp, 1);
  EXPECT_EQ(person->fp, 0);
  EXPECT_DOUBLE_EQ(person->sq, 60.0 / 70.0);
  EXPECT_DOUBLE_EQ(person->iou, 60.0 / 70.0);  // no FP from the spill onto ignored points
  EXPECT_EQ(r.find("grass")->iou, 0.0);        // absent classes score 0, as the reference's
}

TEST(PanopticEvaluator, TwoInstancesMergedIntoOne) {
  LabelPair s;
  s.add(100, kPerson, 5, kPerson, 1).add(60, kPerson, 5, kPerson, 2);
  const PanopticScores r = evaluate(s, 50);
  const ClassScores* person = r.find("person");
  // IoU(1) = 100/160 matches; GT 2 (60 points) is left unmatched.
  EXPECT_EQ(person->tp, 1);
  EXPECT_EQ(person->fn, 1);
  EXPECT_EQ(person->fp, 0);
  EXPECT_DOUBLE_EQ(person->sq, 100.0 / 160.0);
  EXPECT_DOUBLE_EQ(person->rq, 1.0 / 1.5);
  EXPECT_DOUBLE_EQ(person->pq, (100.0 / 160.0) * (1.0 / 1.5));
  EXPECT_EQ(person->iou, 1.0);  // the semantics are perfect
}

TEST(PanopticEvaluator, OneInstanceSplitInTwo) {
  LabelPair s;
  s.add(70, kPerson, 1, kPerson, 4).add(50, kPerson, 2, kPerson, 4);
  const PanopticScores r = evaluate(s, 50);
  const ClassScores* person = r.find("person");
  EXPECT_EQ(person->tp, 1);  // 70/120
  EXPECT_EQ(person->fp, 1);  // the 50-point part
  EXPECT_EQ(person->fn, 0);
  EXPECT_DOUBLE_EQ(person->sq, 70.0 / 120.0);
  EXPECT_DOUBLE_EQ(person->rq, 1.0 / 1.5);

  LabelPair small_part;
  small_part.add(70, kPerson, 1, kPerson, 4).add(30, kPerson, 2, kPerson, 4);
  const PanopticScores small_scores = evaluate(small_part, 50);
  const ClassScores* p2 = small_scores.find("person");
  EXPECT_EQ(p2->fp, 0);  // 30 points < 50
  EXPECT_EQ(p2->rq, 1.0);
}

TEST(PanopticEvaluator, StuffSegmentsAreKeyedByInstanceIdToo) {
  // The reference keys segments by instance id for stuff as well: a stuff prediction with two
  // instance ids is two segments.
  LabelPair s;
  s.add(60, kGrass, 3, kGrass, 0).add(60, kGrass, 4, kGrass, 0);
  const PanopticScores r = evaluate(s, 50);
  const ClassScores* grass = r.find("grass");
  EXPECT_EQ(grass->tp, 0);
  EXPECT_EQ(grass->fp, 2);
  EXPECT_EQ(grass->fn, 1);
  EXPECT_EQ(grass->iou, 1.0);
}

TEST(PanopticEvaluator, UnknownRawIdsAreCountedAndEvaluatedAsClassZero) {
  LabelPair s;
  s.add(80, 999, 0, kPerson, 1);  // prediction id unknown -> class 0: a semantic FN
  s.add(20, kPerson, 1, kPerson, 1);
  s.add(30, kPerson, 1, 777, 0);  // GT id unknown -> ignored, like class 0
  PanopticEvaluator e(selfTestSchema());
  ASSERT_TRUE(e.addScan(s.gtLabels(), s.predLabels()).isOk());
  EXPECT_EQ(e.counts().unknown_pred_ids.at(999), 80);
  EXPECT_EQ(e.counts().unknown_gt_ids.at(777), 30);
  EXPECT_EQ(e.counts().evaluated_points, 100);
  const PanopticScores r = e.results();
  const ClassScores* person = r.find("person");
  EXPECT_DOUBLE_EQ(person->iou, 20.0 / 100.0);
  EXPECT_EQ(person->fn, 1);
}

TEST(PanopticEvaluator, RejectsLabelCountMismatch) {
  PanopticEvaluator e(selfTestSchema());
  const Status s = e.addScan(PanopticLabels(10), PanopticLabels(9));
  ASSERT_FALSE(s.isOk());
  EXPECT_NE(s.message().find("9 labels"), std::string::npos);
  EXPECT_EQ(e.counts().scans, 0);
}

TEST(PanopticEvaluator, AccumulatesOverScansBeforeComputingRatios) {
  // Scan 1: a person TP with IoU 1; scan 2: a missed person. Accumulated RQ = 1 / 1.5 (not the
  // mean of per-scan RQs, 0.5).
  LabelPair a, b;
  a.add(60, kPerson, 1, kPerson, 1);
  b.add(60, kGrass, 0, kPerson, 1);
  PanopticEvaluator e(selfTestSchema());
  ASSERT_TRUE(e.addScan(a.gtLabels(), a.predLabels()).isOk());
  ASSERT_TRUE(e.addScan(b.gtLabels(), b.predLabels()).isOk());
  const PanopticScores r = e.results();
  const ClassScores* person = r.find("person");
  EXPECT_DOUBLE_EQ(person->rq, 1.0 / 1.5);
  EXPECT_EQ(person->sq, 1.0);
  EXPECT_EQ(e.results().scans, 2);
}

// Random scans with overlapping instances of every class.
LabelPair randomScan(std::mt19937& rng) {
  LabelPair s;
  std::uniform_int_distribution<int> run_length(1, 120), sem(0, 4), inst(0, 3), flip(0, 9);
  for (int runs = 0; runs < 60; ++runs) {
    const uint32_t gs = sem(rng), gi = inst(rng);
    uint32_t ps = gs, pi = gi;
    if (flip(rng) < 3) ps = sem(rng);
    if (flip(rng) < 3) pi = inst(rng);
    s.add(run_length(rng), ps, pi, gs, gi);
  }
  return s;
}

TEST(PanopticEvaluator, MergedAccumulatorsGiveIdenticalFigures) {
  std::mt19937 rng(7);
  std::vector<LabelPair> scans;
  for (int i = 0; i < 12; ++i) scans.push_back(randomScan(rng));
  PanopticEvaluator all(selfTestSchema()), first(selfTestSchema()), second(selfTestSchema());
  for (std::size_t i = 0; i < scans.size(); ++i) {
    ASSERT_TRUE(all.addScan(scans[i].gtLabels(), scans[i].predLabels()).isOk());
    // Interleaved, each scan at its position in the whole evaluation.
    PanopticEvaluator& part = i % 3 == 0 ? first : second;
    ASSERT_TRUE(part.addScan(scans[i].gtLabels(), scans[i].predLabels(), i).isOk());
  }
  ASSERT_TRUE(second.merge(first).isOk());
  const PanopticScores a = all.results(), b = second.results();
  EXPECT_EQ(a.pq, b.pq);
  EXPECT_EQ(a.sq, b.sq);
  EXPECT_EQ(a.rq, b.rq);
  EXPECT_EQ(a.miou, b.miou);
  EXPECT_EQ(a.pq_dagger, b.pq_dagger);
  EXPECT_EQ(a.scans, b.scans);
  for (std::size_t c = 0; c < a.classes.size(); ++c) {
    EXPECT_EQ(a.classes[c].sq, b.classes[c].sq);
    EXPECT_EQ(a.classes[c].tp, b.classes[c].tp);
    EXPECT_EQ(a.classes[c].fp, b.classes[c].fp);
    EXPECT_EQ(a.classes[c].fn, b.classes[c].fn);
  }
  EXPECT_EQ(all.counts().confusion, second.counts().confusion);
  EXPECT_GT(a.pq, 0.0);
  EXPECT_LT(a.pq, 1.0);
}

TEST(PanopticEvaluator, MergeRejectsOtherClassCountsAndAppendsClashingScanPositions) {
  PanopticEvaluator e(selfTestSchema());
  EXPECT_FALSE(e.merge(PanopticCounts(20)).isOk());
  const LabelPair scan = selfTestScan();
  PanopticEvaluator a(selfTestSchema()), b(selfTestSchema());
  ASSERT_TRUE(a.addScan(scan.gtLabels(), scan.predLabels(), 4).isOk());
  ASSERT_TRUE(b.addScan(scan.gtLabels(), scan.predLabels(), 4).isOk());
  ASSERT_TRUE(b.addScan(scan.gtLabels(), scan.predLabels(), 9).isOk());
  ASSERT_TRUE(a.merge(b).isOk());
  // b's scans follow a's: positions 4, 5, 6.
  std::vector<int64_t> positions;
  for (const auto& entry : a.counts().scan_iou_sums) positions.push_back(entry.first);
  EXPECT_EQ(positions, (std::vector<int64_t>{4, 5, 6}));
  EXPECT_EQ(a.counts().scans, 3);
  const PanopticScores merged = a.results();
  EXPECT_EQ(merged.find("person")->tp, 6);
  // countScan results merged one by one line up in call order.
  PanopticCounts sequential(5);
  for (int i = 0; i < 3; ++i) {
    auto one = a.countScan(scan.gtLabels(), scan.predLabels());
    ASSERT_TRUE(one.isOk());
    ASSERT_TRUE(sequential.merge(*one).isOk());
  }
  EXPECT_EQ(sequential.scan_iou_sums.rbegin()->first, 2);
  EXPECT_EQ(panopticScores(sequential, selfTestSchema()).pq, a.results().pq);
}

TEST(PanopticEvaluator, SumsTpIousInTheScriptsOrder) {
  // The script adds each scan's IoU sum to a running total, scan after scan. Three scans whose
  // person TP IoU sums are 1e16-ish, 1 and 1 show the order: ((a + 1) + 1) loses both ones,
  // where a correctly rounded total would keep them.
  PanopticCounts scan(5);
  scan.tp[3] = 1;
  PanopticCounts big = scan, one = scan;
  big.scan_iou_sums[0] = {0, 0, 0, 1e16, 0};
  one.scan_iou_sums[0] = {0, 0, 0, 1.0, 0};
  PanopticEvaluator e(selfTestSchema());
  ASSERT_TRUE(e.addScanCounts(one, 2).isOk());
  ASSERT_TRUE(e.addScanCounts(big, 0).isOk());
  ASSERT_TRUE(e.addScanCounts(one, 1).isOk());
  EXPECT_EQ(e.counts().tpIouSum(3), (1e16 + 1.0) + 1.0);
  EXPECT_EQ(e.counts().tpIouSum(3), 1e16);
}

}  // namespace
}  // namespace lps

namespace lps {
namespace {

TEST(PanopticEvaluator, AgreesWithANaiveImplementationOnRandomScans) {
  std::mt19937 rng(11);
  const LabelSchema schema = selfTestSchema();
  std::vector<PanopticLabels> gts, preds;
  PanopticEvaluator e(schema, PanopticEvaluatorOptions().minPoints(20));
  for (int i = 0; i < 20; ++i) {
    const LabelPair scan = randomScan(rng);
    gts.push_back(scan.gtLabels());
    preds.push_back(scan.predLabels());
    ASSERT_TRUE(e.addScan(gts.back(), preds.back()).isOk());
  }
  const auto expected = test::bruteForcePanoptic(schema, gts, preds, 20);
  const PanopticScores r = e.results();
  int64_t total_tp = 0, total_fp = 0;
  for (const ClassScores& c : r.classes) {
    const test::BruteForceClass& b = expected[c.learning_id];
    EXPECT_EQ(c.tp, b.tp) << c.name;
    EXPECT_EQ(c.fp, b.fp) << c.name;
    EXPECT_EQ(c.fn, b.fn) << c.name;
    EXPECT_NEAR(c.pq, test::bruteForcePq(b), 1e-12) << c.name;
    EXPECT_NEAR(c.iou, test::bruteForceIou(b), 1e-15) << c.name;
    total_tp += c.tp;
    total_fp += c.fp;
  }
  // The random scans exercise matches and misses alike.
  EXPECT_GT(total_tp, 20);
  EXPECT_GT(total_fp, 5);
}

}  // namespace
}  // namespace lps
