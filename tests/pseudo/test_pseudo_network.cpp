// The pseudo-label generator with a real (randomly initialised, tiny) network: the cached path
// equals Predictor::predict, the search runs end to end on simulated scans and its CSV equals an
// independent evaluation, and generation on an unlabelled real scan writes consistent files.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "inference/EfficientLpsConfig.h"
#include "inference/Predictor.h"
#include "inference/WeightsFile.h"
#include "inference/pseudo/ControlGrid.h"
#include "inference/pseudo/PseudoGenerate.h"
#include "inference/pseudo/PseudoLabelGenerator.h"
#include "model/assist/GroundScore.h"
#include "model/assist/GroundSegmentation.h"
#include "model/io/AtomicFile.h"
#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/io/ResourcePaths.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/metrics/PanopticEvaluator.h"
#include "tests/support/CsvFile.h"
#include "tests/support/RunCommand.h"
#include "tests/support/TestData.h"
#include "tests/support/TinyArchitecture.h"

namespace lps::inference {
namespace {
namespace fs = std::filesystem;

LabelSchema schema() { return *LabelSchema::load(defaultSchemaPath()); }

EfficientLpsConfig tinyConfig() { return test::tinyArchitecture(); }

std::string tinyModel(const test::TempDir& dir, uint64_t seed = 3) {
  const std::string path = dir.file("tiny.h5");
  const Status s = createRandomWeightsFile(tinyConfig(), schema(), seed, path);
  EXPECT_TRUE(s) << (s ? "" : s.message());
  return path;
}

// Settings that let a random model's detections through (c_t 0, o_t 1), and one with other
// instance-head parameters, besides the defaults.
std::vector<ControlParameters> variedControls() {
  return {ControlParameters(),
          ControlParameters().setConfidenceThreshold(0.0).setOverlapThreshold(1.0),
          ControlParameters()
              .setConfidenceThreshold(0.0)
              .setOverlapThreshold(1.0)
              .setSoftmaxThreshold(0.1)
              .setMinStuffArea(16),
          ControlParameters()
              .setConfidenceThreshold(0.0)
              .setOverlapThreshold(0.8)
              .setRpnProposals(60)
              .setRcnnScoreThreshold(0.12)
              .setRcnnNmsIou(0.3)};
}

void expectSamePrediction(const Prediction& a, const Prediction& b, const std::string& what) {
  EXPECT_EQ(a.labels, b.labels) << what;
  EXPECT_EQ(a.confidence, b.confidence) << what;
  EXPECT_EQ(a.vote_share, b.vote_share) << what;
  ASSERT_EQ(a.instances.size(), b.instances.size()) << what;
  for (std::size_t i = 0; i < a.instances.size(); ++i) {
    const PredictedInstance &x = a.instances[i], &y = b.instances[i];
    EXPECT_EQ(x.id, y.id) << what;
    EXPECT_EQ(x.raw_class, y.raw_class) << what;
    EXPECT_EQ(x.score, y.score) << what;
    EXPECT_EQ(x.point_count, y.point_count) << what;
    EXPECT_EQ(x.box_2d, y.box_2d) << what;
    EXPECT_EQ(x.box_min, y.box_min) << what;
    EXPECT_EQ(x.box_max, y.box_max) << what;
  }
}

TEST(PseudoLabelGenerator, CachedPathEqualsPredictorForEverySettingOnARealScan) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  const std::string model = tinyModel(dir);
  const LabelSchema s = schema();
  auto scan = readKittiBin(test::sharedData("semantickitti/sequences/00/velodyne/000000.bin"));
  ASSERT_TRUE(scan) << scan.message();
  auto generator = PseudoLabelGenerator::load(model, s, 1);
  ASSERT_TRUE(generator) << generator.message();
  auto cached = generator->prepare(*scan);
  ASSERT_TRUE(cached) << cached.message();
  auto predictor = Predictor::load(model, s, PredictorOptions().setThreads(1));
  ASSERT_TRUE(predictor) << predictor.message();
  std::size_t with_instances = 0;
  const auto controls = variedControls();
  for (std::size_t k = 0; k < controls.size(); ++k) {
    PredictorOptions options = predictor->options();
    predictor->setOptions(options.setControls(controls[k]));
    auto expected = predictor->predict(*scan);
    ASSERT_TRUE(expected) << expected.message();
    const Prediction got = cached->predict(controls[k]);
    expectSamePrediction(got, *expected, "setting " + std::to_string(k));
    with_instances += !got.instances.empty();
  }
  EXPECT_GT(with_instances, 0u) << "no setting exercised the instance path";
  // Settings 1 and 2 share their detection parameters (score threshold max(rcnn score, c_t)):
  // three detection passes for four settings.
  EXPECT_EQ(cached->detectionRuns(), 3);
  // Asking again reuses the cache and gives the same labels.
  const Prediction again = cached->predict(controls[1]);
  EXPECT_EQ(cached->detectionRuns(), 3);
  EXPECT_EQ(again.labels, cached->predict(controls[1]).labels);
}

// DATASET with two simulated labelled scans in sequence 08.
std::string simulatedDataset(const test::TempDir& dir) {
  const std::string root = dir.file("sim");
  const test::CommandResult r = test::runCommand(test::lpsBinary() + " simulate --out " + root +
                                                 " --sequences 08 --scans 2 --seed 5");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return root;
}

using test::readCsv;

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(PseudoSearchCli, RunsEndToEndOnSimulatedScansAndEveryRowEqualsAnIndependentEvaluation) {
  test::TempDir dir;
  const std::string data = simulatedDataset(dir);
  const std::string model = tinyModel(dir);
  const std::string grid = dir.file("grid.yaml");
  {
    std::ofstream(grid) << "confidence_threshold: [0.0, 0.5]\noverlap_threshold: 1.0\n"
                           "softmax_threshold: [0.0, 0.2]\nmin_stuff_area: 32\n"
                           "rcnn_score_threshold: 0.05\nrpn_proposals: [50, 100]\n";
  }
  fs::create_directories(dir.file("out"));
  const std::string csv = dir.file("out/search.csv");
  const test::CommandResult r = test::runCommand(
      test::lpsBinary() + " pseudo search --model " + model + " --dataset " + data +
      " --sequences 08 --pq-cutoff 0 --grid " + grid + " --out " + csv + " --json");
  const auto rows = readCsv(csv);
  ASSERT_EQ(rows.size(), 9u) << r.err;  // header + 2 x 2 x 2 settings
  const auto& h = rows[0];
  const LabelSchema s = schema();

  // Independent figures: Predictor over both scans, the evaluator, TP/FP/FN summed by hand.
  auto ds = SemanticKittiDataset::open(data, {"08"});
  ASSERT_TRUE(ds) << ds.message();
  auto predictor = Predictor::load(model, s, PredictorOptions().setThreads(1));
  ASSERT_TRUE(predictor);
  int best_row = -1;
  bool any_tp = false;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& row = rows[i];
    ControlParameters c;
    c.setConfidenceThreshold(std::stod(row[column(h, "confidence_threshold")]))
        .setOverlapThreshold(std::stod(row[column(h, "overlap_threshold")]))
        .setSoftmaxThreshold(std::stod(row[column(h, "softmax_threshold")]))
        .setMinStuffArea(std::stoi(row[column(h, "min_stuff_area")]))
        .setRcnnScoreThreshold(std::stod(row[column(h, "rcnn_score_threshold")]))
        .setRpnProposals(std::stoi(row[column(h, "rpn_proposals")]));
    PredictorOptions options = predictor->options();
    predictor->setOptions(options.setControls(c));
    PanopticEvaluator evaluator(s);
    for (const ScanEntry& e : ds->allScans()) {
      auto scan = SemanticKittiDataset::loadScan(e);
      auto gt = SemanticKittiDataset::loadLabels(e, scan->size());
      auto pred = predictor->predict(*scan);
      ASSERT_TRUE(pred);
      ASSERT_TRUE(evaluator.addScan(*gt, pred->labels));
    }
    int64_t tp = 0, fp = 0, fn = 0;
    for (int k : s.evaluatedClasses()) {
      tp += evaluator.counts().tp[k];
      fp += evaluator.counts().fp[k];
      fn += evaluator.counts().fn[k];
    }
    EXPECT_EQ(std::stoll(row[column(h, "tp")]), tp) << i;
    EXPECT_EQ(std::stoll(row[column(h, "fp")]), fp) << i;
    EXPECT_EQ(std::stoll(row[column(h, "fn")]), fn) << i;
    EXPECT_NEAR(std::stod(row[column(h, "pq")]), evaluator.results().pq, 1e-9) << i;
    if (tp > 0) {
      any_tp = true;
      EXPECT_NEAR(std::stod(row[column(h, "objective")]), double(tp - fp) / tp, 1e-9) << i;
    } else {
      EXPECT_EQ(row[column(h, "objective")], "-inf") << i;
    }
    if (row[column(h, "best")] == "1") best_row = static_cast<int>(i);
  }
  const std::string best_yaml = dir.file("out/best-params.yaml");
  if (any_tp) {
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ASSERT_GT(best_row, 0);
    for (std::size_t i = 1; i < rows.size(); ++i) {
      if (rows[i][column(h, "objective")] == "-inf") continue;
      EXPECT_LE(std::stod(rows[i][column(h, "objective")]),
                std::stod(rows[best_row][column(h, "objective")]));
    }
    auto best = loadControlParameters(best_yaml);
    ASSERT_TRUE(best) << best.message();
    EXPECT_EQ(best->confidence_threshold,
              std::stod(rows[best_row][column(h, "confidence_threshold")]));
    EXPECT_EQ(best->rpn_proposals, std::stoi(rows[best_row][column(h, "rpn_proposals")]));
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["grid_points"], 8);
    EXPECT_EQ(j["scans"], 2);
    EXPECT_GT(j["seconds_per_grid_point"].get<double>(), 0.0);
    EXPECT_EQ(j["detection_runs"], 8);  // 2 scans x 2 RPN settings x 2 c_t
  } else {
    // A random model may match nothing: then no setting qualifies, which is reported.
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("no setting reached"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(best_yaml));
  }
}

