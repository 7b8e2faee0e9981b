// `lps eval` end to end: the built binary on the shared SemanticKITTI ground truth.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "model/io/LabelFile.h"
#include "model/io/ResourcePaths.h"
#include "model/schema/LabelSchema.h"
#include "tests/support/ScanFiles.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {
namespace fs = std::filesystem;

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CommandResult runLps(const test::TempDir& dir, const std::string& args) {
  const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
  const std::string cmd =
      "'" + test::binaryPath("app/lps") + "' " + args + " >'" + out + "' 2>'" + err + "'";
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readText(out);
  r.err = readText(err);
  return r;
}

std::string gtDataset() { return test::sharedData("semantickitti"); }
fs::path gtLabels() { return fs::path(gtDataset()) / "sequences" / "00" / "labels"; }

// PREDICTIONS/sequences/00/predictions/ holding copies of the GT labels.
fs::path makePredictions(const test::TempDir& dir) {
  const fs::path root = fs::path(dir.path()) / "predictions";
  const fs::path folder = root / "sequences" / "00" / "predictions";
  fs::create_directories(folder);
  for (const auto& entry : fs::directory_iterator(gtLabels())) {
    fs::copy_file(entry.path(), folder / entry.path().filename());
  }
  return root;
}

std::string evalArgs(const fs::path& predictions) {
  return "eval --dataset '" + gtDataset() + "' --predictions '" + predictions.string() +
         "' --sequences 00";
}

// Names of the evaluated classes that occur in the GT files (found independently of lps).
std::set<std::string> classesInGt() {
  auto schema = LabelSchema::load(defaultSchemaPath());
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(gtLabels())) {
    auto labels = readLabelFile(entry.path().string());
    if (!labels) continue;
    for (std::size_t i = 0; i < labels->size(); ++i) {
      const int c = schema->toLearning(labels->semantic(i));
      if (c >= 0 && !schema->isIgnored(c)) names.insert(schema->learningName(c));
    }
  }
  return names;
}

TEST(EvalCli, GroundTruthAgainstItselfGivesOneForEveryPresentClass) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  const fs::path predictions = makePredictions(dir);
  const CommandResult r = runLps(dir, evalArgs(predictions) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);

  std::set<std::string> keys;
  for (const auto& item : j.items()) keys.insert(item.key());
  const std::set<std::string> expected_keys = {
      "pq_mean",   "pq_dagger", "sq_mean",  "rq_mean",  "iou_mean", "pq_things", "sq_things",
      "rq_things", "pq_stuff",  "sq_stuff", "rq_stuff", "classes",  "scans"};
  EXPECT_EQ(keys, expected_keys);
  EXPECT_EQ(j["scans"], 3);

  const std::set<std::string> present = classesInGt();
  EXPECT_GE(present.size(), 10u);
  EXPECT_EQ(j["classes"].size(), 19u);
  for (const auto& [name, c] : j["classes"].items()) {
    std::set<std::string> class_keys;
    for (const auto& item : c.items()) class_keys.insert(item.key());
    EXPECT_EQ(class_keys, (std::set<std::string>{"pq", "sq", "rq", "iou", "tp", "fp", "fn"}));
    const double expected = present.count(name) ? 1.0 : 0.0;
    for (const char* k : {"pq", "sq", "rq", "iou"}) {
      EXPECT_EQ(c[k].get<double>(), expected) << name << " " << k;
    }
    EXPECT_EQ(c["fp"], 0) << name;
    EXPECT_EQ(c["fn"], 0) << name;
  }
  EXPECT_DOUBLE_EQ(j["pq_mean"].get<double>(), present.size() / 19.0);
  EXPECT_DOUBLE_EQ(j["iou_mean"].get<double>(), present.size() / 19.0);
}

