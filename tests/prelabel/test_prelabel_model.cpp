// The pre-labelling layer without a window: uncertainty ranking, which points an acceptance
// changes and the labels they get (instance ids that would merge into kept instances are
// renamed), the document's one-step adoption with provenance, and the prediction files.

#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <set>

#include "model/io/AtomicFile.h"
#include "model/io/LabelFile.h"
#include "model/prelabel/PredictionAcceptance.h"
#include "model/prelabel/PredictionConfidenceFile.h"
#include "model/prelabel/PredictionFiles.h"
#include "model/prelabel/PredictionLayer.h"
#include "tests/annotation/AnnotationFixtures.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

using test::L;

ScanPredictionPtr predictionWith(std::vector<float> confidence) {
  auto p = std::make_shared<ScanPrediction>();
  p->labels = PanopticLabels(std::vector<uint32_t>(confidence.size(), L(40, 0)));
  p->confidence = std::move(confidence);
  return p;
}

TEST(PrelabelUncertainty, MeanAndLowConfidenceCountByHand) {
  const std::vector<float> c = {0.9f, 0.2f, 0.6f, 0.1f, 0.7f};
  const PredictionUncertainty u = uncertaintyOf(c, 0.5f);
  EXPECT_NEAR(u.mean_confidence, (0.9 + 0.2 + 0.6 + 0.1 + 0.7) / 5.0, 1e-6);
  EXPECT_EQ(u.low_confidence_points, 2u);
  EXPECT_DOUBLE_EQ(u.low_confidence_share, 0.4);
  EXPECT_EQ(lowConfidenceMask(c, 0.5f), (std::vector<uint8_t>{0, 1, 0, 1, 0}));
  // A threshold equal to a value does not count it as low.
  EXPECT_EQ(uncertaintyOf(c, 0.6f).low_confidence_points, 2u);
}

TEST(PrelabelLayer, NextUncertainWalksScansFromMostToLeastUncertain) {
  PredictionLayer layer;
  EXPECT_FALSE(layer.nextUncertain(std::nullopt, 0.5f));
  layer.set(4, predictionWith({0.9f, 0.9f, 0.9f, 0.9f}));  // share 0, mean 0.9
  layer.set(7, predictionWith({0.1f, 0.9f, 0.9f, 0.9f}));  // share 0.25
  layer.set(2, predictionWith({0.2f, 0.3f, 0.9f, 0.9f}));  // share 0.5, mean 0.575
  layer.set(9, predictionWith({0.4f, 0.4f, 0.6f, 0.6f}));  // share 0.5, mean 0.5
  EXPECT_EQ(layer.byUncertainty(0.5f), (std::vector<std::size_t>{9, 2, 7, 4}));
  EXPECT_EQ(*layer.nextUncertain(std::nullopt, 0.5f), 9u);
  EXPECT_EQ(*layer.nextUncertain(std::size_t{3}, 0.5f), 9u);  // not predicted: the first
  EXPECT_EQ(*layer.nextUncertain(std::size_t{9}, 0.5f), 2u);
  EXPECT_EQ(*layer.nextUncertain(std::size_t{7}, 0.5f), 4u);
  EXPECT_EQ(*layer.nextUncertain(std::size_t{4}, 0.5f), 9u);  // wraps
  // Another threshold ranks afresh (the cached figures belong to 0.5), and back again.
  EXPECT_EQ(layer.byUncertainty(0.35f), (std::vector<std::size_t>{2, 7, 9, 4}));
  EXPECT_DOUBLE_EQ(layer.uncertainty(2, 0.35f).low_confidence_share, 0.5);
  EXPECT_EQ(layer.uncertainty(9, 0.35f).low_confidence_points, 0u);
  EXPECT_EQ(layer.byUncertainty(0.5f), (std::vector<std::size_t>{9, 2, 7, 4}));
  // Replacing a scan's prediction drops its cached figures.
  layer.set(4, predictionWith({0.f, 0.f, 0.f, 0.f}));
  EXPECT_EQ(layer.byUncertainty(0.5f).front(), 4u);
  layer.set(4, predictionWith({0.9f, 0.9f, 0.9f, 0.9f}));
  layer.set(9, nullptr);
  EXPECT_FALSE(layer.contains(9));
  EXPECT_EQ(layer.scans(), (std::vector<std::size_t>{2, 4, 7}));
}

