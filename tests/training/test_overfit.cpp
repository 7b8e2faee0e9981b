// A tiny network must be able to memorise one simulated scan: if it cannot, some loss, target or
// the path that turns logits into panoptic labels is wrong.
//
// The scan is made so that memorising it is possible for the paper's architecture. Its semantic
// head predicts at 1/4 of the input size; the paper feeds it a range image resized up (to 4096 x
// 256) so that there is about one output per projected pixel. The test does the same cheaply: a
// 16-beam scan (every 4th beam of a simulated 64-beam one, reduced to the closest point of every
// pixel of its 16 x 128 unfolding) into a 64 x 512 input. Measured on this machine with the
// 64-beam scan at 64 x 512 instead, the 1/4-scale logits alone topped out at IoU 0.55-0.9 per
// class after 1000 steps (poles 0.56): 1-2 pixel structures cannot be drawn from them.
//
// PQ is the mean over the classes the evaluation counts a segment of (TP + FP + FN > 0): the
// benchmark's mean over all 19 classes scores a class with no counted segment (absent, or only
// segments under the 50-point FP/FN floor left unmatched) as 0, which no single scan can avoid.
// Every point is its pixel's closest, so the range-image labels are the per-point answer and the
// kNN back-projection gets a 1-pixel window (at 16 x 128 its 5 x 5 window reaches metres sideways
// and would measure the kNN, which has its own tests, instead of the network).
//
// Kept to a few minutes of CPU (issue 21): 480 steps at lr 0.15, one validation at the end, so
// the model tested is the last one. Since the street calibration of issue 18 (stop 31) the first
// scan of seed 3 holds more small things (4 persons, 2 bicycles): 320 steps gave 0.867 there,
// 480 steps give 0.933 (203 s wall at load 3). Before, with 320 steps: Measured on the 2-core
// machine (user + sys of /usr/bin/time -v): 106 s at load average 5-7 (2 min 43 s wall), 133 s at
// load 13 (18 min wall); PQ over the 12 counted classes 0.905 both times (things 0.64-0.78, stuff
// 0.89-1.0). The margin is thin; nearby runs on the same machine: lr 0.1 x 320 steps 0.883, lr 0.1
// x 280 steps 0.890, lr 0.05 x 280 steps 0.871; the former 800 steps at lr 0.05 gave 0.924 in 294
// s. With lr 0 it fails (PQ 0, loss stays at 10.9).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <utility>

#include "inference/Predictor.h"
#include "inference/Trainer.h"
#include "model/io/LabelFile.h"
#include "model/io/ResourcePaths.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/metrics/PanopticEvaluator.h"
#include "model/projection/ScanProjector.h"
#include "tests/support/RunCommand.h"
#include "tests/support/ScanFiles.h"
#include "tests/support/TestData.h"
#include "tests/support/TinyArchitecture.h"

