// evaluateDataset (what `lps eval` and the failure review run) against a single-threaded
// evaluation of the same scans written out here with the evaluators themselves: the figures
// must agree exactly whatever the thread count or the subset of scans.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/metrics/DatasetEvaluation.h"
#include "model/projection/ScanProjector.h"
#include "tests/jobs/RandomTallies.h"
#include "tests/support/KittiSchema.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

namespace fs = std::filesystem;
using test::kittiSchema;

// The reference: scans one after another into one evaluator.
struct Reference {
  PanopticCounts counts;
  std::vector<ScanScore> scan_scores;
  std::optional<BorderIoUScores> border;
};

Reference evaluateOneByOne(const std::vector<EvaluationPair>& pairs,
                           const std::vector<std::size_t>& positions, int min_points,
                           const std::string& dataset_for_border) {
  const LabelSchema& schema = kittiSchema();
  PanopticEvaluator panoptic(schema, PanopticEvaluatorOptions().minPoints(min_points));
  BorderIoUEvaluator border(schema);
  Reference ref;
  ref.scan_scores.resize(pairs.size());
  for (std::size_t i : positions) {
    auto gt = readLabelFile(pairs[i].gt_path);
    auto pred = readLabelFile(pairs[i].pred_path);
    EXPECT_TRUE(gt && pred);
    auto counts = panoptic.countScan(*gt, *pred);
    EXPECT_TRUE(counts) << counts.message();
    ref.scan_scores[i] = scoreScan(*counts, schema);
    EXPECT_TRUE(panoptic.addScanCounts(*counts, static_cast<int64_t>(i)));
    if (!dataset_for_border.empty()) {
      auto scan = readPointCloud((fs::path(dataset_for_border) / "sequences" / pairs[i].sequence /
                                  "velodyne" / (pairs[i].frame + ".bin"))
                                     .string());
      EXPECT_TRUE(scan) << scan.message();
      EXPECT_TRUE(border.addScan(projectScan(*scan, ProjectionConfig()).image, *gt, *pred));
    }
  }
  ref.counts = panoptic.counts();
  if (!dataset_for_border.empty()) ref.border = border.results();
  return ref;
}

void expectSameFigures(const DatasetEvaluation& got, const Reference& want) {
  test::expectSameCounts(got.counts, want.counts);  // bit for bit, so every figure agrees
  ASSERT_EQ(got.scan_scores.size(), want.scan_scores.size());
  for (std::size_t i = 0; i < got.scan_scores.size(); ++i) {
    EXPECT_EQ(got.scan_scores[i].pq, want.scan_scores[i].pq) << i;
    EXPECT_EQ(got.scan_scores[i].miou, want.scan_scores[i].miou) << i;
    EXPECT_EQ(got.scan_scores[i].worst_class, want.scan_scores[i].worst_class) << i;
  }
  ASSERT_EQ(got.border.has_value(), want.border.has_value());
  if (got.border) {
    EXPECT_EQ(got.border->mean_iou, want.border->mean_iou);
    ASSERT_EQ(got.border->classes.size(), want.border->classes.size());
    for (std::size_t c = 0; c < got.border->classes.size(); ++c) {
      EXPECT_EQ(got.border->classes[c].iou, want.border->classes[c].iou);
    }
  }
}

// DATASET/sequences/08/labels and PREDICTIONS/sequences/08/predictions with `scans` synthetic
// scans: road, cars and a person, the prediction wrong on a stride of points and splitting cars.
struct SyntheticBenchmark {
  test::TempDir dir;
  std::string dataset = dir.file("gt"), predictions = dir.file("pred");
  explicit SyntheticBenchmark(int scans) {
    const fs::path labels = fs::path(dataset) / "sequences" / "08" / "labels";
    const fs::path preds = fs::path(predictions) / "sequences" / "08" / "predictions";
    fs::create_directories(labels);
    fs::create_directories(preds);
    for (int s = 0; s < scans; ++s) {
      std::vector<uint32_t> gt, pred;
      for (int i = 0; i < 3000 + 200 * s; ++i) {
        const uint32_t car = 1 + static_cast<uint32_t>(i % (3 + s));
        const uint32_t g = i % 5 == 0    ? PanopticLabels::compose(10, car)
                           : i % 11 == 0 ? PanopticLabels::compose(30, 1)
                                         : PanopticLabels::compose(40, 0);
        uint32_t p = g;
        if (i % (7 + s) == 0) p = PanopticLabels::compose(48, 0);
        if (PanopticLabels::semanticOf(g) == 10 && i % 3 == 0)
          p = PanopticLabels::compose(10, car + 20);
        gt.push_back(g);
        pred.push_back(p);
      }
      char frame[16];
      std::snprintf(frame, sizeof frame, "%06d.label", s);
      EXPECT_TRUE(writeLabelFile((labels / frame).string(), PanopticLabels(gt)));
      EXPECT_TRUE(writeLabelFile((preds / frame).string(), PanopticLabels(pred)));
    }
  }
  std::vector<EvaluationPair> pairs() const {
    auto p = pairBenchmarkFiles(dataset, predictions, {});
    EXPECT_TRUE(p) << p.message();
    return p ? *p : std::vector<EvaluationPair>{};
  }
};