TEST(EvalCli, ThreadsDoNotChangeAnyFigureAndPerScanCsvIsWritten) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  const fs::path predictions = makePredictions(dir);
  // Make scan 000001 worse: its first 20000 labels become unlabelled.
  const fs::path one = predictions / "sequences" / "00" / "predictions" / "000001.label";
  auto labels = readLabelFile(one.string());
  ASSERT_TRUE(labels.isOk());
  for (std::size_t i = 0; i < 20000; ++i) labels->set(i, 0);
  ASSERT_TRUE(writeLabelFile(one.string(), *labels).isOk());

  const std::string csv = dir.file("scans.csv");
  const CommandResult single = runLps(dir, evalArgs(predictions) + " --json --threads 1");
  const CommandResult multi =
      runLps(dir, evalArgs(predictions) + " --json --threads 3 --per-scan '" + csv + "'");
  ASSERT_EQ(single.exit_code, 0) << single.err;
  ASSERT_EQ(multi.exit_code, 0) << multi.err;
  EXPECT_EQ(single.out, multi.out);
  // The damage shows: below the perfect score of present classes / 19.
  EXPECT_LT(nlohmann::json::parse(single.out)["iou_mean"].get<double>(),
            classesInGt().size() / 19.0);

  std::istringstream rows(readText(csv));
  std::string header, worst, line;
  std::getline(rows, header);
  EXPECT_EQ(header, "sequence,frame,pq,miou,pq_things,pq_stuff,worst_class,worst_class_pq");
  std::getline(rows, worst);
  EXPECT_EQ(worst.rfind("00,000001,", 0), 0u) << worst;  // the damaged scan ranks first
  int count = 1;
  while (std::getline(rows, line)) {
    ++count;
    EXPECT_NE(line.find(",1,1,1,1,"), std::string::npos) << line;  // the untouched scans
  }
  EXPECT_EQ(count, 3);
}

// Per scan sizes of the segments the perturbation below touches, counted here from the GT files.
struct RawClassSegments {
  int64_t road = 0, lane_marking = 0;  // 40|0 and 60|0
  uint32_t largest_car = 0;            // full label of the largest car (10) segment
  int64_t largest_car_points = 0;
  int64_t cars = 0;  // car segments (distinct full labels of learning class car)
};

RawClassSegments rawClassSegments(const LabelSchema& schema, const PanopticLabels& gt) {
  std::map<uint32_t, int64_t> sizes;
  for (uint32_t v : gt.values()) ++sizes[v];
  RawClassSegments s;
  for (const auto& [label, n] : sizes) {
    if (label == 40) s.road = n;
    if (label == 60) s.lane_marking = n;
    const int c = schema.toLearning(PanopticLabels::semanticOf(label));
    if (c < 0 || schema.learningName(c) != "car") continue;
    ++s.cars;
    if (PanopticLabels::semanticOf(label) == 10 && n > s.largest_car_points) {
      s.largest_car = label;
      s.largest_car_points = n;
    }
  }
  return s;
}