TEST(PrelabelAcceptance, PointSetsByHand) {
  const PanopticLabels labels(test::TwentyPointScan::labels());
  EXPECT_EQ(unlabelledPoints(labels), (std::vector<uint32_t>{18, 19}));
  EXPECT_EQ(allPoints(3), (std::vector<uint32_t>{0, 1, 2}));
  // Point 6 is in car 1, point 16 in moving car 3 (car space), point 14 in person 1.
  EXPECT_EQ(predictedInstancesAt(labels, {6, 16}), (std::vector<uint32_t>{5, 6, 7, 8, 9, 16, 17}));
  EXPECT_EQ(predictedInstancesAt(labels, {14, 0}), (std::vector<uint32_t>{13, 14, 15}));
  EXPECT_TRUE(predictedInstancesAt(labels, {0, 18}).empty());
  EXPECT_EQ(membersOfInstances(labels, {{10, 2}, {30, 1}}),
            (std::vector<uint32_t>{10, 11, 12, 13, 14, 15}));
  EXPECT_EQ(keepEditable({1, 3, 5}, {1, 1, 1, 0, 1, 1}), (std::vector<uint32_t>{1, 5}));
  EXPECT_EQ(keepEditable({1, 3}, {}), (std::vector<uint32_t>{1, 3}));
}

TEST(PrelabelAcceptance, AllPointsTakeThePredictionUnchanged) {
  const PanopticLabels current(test::TwentyPointScan::labels());
  std::vector<uint32_t> predicted(20, L(48, 0));
  predicted[3] = L(10, 1);
  predicted[4] = L(10, 7);
  const std::vector<uint32_t> out =
      acceptedLabels(current, PanopticLabels(predicted), allPoints(20));
  EXPECT_EQ(out, predicted);  // nothing is kept, so no id can clash
}

TEST(PrelabelAcceptance, AcceptedInstancesBelowTheMinimumJoinTheNearestOrGo) {
  // A predicted 2-point car 9 on the unlabelled points 18, 19 (x = 60, 61): with a minimum of
  // 3 it joins the nearest car-space instance, the kept moving car 3 at x = 50.2 (car 2 ends at
  // x = 30.4), or becomes unlabelled.
  const auto scan = test::TwentyPointScan::scan();
  const PanopticLabels current(test::TwentyPointScan::labels());
  const std::vector<uint32_t> points = {18, 19};
  std::vector<uint32_t> labels = {L(10, 9), L(10, 9)};
  enforceMinimumInstanceSize(scan->points, current, points, labels,
                             MinimumInstanceSize().minPoints(3));
  EXPECT_EQ(labels, (std::vector<uint32_t>{L(252, 3), L(252, 3)}));
  labels = {L(10, 9), L(10, 9)};
  enforceMinimumInstanceSize(
      scan->points, current, points, labels,
      MinimumInstanceSize().minPoints(3).smallPieces(SmallPieceRule::kUnlabel));
  EXPECT_EQ(labels, (std::vector<uint32_t>{0u, 0u}));
  labels = {L(10, 9), L(10, 9)};
  enforceMinimumInstanceSize(scan->points, current, points, labels,
                             MinimumInstanceSize().minPoints(2));
  EXPECT_EQ(labels, (std::vector<uint32_t>{L(10, 9), L(10, 9)})) << "2 points reach a minimum of 2";
}

TEST(PrelabelAcceptance, ClashingInstanceIdsAreRenamedToFreeOnes) {
  const PanopticLabels current(test::TwentyPointScan::labels());
  // Accept on the two unlabelled points (18, 19): predicted car 1 there would join the kept
  // car 1 (points 5-9).
  std::vector<uint32_t> predicted = test::TwentyPointScan::labels();
  predicted[18] = L(252, 1);  // moving car: car space, id 1 is taken by points 5-9
  predicted[19] = L(10, 1);
  std::vector<uint32_t> out = acceptedLabels(current, PanopticLabels(predicted), {18, 19});
  // Car space uses 1, 2 (static) and 3 (moving): the lowest free id is 4, shared by both.
  EXPECT_EQ(out, (std::vector<uint32_t>{L(252, 4), L(10, 4)}));

  // Predicted car 5 is free; predicted person 2 would name the kept car 2 (one id, two
  // objects of two classes): it takes the lowest id no kept or predicted point has, 4.
  predicted[18] = L(10, 5);
  predicted[19] = L(30, 2);
  out = acceptedLabels(current, PanopticLabels(predicted), {18, 19});
  EXPECT_EQ(out, (std::vector<uint32_t>{L(10, 5), L(30, 4)}));

  // Accepting over car 2 itself (points 10-12) frees id 2 for the prediction there.
  predicted = test::TwentyPointScan::labels();
  for (uint32_t p : {10u, 11u, 12u}) predicted[p] = L(10, 2);
  out = acceptedLabels(current, PanopticLabels(predicted), {10, 11, 12});
  EXPECT_EQ(out, (std::vector<uint32_t>(3, L(10, 2))));
}