TEST(DatasetEvaluation, ThreadsGiveTheFiguresOfOneByOneEvaluation) {
  SyntheticBenchmark bench(6);
  const auto pairs = bench.pairs();
  ASSERT_EQ(pairs.size(), 6u);
  const Reference want = evaluateOneByOne(pairs, {0, 1, 2, 3, 4, 5}, 20, "");
  // Neither perfect nor empty, so that agreement means something.
  const double pq = panopticScores(want.counts, kittiSchema()).pq;
  EXPECT_GT(pq, 0.1);
  EXPECT_LT(pq, 0.95);
  for (int threads : {1, 2, 4, 16}) {
    std::atomic<std::size_t> reported{0};
    auto got = evaluateDataset(pairs, kittiSchema(),
                               DatasetEvaluationOptions().minPoints(20).threadCount(threads),
                               [&](std::size_t done, std::size_t total) {
                                 EXPECT_EQ(total, 6u);
                                 EXPECT_LE(done, total);
                                 ++reported;
                               });
    ASSERT_TRUE(got) << got.message();
    EXPECT_EQ(reported.load(), 6u);
    SCOPED_TRACE(threads);
    expectSameFigures(*got, want);
  }
}

TEST(DatasetEvaluation, AShardsScansGiveThatShardsFigures) {
  SyntheticBenchmark bench(6);
  const auto pairs = bench.pairs();
  const std::vector<std::size_t> shard = {1, 3, 4};
  auto got = evaluateDatasetScans(pairs, shard, kittiSchema(),
                                  DatasetEvaluationOptions().minPoints(20).threadCount(3));
  ASSERT_TRUE(got) << got.message();
  expectSameFigures(*got, evaluateOneByOne(pairs, shard, 20, ""));
  EXPECT_EQ(got->counts.scans, 3);
}

TEST(DatasetEvaluation, ReportsTheFileOfABadScanAndStopsOnCancel) {
  SyntheticBenchmark bench(4);
  auto pairs = bench.pairs();
  ASSERT_TRUE(writeLabelFile(pairs[2].pred_path, PanopticLabels(std::vector<uint32_t>(7, 40u))));
  auto bad = evaluateDataset(pairs, kittiSchema(), DatasetEvaluationOptions().threadCount(2));
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find(pairs[2].pred_path), std::string::npos) << bad.message();
  std::atomic<bool> cancel{true};
  auto cancelled = evaluateDataset(pairs, kittiSchema(), DatasetEvaluationOptions(), {}, &cancel);
  ASSERT_FALSE(cancelled);
  EXPECT_FALSE(evaluateDataset(pairs, kittiSchema(), DatasetEvaluationOptions().minPoints(0)));
}

TEST(DatasetEvaluation, BorderIoUOnRealScansEqualsOneByOne) {
  LPS_REQUIRE_SHARED_DATA();
  const std::string dataset = test::sharedData("semantickitti");
  test::TempDir dir;
  const fs::path preds = fs::path(dir.path()) / "sequences" / "00" / "predictions";
  fs::create_directories(preds);
  for (const auto& file : fs::directory_iterator(fs::path(dataset) / "sequences/00/labels")) {
    auto labels = readLabelFile(file.path().string());
    ASSERT_TRUE(labels) << labels.message();
    for (std::size_t i = 0; i < labels->size(); i += 13) labels->set(i, 40u, 0u);
    ASSERT_TRUE(writeLabelFile((preds / file.path().filename()).string(), *labels));
  }
  auto pairs = pairBenchmarkFiles(dataset, dir.path(), {"00"});
  ASSERT_TRUE(pairs) << pairs.message();
  ASSERT_GE(pairs->size(), 2u);
  std::vector<std::size_t> all(pairs->size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  auto got = evaluateDataset(*pairs, kittiSchema(),
                             DatasetEvaluationOptions().threadCount(3).borderIoU(true, dataset));
  ASSERT_TRUE(got) << got.message();
  expectSameFigures(*got,
                    evaluateOneByOne(*pairs, all, PanopticEvaluatorOptions().min_points, dataset));
}

}  // namespace
}  // namespace lps