namespace lps::inference {
namespace {
namespace fs = std::filesystem;

constexpr int kBeams = 64, kBeamStep = 4, kRows = kBeams / kBeamStep, kWidth = 128;

// The first scan of sequence 00 and its labels; empty (and a test failure) when unreadable.
std::pair<Scan, PanopticLabels> firstScanOf(const std::string& dataset) {
  auto ds = SemanticKittiDataset::open(dataset, {"00"});
  if (!ds) {
    ADD_FAILURE() << ds.message();
    return {};
  }
  const ScanEntry entry = ds->allScans().front();
  auto scan = SemanticKittiDataset::loadScan(entry);
  if (!scan) {
    ADD_FAILURE() << scan.message();
    return {};
  }
  auto labels = SemanticKittiDataset::loadLabels(entry, scan->size());
  if (!labels) {
    ADD_FAILURE() << labels.message();
    return {};
  }
  return {std::move(*scan), std::move(*labels)};
}

// Every kBeamStep-th beam of the first simulated scan, closest point per pixel at kWidth
// columns, in firing order (which the unfolding reads its rows from).
void writeSparseBeamScan(const std::string& simulated, const std::string& root) {
  const auto [scan, labels] = firstScanOf(simulated);
  ASSERT_GT(scan.size(), 0u);
  const auto projected = projectScan(scan, ProjectionConfig().setRows(kBeams).setWidth(kWidth));
  ASSERT_EQ(projected.image.height(), kBeams);
  std::vector<int32_t> kept;
  for (int p = 0; p < projected.image.pixelCount(); ++p) {
    const int32_t point = projected.image.closestPoint(p);
    if (point >= 0 && (p / kWidth) % kBeamStep == 0) kept.push_back(point);
  }
  std::sort(kept.begin(), kept.end());
  std::vector<LidarPoint> points;
  PanopticLabels kept_labels;
  for (int32_t i : kept) {
    points.push_back(scan.points[i]);
    kept_labels.values().push_back(labels.raw(i));
  }
  const fs::path seq = fs::path(root) / "sequences" / "00";
  fs::create_directories(seq / "velodyne");
  fs::create_directories(seq / "labels");
  test::writeKittiBin((seq / "velodyne" / "000000.bin").string(), points);
  ASSERT_TRUE(writeLabelFile((seq / "labels" / "000000.label").string(), kept_labels));
}

double meanPqOfCountedClasses(const PanopticScores& scores) {
  double sum = 0;
  int counted = 0;
  for (const ClassScores& c : scores.classes) {
    if (c.tp + c.fp + c.fn == 0) continue;
    sum += c.pq;
    ++counted;
    std::cout << "[ measured ] " << c.name << " PQ " << c.pq << " IoU " << c.iou << " TP " << c.tp
              << " FP " << c.fp << " FN " << c.fn << "\n";
  }
  return counted ? sum / counted : 0.0;
}

TEST(TrainerOverfit, TinyModelLearnsToSegmentOneSimulatedScan) {
  test::TempDir dir;
  const auto sim = test::runCommand(test::lpsBinary() + " simulate --out " + dir.file("sim") +
                                    " --sequences 00 --scans 1 --seed 3");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  writeSparseBeamScan(dir.file("sim"), dir.file("data"));
  ASSERT_FALSE(HasFailure());

  TrainingOptions o;
  o.architecture_json = test::tinyArchitecture()
                            .setProjection(kRows, kWidth)
                            .setInputSize(4 * kRows, 4 * kWidth)
                            .toJson();
  o.dataset = dir.file("data");
  o.train_sequences = {"00"};
  o.val_sequences = {"00"};
  o.out = dir.file("m.h5");
  o.iterations = 480;
  o.validate_every = o.iterations;  // once, at the end: the model tested is the last one
  o.threads = 1;
  o.batch_size = 1;
  o.learning_rate = 0.15;
  o.warmup_iterations = 20;
  o.augment = false;
  o.log_every = 100000;
  o.checkpoint_every = 100000;
  const auto schema = *LabelSchema::load(defaultSchemaPath());
  auto report = train(o, schema, [](const TrainingProgress& p) {
    if (p.validation_pq >= 0) {
      std::cout << "[ measured ] step " << p.step << " loss " << p.total_loss << " PQ (19 classes) "
                << p.validation_pq << std::endl;
    }
  });
  ASSERT_TRUE(report) << report.message();
  std::cout << "[ measured ] loss " << report->first_loss << " -> " << report->final_loss << "\n";

  PredictorOptions options;
  options.setKnn(KnnBackProjectionOptions().setWindow(1).setK(1));
  auto predictor = Predictor::load(o.out, schema, options);
  ASSERT_TRUE(predictor) << predictor.message();
  const auto [scan, gt] = firstScanOf(o.dataset);
  ASSERT_GT(scan.size(), 0u);
  auto prediction = predictor->predict(scan);
  ASSERT_TRUE(prediction) << prediction.message();
  PanopticEvaluator evaluator(schema);
  ASSERT_TRUE(evaluator.addScan(gt, prediction->labels));
  const double pq = meanPqOfCountedClasses(evaluator.results());
  std::cout << "[ measured ] overfit PQ over counted classes " << pq << " (" << scan.size()
            << " points)\n";
  EXPECT_GE(pq, 0.9);
}

}  // namespace
}  // namespace lps::inference