TEST(PrelabelDocument, AdoptLabelsIsOneUndoStepWithProvenancePredicted) {
  AnnotationDocument doc = test::TwentyPointScan::document();
  ASSERT_TRUE(doc.assignClass({0, 1}, 48));  // manual now
  const std::vector<uint32_t> before = doc.labels().values();
  const std::vector<Provenance> provenance_before = doc.provenance();
  const std::size_t steps = doc.history().size();

  const std::vector<uint32_t> points = {19, 0, 18};
  const std::vector<uint32_t> labels = {L(72, 0), L(0, 0), L(10, 9)};
  ASSERT_TRUE(doc.adoptLabels(points, labels, Provenance::kPredicted, "Accept prediction"));
  EXPECT_EQ(doc.history().size(), steps + 1);
  EXPECT_EQ(doc.undoName(), "Accept prediction");
  std::vector<uint32_t> expected = before;
  expected[19] = L(72, 0);
  expected[0] = L(0, 0);
  expected[18] = L(10, 9);
  EXPECT_EQ(doc.labels().values(), expected);
  EXPECT_EQ(doc.provenance()[19], Provenance::kPredicted);
  EXPECT_EQ(doc.provenance()[18], Provenance::kPredicted);
  EXPECT_EQ(doc.provenance()[0], Provenance::kUnlabelled);  // class 0 is not a prediction
  for (uint32_t p = 1; p < 18; ++p) EXPECT_EQ(doc.provenance()[p], provenance_before[p]) << p;

  ASSERT_TRUE(doc.undo());
  EXPECT_EQ(doc.labels().values(), before);
  EXPECT_EQ(doc.provenance(), provenance_before);
  ASSERT_TRUE(doc.redo());
  EXPECT_EQ(doc.labels().values(), expected);
}

TEST(PrelabelDocument, AdoptLabelsRejectsBadInputAndChangesNothing) {
  AnnotationDocument doc = test::TwentyPointScan::document();
  const std::vector<uint32_t> before = doc.labels().values();
  const std::size_t steps = doc.history().size();
  EXPECT_FALSE(doc.adoptLabels({1, 2}, {L(40, 0)}, Provenance::kPredicted, "x"));
  EXPECT_FALSE(doc.adoptLabels({20}, {L(40, 0)}, Provenance::kPredicted, "x"));
  EXPECT_FALSE(doc.adoptLabels({1, 2}, {L(40, 0), L(12345, 0)}, Provenance::kPredicted, "x"));
  EXPECT_FALSE(doc.adoptLabels({1, 1}, {L(40, 0), L(48, 0)}, Provenance::kPredicted, "x"));
  EXPECT_EQ(doc.labels().values(), before);
  EXPECT_EQ(doc.history().size(), steps);
}

TEST(PrelabelFiles, WritesTheLpsPredictLayoutBesideTheScan) {
  test::TempDir dir;
  ScanEntry entry;
  entry.sequence = "03";
  entry.frame = "000012";
  entry.scan_path = dir.file("sequences/03/velodyne/000012.bin");
  ScanPrediction p;
  p.labels = PanopticLabels(std::vector<uint32_t>{L(10, 2), L(40, 0), L(0, 0)});
  p.confidence = {0.25f, 0.5f, 1.f};
  p.vote_share = {0.6f, 1.f, 0.8f};
  ASSERT_TRUE(writePredictionFiles(entry, p));
  const PredictionFilePaths paths = predictionFilesFor(entry);
  EXPECT_EQ(paths.labels, dir.file("sequences/03/predictions/000012.label"));
  EXPECT_EQ(paths.confidence, dir.file("sequences/03/confidence/000012.bin"));
  Result<PanopticLabels> labels = readLabelFile(paths.labels, 3);
  ASSERT_TRUE(labels) << labels.message();
  EXPECT_EQ(labels->values(), p.labels.values());
  Result<std::string> bytes = readWholeFile(paths.confidence);
  ASSERT_TRUE(bytes) << bytes.message();
  ASSERT_EQ(bytes->size(), 6 * sizeof(float));
  float values[6];
  std::memcpy(values, bytes->data(), sizeof(values));
  const float expected[6] = {0.25f, 0.6f, 0.5f, 1.f, 1.f, 0.8f};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(values[i], expected[i]) << i;

  p.confidence.pop_back();
  EXPECT_FALSE(writePredictionFiles(entry, p));
}

// Without the vote shares (a prediction that has none) every point's second float is 1.
TEST(PrelabelFiles, ConfidenceWithoutVoteSharesWritesOnes) {
  test::TempDir dir;
  const std::string path = dir.file("000000.bin");
  ASSERT_TRUE(writePredictionConfidenceFile(path, {0.75f, 0.125f}, {}));
  Result<std::string> bytes = readWholeFile(path);
  ASSERT_TRUE(bytes) << bytes.message();
  ASSERT_EQ(bytes->size(), 2 * kPredictionConfidenceBytesPerPoint);
  float values[4];
  std::memcpy(values, bytes->data(), sizeof(values));
  const float expected[4] = {0.75f, 1.f, 0.125f, 1.f};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(values[i], expected[i]) << i;
}

}  // namespace
}  // namespace lps
