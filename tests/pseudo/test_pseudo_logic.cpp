// The pseudo-label framework's logic without a network: hashing, grid and params files, the
// search's choice on a hand-worked case, and the regularisation on a hand-made scan.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "inference/pseudo/ControlGrid.h"
#include "inference/pseudo/GridSearch.h"
#include "inference/pseudo/PseudoLabelRegularisation.h"
#include "inference/pseudo/Sha256.h"
#include "model/io/ResourcePaths.h"
#include "model/metrics/PanopticEvaluator.h"
#include "tests/support/RunCommand.h"
#include "tests/support/TestData.h"

namespace lps::inference {
namespace {

LabelSchema schema() { return *LabelSchema::load(defaultSchemaPath()); }

TEST(Sha256, MatchesTheFipsTestVectors) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, FileHashEqualsSha256sumAndFailsOnAMissingFile) {
  test::TempDir dir;
  const std::string path = dir.file("bytes.bin");
  std::string bytes;
  for (int i = 0; i < 200000; ++i) bytes.push_back(static_cast<char>((i * 7919) & 0xFF));
  std::ofstream(path, std::ios::binary) << bytes;
  auto hash = sha256OfFile(path);
  ASSERT_TRUE(hash) << hash.message();
  const test::CommandResult r = test::runCommand("sha256sum " + path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(*hash, r.out.substr(0, 64));
  EXPECT_FALSE(sha256OfFile(dir.file("missing.h5")));
}

TEST(ControlGrid, DefaultGridSearchesThePaperParametersAndExpandsEveryCombination) {
  const ControlGrid grid = defaultControlGrid();
  for (const char* name : {"confidence_threshold", "overlap_threshold", "min_stuff_area",
                           "softmax_threshold", "rcnn_score_threshold", "rpn_proposals"}) {
    ASSERT_NE(grid.axis(name), nullptr) << name;
    EXPECT_GT(grid.axis(name)->size(), 1u) << name;
  }
  const auto points = grid.points();
  std::size_t expected = 1;
  for (const auto& axis : grid.axes) expected *= axis.second.size();
  ASSERT_EQ(points.size(), expected);
  EXPECT_EQ(grid.size(), expected);
  // All distinct, and the first axis (an instance-head parameter) varies slowest.
  std::set<std::string> seen;
  for (const auto& p : points) seen.insert(controlParametersYaml(p));
  EXPECT_EQ(seen.size(), points.size());
  EXPECT_EQ(grid.axes.front().first, "rpn_proposals");
  EXPECT_EQ(points.front().rpn_proposals, 500);
  EXPECT_EQ(points[expected / 2 - 1].rpn_proposals, 500);
  EXPECT_EQ(points[expected / 2].rpn_proposals, 1000);
}

TEST(ControlGrid, YamlListsAndScalarsOverrideTheDefaultsAndBadFilesAreRejected) {
  auto grid = parseControlGrid(
      "confidence_threshold: [0.4, 0.8]\nsoftmax_threshold: 0.6\nrpn_proposals: [100]\n", "g");
  ASSERT_TRUE(grid) << grid.message();
  EXPECT_EQ(*grid->axis("confidence_threshold"), (std::vector<double>{0.4, 0.8}));
  EXPECT_EQ(*grid->axis("softmax_threshold"), (std::vector<double>{0.6}));
  EXPECT_EQ(*grid->axis("rpn_proposals"), (std::vector<double>{100}));
  EXPECT_EQ(*grid->axis("min_stuff_area"), *defaultControlGrid().axis("min_stuff_area"));
  EXPECT_EQ(grid->size(), defaultControlGrid().size() / (3 * 4 * 2) * 2);

  for (const char* bad :
       {"nms: [0.5]\n", "rpn_proposals: [10.5]\n", "softmax_threshold: 1.5\n",
        "overlap_threshold: []\n", "confidence_threshold: abc\n", "- 1\n- 2\n", "a: [1\n"}) {
    auto r = parseControlGrid(bad, "grid.yaml");
    EXPECT_FALSE(r) << bad;
    if (!r) {
      EXPECT_NE(r.message().find("grid.yaml"), std::string::npos) << r.message();
    }
  }
}

TEST(ControlParametersFile, RoundTripsEveryFieldExactly) {
  test::TempDir dir;
  ControlParameters c;
  c.setConfidenceThreshold(0.65).setOverlapThreshold(0.35).setMinStuffArea(77);
  c.setSoftmaxThreshold(0.1).setRcnnNmsIou(0.45).setRcnnScoreThreshold(0.3);
  c.setRpnProposals(321).setRpnNmsIou(0.6).setMaxDetections(42);
  c.mask_threshold = 0.4;
  const std::string path = dir.file("best.yaml");
  ASSERT_TRUE(writeControlParameters(path, c));
  auto back = loadControlParameters(path);
  ASSERT_TRUE(back) << back.message();
  EXPECT_EQ(back->confidence_threshold, 0.65);
  EXPECT_EQ(back->overlap_threshold, 0.35);
  EXPECT_EQ(back->min_stuff_area, 77);
  EXPECT_EQ(back->softmax_threshold, 0.1);
  EXPECT_EQ(back->rcnn_nms_iou, 0.45);
  EXPECT_EQ(back->rcnn_score_threshold, 0.3);
  EXPECT_EQ(back->rpn_proposals, 321);
  EXPECT_EQ(back->rpn_nms_iou, 0.6);
  EXPECT_EQ(back->max_detections, 42);
  EXPECT_EQ(back->mask_threshold, 0.4);
  // Missing keys keep the defaults; lists are not one value.
  auto partial = parseControlParameters("softmax_threshold: 0.7\n", "p");
  ASSERT_TRUE(partial);
  EXPECT_EQ(partial->softmax_threshold, 0.7);
  EXPECT_EQ(partial->confidence_threshold, ControlParameters().confidence_threshold);
  EXPECT_FALSE(parseControlParameters("softmax_threshold: [0.7]\n", "p"));
  EXPECT_FALSE(loadControlParameters(dir.file("missing.yaml")));
}

TEST(GridSearch, ObjectiveIsTpMinusFpOverTp) {
  EXPECT_DOUBLE_EQ(pseudoLabelObjective(4, 1), 0.75);
  EXPECT_DOUBLE_EQ(pseudoLabelObjective(2, 5), -1.5);
  EXPECT_EQ(pseudoLabelObjective(0, 0), -std::numeric_limits<double>::infinity());
}

// Ground truth of 500 points: car 1 (0-99), car 2 (100-199), road (200-499). The prediction a
// setting gives depends on its confidence threshold, as a real generator's would:
//   0.3: both cars, a spurious 60-point car on road points: TP 3, FP 1, PQ (0.8 + 0.8) / 19
//   0.5: car 2 becomes road:           TP 2, FP 0, FN 1,  PQ (2/3 + 0.75) / 19
//   0.7: no cars, road alone:          TP 1, FP 0, FN 2,  PQ 1 / 19
//   0.9: nothing:                      TP 0, FN 3,        PQ 0
constexpr uint32_t kCar = 10, kRoad = 40;

PanopticLabels groundTruth() {
  PanopticLabels gt(500);
  for (int i = 0; i < 500; ++i) {
    gt.set(i, i < 100   ? PanopticLabels::compose(kCar, 1)
              : i < 200 ? PanopticLabels::compose(kCar, 2)
                        : kRoad);
  }
  return gt;
}

PanopticLabels constructedPrediction(double confidence_threshold) {
  PanopticLabels pred(500);
  for (int i = 0; i < 500; ++i) {
    uint32_t v = 0;
    if (confidence_threshold < 0.4) {
      v = i < 100   ? PanopticLabels::compose(kCar, 7)
          : i < 200 ? PanopticLabels::compose(kCar, 8)
          : i < 260 ? PanopticLabels::compose(kCar, 9)
                    : kRoad;
    } else if (confidence_threshold < 0.6) {
      v = i < 100 ? PanopticLabels::compose(kCar, 7) : kRoad;
    } else if (confidence_threshold < 0.8) {
      v = i < 200 ? 0u : kRoad;
    }
    pred.set(i, v);
  }
  return pred;
}

std::vector<ControlParameters> thresholdGrid() {
  std::vector<ControlParameters> points;
  for (double c : {0.3, 0.5, 0.7, 0.9})
    points.push_back(ControlParameters().setConfidenceThreshold(c));
  return points;
}

Result<std::vector<GridPointScore>> searchConstructed(double cutoff) {
  const LabelSchema s = schema();
  const PanopticEvaluator evaluator(s);
  const PanopticLabels gt = groundTruth();
  return searchGrid(
      thresholdGrid(),
      [&](const ControlParameters& c) {
        return evaluator.countScan(gt, constructedPrediction(c.confidence_threshold));
      },
      s, cutoff);
}

TEST(GridSearch, CountsOfTheConstructedCaseMatchTheHandWorkedFigures) {
  auto scores = searchConstructed(0.0);
  ASSERT_TRUE(scores) << scores.message();
  ASSERT_EQ(scores->size(), 4u);
  const int64_t tp[] = {3, 2, 1, 0}, fp[] = {1, 0, 0, 0}, fn[] = {0, 1, 2, 3};
  const double pq[] = {1.6 / 19, (2.0 / 3 + 0.75) / 19, 1.0 / 19, 0.0};
  const double objective[] = {2.0 / 3, 1.0, 1.0, -std::numeric_limits<double>::infinity()};
  for (int i = 0; i < 4; ++i) {
    const GridPointScore& g = (*scores)[i];
    EXPECT_EQ(g.tp, tp[i]) << i;
    EXPECT_EQ(g.fp, fp[i]) << i;
    EXPECT_EQ(g.fn, fn[i]) << i;
    EXPECT_NEAR(g.pq, pq[i], 1e-12) << i;
    EXPECT_EQ(g.objective, objective[i]) << i;
  }
}

TEST(GridSearch, FindsTheKnownBestAndRespectsThePqCutoff) {
  // No cutoff: 0.5 and 0.7 tie at objective 1; 0.5 has the higher PQ.
  auto all = searchConstructed(0.0);
  ASSERT_TRUE(all);
  EXPECT_EQ(bestGridPoint(*all), 1);
  // Cutoff between PQ(0.7) and PQ(0.5): still 0.5.
  auto mid = searchConstructed(0.06);
  ASSERT_TRUE(mid);
  EXPECT_FALSE((*mid)[2].meets_cutoff);
  EXPECT_EQ(bestGridPoint(*mid), 1);
  // Cutoff above PQ(0.5): only 0.3 qualifies although its objective is lower.
  auto high = searchConstructed(0.08);
  ASSERT_TRUE(high);
  EXPECT_FALSE((*high)[1].meets_cutoff);
  EXPECT_TRUE((*high)[0].meets_cutoff);
  EXPECT_EQ(bestGridPoint(*high), 0);
  // Cutoff above every PQ: nothing.
  auto none = searchConstructed(0.09);
  ASSERT_TRUE(none);
  EXPECT_EQ(bestGridPoint(*none), -1);
}

TEST(GridSearch, ACountingFailureStopsTheSearchWithItsMessage) {
  const LabelSchema s = schema();
  auto r = searchGrid(
      thresholdGrid(),
      [](const ControlParameters&) -> Result<PanopticCounts> { return badInput("scan 7: bad"); }, s,
      0.0);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.message(), "scan 7: bad");
}

// 11 points: car 1 on 0-3, car 2 on 4-5, car 3 on 6-7, road on 8-9, point 10 unlabelled.
struct HandCase {
  Scan scan;
  PanopticLabels labels{11};
  std::vector<float> confidence{0.9f, 0.9f, 0.4f, 0.9f, 0.45f, 0.45f, 0.9f, 0.9f, 0.3f, 0.8f, 0.1f};
  std::vector<PredictedInstance> instances;
  std::vector<int32_t> pixels{12, 25, 99, 17, 40, 41, 50, 51, 60, 61, -1};
  HandCase() {
    for (int i = 0; i < 11; ++i) scan.points.push_back({float(i), float(-i), 0.5f * i, 0.f});
    scan.points[0] = {1, 2, 3, 0};
    scan.points[1] = {-1, 5, 0, 0};
    scan.points[2] = {100, 100, 100, 0};
    scan.points[3] = {2, -2, 1, 0};
    for (int i = 0; i < 8; ++i) labels.set(i, kCar, i < 4 ? 1 : i < 6 ? 2 : 3);
    labels.set(8, kRoad, 0);
    labels.set(9, kRoad, 0);
    for (uint32_t id = 1; id <= 3; ++id) {
      PredictedInstance p;
      p.id = id;
      p.raw_class = kCar;
      p.learning_class = 1;
      p.score = 1.f - 0.1f * id;
      instances.push_back(p);
    }
  }
  RegularisationInput input() const {
    RegularisationInput in;
    in.scan = &scan;
    in.labels = &labels;
    in.confidence = &confidence;
    in.instances = &instances;
    in.pixel_of_point = &pixels;
    in.image_width = 10;
    return in;
  }
};

TEST(PseudoLabelRegularisation, SoftmaxThresholdThenPLimitUnlabelExactlyWhatTheyShould) {
  const HandCase hand;
  const RegularisedLabels r = regularisePseudoLabels(hand.input(), 0.5, 3);
  const uint32_t car1 = PanopticLabels::compose(kCar, 1);
  const std::vector<uint32_t> expected = {car1, car1, 0, car1, 0, 0, 0, 0, 0, kRoad, 0};
  EXPECT_EQ(r.labels.values(), expected);
  EXPECT_EQ(r.counts.points, 11);
  EXPECT_EQ(r.counts.points_labelled, 4);
  EXPECT_EQ(r.counts.points_unlabelled_by_network, 1);
  EXPECT_EQ(r.counts.points_below_softmax, 4);       // points 2, 4, 5, 8
  EXPECT_EQ(r.counts.points_in_small_instances, 2);  // car 3
  EXPECT_EQ(r.counts.instances_kept, 1);
  EXPECT_EQ(r.counts.instances_below_p_limit, 1);
  EXPECT_EQ(r.counts.instances_below_softmax, 1);

  ASSERT_EQ(r.candidates.size(), 3u);
  const PseudoLabelCandidate& c1 = r.candidates[0];
  EXPECT_EQ(c1.status, CandidateStatus::kKept);
  EXPECT_EQ(c1.points, 3u);
  EXPECT_NEAR(c1.mean_confidence, 0.9, 1e-6);
  EXPECT_EQ(c1.box_2d, (std::array<int, 4>{1, 2, 2, 7}));  // pixels 12, 25, 17 (not 99)
  EXPECT_EQ(c1.box_min, (std::array<float, 3>{-1, -2, 0}));
  EXPECT_EQ(c1.box_max, (std::array<float, 3>{2, 5, 3}));
  EXPECT_EQ(r.candidates[1].status, CandidateStatus::kBelowSoftmax);
  EXPECT_EQ(r.candidates[1].points, 0u);
  EXPECT_EQ(r.candidates[2].status, CandidateStatus::kBelowPLimit);
  EXPECT_EQ(r.candidates[2].points, 2u);
  EXPECT_EQ(r.candidates[2].box_2d, (std::array<int, 4>{5, 0, 5, 1}));
  EXPECT_FLOAT_EQ(r.candidates[2].score, 0.7f);
}

TEST(PseudoLabelRegularisation, NaiveSettingsKeepThePredictionAsIs) {
  const HandCase hand;
  const RegularisedLabels r = regularisePseudoLabels(hand.input(), 0.0, 0);
  EXPECT_EQ(r.labels, hand.labels);
  EXPECT_EQ(r.counts.points_labelled, 10);
  EXPECT_EQ(r.counts.instances_kept, 3);
  EXPECT_EQ(r.counts.points_below_softmax + r.counts.points_in_small_instances, 0);
  // P_limit alone: car 2 (2 points) and car 3 (2 points) go, car 1 (4 points) stays.
  const RegularisedLabels p = regularisePseudoLabels(hand.input(), 0.0, 4);
  EXPECT_EQ(p.counts.instances_kept, 1);
  EXPECT_EQ(p.counts.instances_below_p_limit, 2);
  EXPECT_EQ(p.counts.points_in_small_instances, 4);
  for (int i = 4; i < 8; ++i) EXPECT_EQ(p.labels.raw(i), 0u) << i;
  EXPECT_EQ(p.labels.raw(2), PanopticLabels::compose(kCar, 1));
}

}  // namespace
}  // namespace lps::inference