TEST(EvalCli, RawClassesSharingALearningClassAreSeparateSegmentsOnTheRealScans) {
  // The benchmark's segment id is the whole label: predicting lane-marking (60) as road (40)
  // merges two GT road segments into one predicted one, and predicting a quarter of a car as
  // moving-car (252) with the same instance bits splits it in two.
  LPS_REQUIRE_SHARED_DATA();
  auto schema = LabelSchema::load(defaultSchemaPath());
  ASSERT_TRUE(schema.isOk());
  test::TempDir dir;
  const fs::path predictions = makePredictions(dir);
  double road_iou_sum = 0.0, car_iou_sum = 0.0;
  int64_t cars = 0;
  int scans = 0;
  for (const char* frame : {"000000", "000001", "000002"}) {
    const fs::path file =
        predictions / "sequences" / "00" / "predictions" / (std::string(frame) + ".label");
    auto pred = readLabelFile(file.string());
    ASSERT_TRUE(pred.isOk());
    const RawClassSegments gt = rawClassSegments(*schema, *pred);  // still a copy of the GT
    ASSERT_GE(gt.lane_marking, 50) << frame;  // so the lone GT lane-marking segment is a FN
    ASSERT_GT(gt.road, gt.lane_marking) << frame;
    const int64_t moved = gt.largest_car_points / 4;
    ASSERT_GE(moved, 50) << frame;  // so the moving-car part is a FP
    int64_t left_to_move = moved;
    for (std::size_t i = 0; i < pred->size(); ++i) {
      const uint32_t v = pred->values()[i];
      if (v == 60) pred->set(i, 40, 0);
      if (v == gt.largest_car && left_to_move > 0) {
        pred->set(i, 252, PanopticLabels::instanceOf(v));
        --left_to_move;
      }
    }
    ASSERT_TRUE(writeLabelFile(file.string(), *pred).isOk());
    road_iou_sum += static_cast<double>(gt.road) / static_cast<double>(gt.road + gt.lane_marking);
    car_iou_sum += (gt.cars - 1) + static_cast<double>(gt.largest_car_points - moved) /
                                       static_cast<double>(gt.largest_car_points);
    cars += gt.cars;
    ++scans;
  }

  const CommandResult r = runLps(dir, evalArgs(predictions) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const nlohmann::json& road = j["classes"]["road"];
  EXPECT_EQ(road["tp"], scans);
  EXPECT_EQ(road["fn"], scans);
  EXPECT_EQ(road["fp"], 0);
  const double road_sq = road_iou_sum / scans, road_rq = scans / (scans + 0.5 * scans);
  EXPECT_NEAR(road["sq"].get<double>(), road_sq, 1e-12);
  EXPECT_NEAR(road["pq"].get<double>(), road_sq * road_rq, 1e-12);
  EXPECT_EQ(road["iou"].get<double>(), 1.0);  // lane-marking is road to the semantics

  const nlohmann::json& car = j["classes"]["car"];
  EXPECT_EQ(car["tp"], cars);
  EXPECT_EQ(car["fp"], scans);
  EXPECT_EQ(car["fn"], 0);
  const double car_sq = car_iou_sum / cars, car_rq = cars / (cars + 0.5 * scans);
  EXPECT_NEAR(car["sq"].get<double>(), car_sq, 1e-12);
  EXPECT_NEAR(car["pq"].get<double>(), car_sq * car_rq, 1e-12);

  // The GT moving-motorcyclists (255) match themselves; every other present class scores 1.
  const std::set<std::string> present = classesInGt();
  ASSERT_TRUE(present.count("motorcyclist"));
  EXPECT_EQ(j["classes"]["motorcyclist"]["pq"].get<double>(), 1.0);
  const double pq_mean = (present.size() - 2 + road_sq * road_rq + car_sq * car_rq) / 19.0;
  EXPECT_NEAR(j["pq_mean"].get<double>(), pq_mean, 1e-12);
  EXPECT_DOUBLE_EQ(j["iou_mean"].get<double>(), present.size() / 19.0);
}

TEST(EvalCli, PrintsAPercentTable) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  const CommandResult r = runLps(dir, evalArgs(makePredictions(dir)));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("car"), std::string::npos);
  EXPECT_NE(r.out.find("100.0"), std::string::npos);
  EXPECT_NE(r.out.find("PQ-dagger"), std::string::npos);
  EXPECT_NE(r.out.find("(absent)"), std::string::npos);  // e.g. bicycle is not in these scans
}

TEST(EvalCli, MissingPredictionFileIsBadInput) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  const fs::path predictions = makePredictions(dir);
  fs::remove(predictions / "sequences" / "00" / "predictions" / "000002.label");
  const CommandResult r = runLps(dir, evalArgs(predictions));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("000002.label"), std::string::npos) << r.err;
}

TEST(EvalCli, FileCountMismatchIsBadInput) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  const fs::path predictions = makePredictions(dir);
  fs::copy_file(predictions / "sequences" / "00" / "predictions" / "000002.label",
                predictions / "sequences" / "00" / "predictions" / "000003.label");
  const CommandResult r = runLps(dir, evalArgs(predictions));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("4 prediction files for 3"), std::string::npos) << r.err;
}

TEST(EvalCli, LabelCountMismatchIsBadInput) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  const fs::path predictions = makePredictions(dir);
  const fs::path one = predictions / "sequences" / "00" / "predictions" / "000000.label";
  fs::resize_file(one, fs::file_size(one) - 4);
  const CommandResult r = runLps(dir, evalArgs(predictions));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("000000.label"), std::string::npos) << r.err;
}

TEST(EvalCli, UnknownIdsAreCountedAndWarned) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  const fs::path predictions = makePredictions(dir);
  const fs::path one = predictions / "sequences" / "00" / "predictions" / "000000.label";
  auto labels = readLabelFile(one.string());
  ASSERT_TRUE(labels.isOk());
  for (std::size_t i = 0; i < 123; ++i) labels->set(i, 999, 0);
  ASSERT_TRUE(writeLabelFile(one.string(), *labels).isOk());
  const CommandResult r = runLps(dir, evalArgs(predictions) + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("123 points with raw id 999"), std::string::npos) << r.err;
}

TEST(EvalCli, BorderIouOfGroundTruthAgainstItselfIsOne) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  const CommandResult r = runLps(dir, evalArgs(makePredictions(dir)) + " --json --border-iou");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("border_iou"));
  EXPECT_EQ(j["border_iou"]["mean"].get<double>(), 1.0);
  EXPECT_EQ(j["border_iou"]["car"].get<double>(), 1.0);
}

}  // namespace
}  // namespace lps