TEST(PseudoSearchCli, RejectsABadGridAndAMissingModel) {
  test::TempDir dir;
  const std::string grid = dir.file("grid.yaml");
  std::ofstream(grid) << "no_such_parameter: [1]\n";
  test::CommandResult r =
      test::runCommand(test::lpsBinary() + " pseudo search --model " + dir.file("m.h5") +
                       " --dataset " + dir.path() + " --grid " + grid);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no_such_parameter"), std::string::npos) << r.err;
  r = test::runCommand(test::lpsBinary() + " pseudo generate --model " + dir.file("m.h5") +
                       " --dataset " + dir.path() + " --out " + dir.file("o"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

// An unlabelled KITTI raw scan, and a one-scan dataset `DIR/raw` (sequence 00) linking to it.
std::string rawScanPath() {
  return test::sharedData("kitti_raw/kitti_object/training/velodyne/000000.bin");
}

Result<Scan> linkRawScanDataset(const test::TempDir& dir, const std::string& source) {
  const fs::path velodyne = fs::path(dir.file("raw")) / "sequences" / "00" / "velodyne";
  fs::create_directories(velodyne);
  fs::create_symlink(source, velodyne / "000000.bin");
  return readKittiBin(source);
}

TEST(PseudoGenerateCli, LabelsAnUnlabelledRealScanWithConsistentTableAndManifest) {
  LPS_REQUIRE_SHARED_DATA();
  const std::string source = rawScanPath();
  if (!fs::exists(source)) GTEST_SKIP() << "no KITTI raw scan at " << source;
  test::TempDir dir;
  const std::string model = tinyModel(dir);
  auto scan = linkRawScanDataset(dir, source);
  ASSERT_TRUE(scan);
  const LabelSchema s = schema();
  // A softmax threshold that splits this model's labelled points in half, so that it unlabels
  // some and keeps some.
  ControlParameters controls;
  controls.setConfidenceThreshold(0.0).setOverlapThreshold(1.0);
  {
    auto plain = Predictor::load(model, s, PredictorOptions().setThreads(1).setControls(controls));
    ASSERT_TRUE(plain);
    auto p = plain->predict(*scan);
    ASSERT_TRUE(p);
    std::vector<float> labelled;
    for (std::size_t i = 0; i < scan->size(); ++i) {
      if (p->labels.raw(i) != 0) labelled.push_back(p->confidence[i]);
    }
    ASSERT_FALSE(labelled.empty());
    std::nth_element(labelled.begin(), labelled.begin() + labelled.size() / 2, labelled.end());
    controls.setSoftmaxThreshold(labelled[labelled.size() / 2]);
  }
  const std::string params = dir.file("best.yaml");
  ASSERT_TRUE(writeControlParameters(params, controls));
  const std::size_t p_limit = 40;
  const std::string out = dir.file("pseudo");
  const test::CommandResult r =
      test::runCommand(test::lpsBinary() + " pseudo generate --model " + model + " --params " +
                       params + " --dataset " + dir.file("raw") + " --sequences 00 --out " + out +
                       " --p-limit " + std::to_string(p_limit) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  // The labels: one per point, and exactly the prediction regularised.
  const std::string label_path = out + "/sequences/00/labels/000000.label";
  auto labels = readLabelFile(label_path, scan->size());
  ASSERT_TRUE(labels) << labels.message();
  auto predictor =
      Predictor::load(model, s, PredictorOptions().setThreads(1).setControls(controls));
  ASSERT_TRUE(predictor);
  auto pred = predictor->predict(*scan);
  ASSERT_TRUE(pred);

  const auto rows = readCsv(out + "/sequences/00/candidates.csv");
  ASSERT_GE(rows.size(), 1u);
  const auto& h = rows[0];
  EXPECT_EQ(h, candidateTableColumns());
  std::map<uint32_t, std::string> status_of_id;
  int64_t kept = 0, below_p = 0, below_softmax = 0, small_points = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& row = rows[i];
    ASSERT_EQ(row.size(), h.size());
    EXPECT_EQ(row[column(h, "scan")], "000000");
    const uint32_t id = std::stoul(row[column(h, "instance_id")]);
    const uint32_t raw = std::stoul(row[column(h, "raw_class")]);
    EXPECT_TRUE(s.isThing(s.toLearning(raw)));
    EXPECT_EQ(row[column(h, "class")], s.rawName(raw));
    const std::string status = row[column(h, "status")];
    status_of_id[id] = status;
    const std::size_t points = std::stoul(row[column(h, "points")]);
    // Points of the prediction carrying this instance at or above the softmax threshold.
    std::size_t confident = 0, in_file = 0;
    const uint32_t value = PanopticLabels::compose(raw, id);
    for (std::size_t p = 0; p < scan->size(); ++p) {
      confident +=
          pred->labels.raw(p) == value && pred->confidence[p] >= controls.softmax_threshold;
      in_file += labels->raw(p) == value;
    }
    EXPECT_EQ(points, confident) << "instance " << id;
    if (status == "kept") {
      ++kept;
      EXPECT_GE(points, p_limit);
      EXPECT_EQ(in_file, points);
    } else if (status == "below_p_limit") {
      ++below_p;
      small_points += static_cast<int64_t>(points);
      EXPECT_LT(points, p_limit);
      EXPECT_GT(points, 0u);
      EXPECT_EQ(in_file, 0u);
    } else {
      EXPECT_EQ(status, "below_softmax");
      ++below_softmax;
      EXPECT_EQ(points, 0u);
    }
  }
  EXPECT_GT(rows.size(), 1u) << "the random model's settings should give candidates";

  int64_t labelled = 0, below_threshold = 0;
  for (std::size_t p = 0; p < scan->size(); ++p) {
    const uint32_t predicted = pred->labels.raw(p);
    const uint32_t id = PanopticLabels::instanceOf(predicted);
    const bool low = predicted != 0 && pred->confidence[p] < controls.softmax_threshold;
    below_threshold += low;
    const bool dropped = id != 0 && status_of_id.count(id) && status_of_id[id] == "below_p_limit";
    const uint32_t expected = (low || dropped) ? 0u : predicted;
    ASSERT_EQ(labels->raw(p), expected) << "point " << p;
    labelled += labels->raw(p) != 0;
  }

  const auto manifest = nlohmann::json::parse(*readWholeFile(out + "/manifest.json"));
  const test::CommandResult sum = test::runCommand("sha256sum " + model);
  EXPECT_EQ(manifest["model_sha256"], sum.out.substr(0, 64));
  EXPECT_EQ(manifest["p_limit"], p_limit);
  EXPECT_EQ(manifest["params"]["softmax_threshold"], controls.softmax_threshold);
  EXPECT_EQ(manifest["params"]["confidence_threshold"], 0.0);
  EXPECT_EQ(manifest["params"]["rpn_proposals"], controls.rpn_proposals);
  EXPECT_EQ(manifest["params_file"], params);
  const auto& c = manifest["counts"];
  EXPECT_EQ(c["scans"], 1);
  EXPECT_EQ(c["points"], static_cast<int64_t>(scan->size()));
  EXPECT_EQ(c["points_labelled"], labelled);
  EXPECT_EQ(c["points_dropped_below_softmax"], below_threshold);
  EXPECT_EQ(c["points_dropped_in_small_instances"], small_points);
  EXPECT_EQ(c["instances_kept"], kept);
  EXPECT_EQ(c["instances_dropped_below_p_limit"], below_p);
  EXPECT_EQ(c["instances_dropped_below_softmax"], below_softmax);
  EXPECT_EQ(manifest["sequences"]["00"]["counts"], c);
  EXPECT_GT(below_threshold, 0);
  EXPECT_GT(labelled, 0);

  // The output is a SemanticKITTI-layout dataset that training reads as labelled.
  auto pseudo = SemanticKittiDataset::open(out);
  ASSERT_TRUE(pseudo) << pseudo.message();
  ASSERT_EQ(pseudo->scanCount(), 1u);
  EXPECT_TRUE(pseudo->allScans()[0].has_labels);
  auto linked = SemanticKittiDataset::loadScan(pseudo->allScans()[0]);
  ASSERT_TRUE(linked);
  EXPECT_EQ(linked->size(), scan->size());
}

TEST(PseudoGenerateCli, GroundConsistentDropsExactlyTheLabelsTheGroundContradicts) {
  LPS_REQUIRE_SHARED_DATA();
  const std::string source = rawScanPath();
  if (!fs::exists(source)) GTEST_SKIP() << "no KITTI raw scan at " << source;
  test::TempDir dir;
  const std::string model = tinyModel(dir);
  auto scan = linkRawScanDataset(dir, source);
  ASSERT_TRUE(scan);
  const auto generate = [&](const std::string& out, const std::string& flag) {
    const test::CommandResult r = test::runCommand(
        test::lpsBinary() + " pseudo generate --model " + model + " --dataset " + dir.file("raw") +
        " --out " + dir.file(out) + " --p-limit 0 --json " + flag);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out);
  };
  const auto plain_summary = generate("plain", "");
  const auto checked_summary = generate("checked", "--ground-consistent");
  auto plain = readLabelFile(dir.file("plain") + "/sequences/00/labels/000000.label", scan->size());
  auto checked =
      readLabelFile(dir.file("checked") + "/sequences/00/labels/000000.label", scan->size());
  ASSERT_TRUE(plain && checked);
  // Point by point: the plain label, or 0 where its class and the ground mask disagree.
  const GroundSegmentation ground = segmentGround(*scan);
  int64_t contradicted = 0, labelled = 0;
  for (std::size_t i = 0; i < scan->size(); ++i) {
    const uint32_t semantic = plain->semantic(i);
    const bool on_ground = ground.is_ground[i] != 0;
    const bool disagrees = semantic != 0 && semantic != 70 && isGroundClass(semantic) != on_ground;
    contradicted += disagrees;
    ASSERT_EQ(checked->raw(i), disagrees ? 0u : plain->raw(i)) << "point " << i;
    labelled += checked->raw(i) != 0;
  }
  EXPECT_GT(contradicted, 0) << "a random model should put some class on the wrong side";
  EXPECT_EQ(checked_summary["points_dropped_off_their_ground"], contradicted);
  EXPECT_EQ(checked_summary["points_labelled"], labelled);
  EXPECT_EQ(plain_summary["points_dropped_off_their_ground"], 0);
  EXPECT_EQ(plain_summary["points_labelled"].get<int64_t>() - contradicted, labelled);
  const auto manifest =
      nlohmann::json::parse(*readWholeFile(dir.file("checked") + "/manifest.json"));
  EXPECT_EQ(manifest["counts"]["points_dropped_off_their_ground"], contradicted);
  EXPECT_EQ(manifest["ground_consistent"], true);
  EXPECT_EQ(nlohmann::json::parse(
                *readWholeFile(dir.file("plain") + "/manifest.json"))["ground_consistent"],
            false);
}

}  // namespace
}  // namespace lps::inference
