// nuScenes through the `lps` command line: info/project on a 32-beam keyframe, panoptic ground
// truth from boxes, evaluation with the nuScenes schema, and the challenge export.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/nuscenes/NuScenesSchema.h"
#include "model/nuscenes/PanopticNpz.h"
#include "tests/nuscenes/NuScenesTestData.h"
#include "tests/support/RunCommand.h"
#include "tests/support/ScanFiles.h"

namespace lps {
namespace {
namespace fs = std::filesystem;

// Points per ring index, read straight from the 20-byte records.
std::map<int, int> ringHistogram(const std::string& path) {
  const std::string bytes = test::readWholeFileForTest(path);
  std::map<int, int> rings;
  for (std::size_t off = 0; off + 20 <= bytes.size(); off += 20) {
    float ring = 0.f;
    std::memcpy(&ring, bytes.data() + off + 16, sizeof(float));
    ++rings[static_cast<int>(ring)];
  }
  return rings;
}

TEST(NuScenesCli, InfoReports32RowsForAKeyframe) {
  LPS_REQUIRE_SHARED_DATA();
  const auto rings = ringHistogram(test::nuScenesKeyframe());
  ASSERT_EQ(rings.size(), 32u);
  int least = 1 << 30, most = 0;
  for (const auto& [ring, count] : rings) {
    least = std::min(least, count);
    most = std::max(most, count);
  }
  const auto r =
      test::runCommand(test::lpsBinary() + " info '" + test::nuScenesKeyframe() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["points"], 34400);
  EXPECT_EQ(j["rows"], 32);
  EXPECT_EQ(j["points_per_row_min"], least);
  EXPECT_EQ(j["points_per_row_max"], most);

  // Without the .pcd.bin suffix the format has to be named.
  test::TempDir dir;
  fs::copy_file(test::nuScenesKeyframe(), dir.file("keyframe.bin"));
  const auto named = test::runCommand(test::lpsBinary() + " info " + dir.file("keyframe.bin") +
                                      " --format nuscenes --json");
  ASSERT_EQ(named.exit_code, 0) << named.err;
  EXPECT_EQ(nlohmann::json::parse(named.out)["rows"], 32);
}

TEST(NuScenesCli, ProjectWritesA32RowRangeImage) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  const std::string png = dir.file("range.png");
  const auto r = test::runCommand(test::lpsBinary() + " project '" + test::nuScenesKeyframe() +
                                  "' --width 1024 --out " + png);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cv::Mat img = cv::imread(png, cv::IMREAD_COLOR);
  EXPECT_EQ(img.rows, 32);
  EXPECT_EQ(img.cols, 1024);
}

// Boxes of 2 cm around points 21 and 39 (cars in the lidarseg) and 0 (road), as JSON.
std::string boxesAroundSamplePoints(const Scan& scan) {
  nlohmann::json boxes = nlohmann::json::array();
  for (int i : {21, 39, 0}) {
    const LidarPoint& p = scan.points[static_cast<std::size_t>(i)];
    boxes.push_back({{"token", "box" + std::to_string(i)},
                     {"class", i == 0 ? "vehicle.car" : "17"},
                     {"center", {p.x, p.y, p.z}},
                     {"size", {0.02, 0.02, 0.02}},
                     {"yaw", 0.3}});
  }
  return boxes.dump(1);
}

struct SampleLayout {
  test::TempDir dir;
  std::string boxes, gt_label, pred_label;
};

std::string samplePanopticCommand(const std::string& boxes, const std::string& out,
                                  const std::string& extra = "") {
  return test::lpsBinary() + " nuscenes-panoptic --scan '" + test::nuScenesLabelledSample() +
         "' --lidarseg " + test::nuScenesLabelledSampleLidarseg() + " --boxes " + boxes +
         " --out " + out + extra;
}

TEST(NuScenesCli, PanopticFromBoxesOnTheLabelledSample) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  auto scan = readPointCloud(test::nuScenesLabelledSample());
  ASSERT_TRUE(scan) << scan.message();
  const std::string boxes = dir.file("boxes.json");
  const std::string json = boxesAroundSamplePoints(*scan);
  test::writeRawFile(boxes, json.data(), json.size());
  const std::string bytes = test::readWholeFileForTest(test::nuScenesLabelledSampleLidarseg());

  // With the paper's minimum of 15 points both one-point cars are dropped.
  auto r = test::runCommand(samplePanopticCommand(boxes, dir.file("gt_panoptic.npz")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("instances: 0\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("instances dropped (< 15 points): 2\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("points in a box of another class: 1\n"), std::string::npos) << r.out;
  auto dropped = readPanopticNpz(dir.file("gt_panoptic.npz"), 40);
  ASSERT_TRUE(dropped) << dropped.message();
  for (std::size_t i = 0; i < 40; ++i) {
    EXPECT_EQ(dropped->raw(i), PanopticLabels::compose(static_cast<uint8_t>(bytes[i]), 0));
  }

  // With a minimum of 1 they are instances 1 and 2 in box order; .label output alike.
  r = test::runCommand(
      samplePanopticCommand(boxes, dir.file("gt_panoptic.npz"), " --min-points 1"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::runCommand(samplePanopticCommand(boxes, dir.file("gt.label"), " --min-points 1"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto npz = readPanopticNpz(dir.file("gt_panoptic.npz"), 40);
  auto label = readLabelFile(dir.file("gt.label"), 40);
  ASSERT_TRUE(npz) << npz.message();
  ASSERT_TRUE(label) << label.message();
  for (std::size_t i = 0; i < 40; ++i) {
    const uint32_t instance = i == 21 ? 1 : i == 39 ? 2 : 0;
    EXPECT_EQ(npz->raw(i), PanopticLabels::compose(static_cast<uint8_t>(bytes[i]), instance)) << i;
  }
  EXPECT_EQ(*npz, *label);

  // An existing Panoptic nuScenes .npz converts to the .label the benchmark layout needs.
  r = test::runCommand(test::lpsBinary() + " nuscenes-panoptic --scan '" +
                       test::nuScenesLabelledSample() + "' --panoptic " +
                       dir.file("gt_panoptic.npz") + " --out " + dir.file("converted.label"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto converted = readLabelFile(dir.file("converted.label"), 40);
  ASSERT_TRUE(converted) << converted.message();
  EXPECT_EQ(*converted, *npz);

  // Bad input: exit 2, the file named.
  const auto bad = test::runCommand(test::lpsBinary() + " nuscenes-panoptic --scan '" +
                                    test::nuScenesKeyframe() + "' --lidarseg " +
                                    test::nuScenesLabelledSampleLidarseg() + " --boxes " + boxes +
                                    " --out " + dir.file("x_panoptic.npz"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("but the scan has 34400 points"), std::string::npos) << bad.err;
  const auto suffix = test::runCommand(samplePanopticCommand(boxes, dir.file("x.txt")));
  EXPECT_EQ(suffix.exit_code, 2);
  const auto no_boxes = test::runCommand(
      test::lpsBinary() + " nuscenes-panoptic --scan '" + test::nuScenesLabelledSample() +
      "' --lidarseg " + test::nuScenesLabelledSampleLidarseg() + " --out " + dir.file("y.npz"));
  EXPECT_EQ(no_boxes.exit_code, 2);
  EXPECT_NE(no_boxes.err.find("needs --lidarseg and --boxes"), std::string::npos) << no_boxes.err;
}

void writeLabels(const fs::path& path, const PanopticLabels& labels) {
  fs::create_directories(path.parent_path());
  ASSERT_TRUE(writeLabelFile(path.string(), labels));
}

// GT from the boxes (min 1 point, so the two cars are instances 1 and 2) in the benchmark
// layout, and a prediction that merges both cars into one instance.
struct EvalLayout {
  test::TempDir dir;
  PanopticLabels gt, pred;
  std::string dataset() const { return dir.file("dataset"); }
  std::string predictions() const { return dir.file("predictions"); }
};

void buildEvalLayout(EvalLayout& e) {
  auto scan = readPointCloud(test::nuScenesLabelledSample());
  ASSERT_TRUE(scan);
  const std::string boxes = e.dir.file("boxes.json");
  const std::string json = boxesAroundSamplePoints(*scan);
  test::writeRawFile(boxes, json.data(), json.size());
  const fs::path gt_path = fs::path(e.dataset()) / "sequences" / "0523" / "labels" / "tok.label";
  fs::create_directories(gt_path.parent_path());
  const auto r =
      test::runCommand(samplePanopticCommand(boxes, gt_path.string(), " --min-points 1"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto gt = readLabelFile(gt_path.string());
  ASSERT_TRUE(gt);
  e.gt = *gt;
  e.pred = *gt;
  e.pred.set(39, 17, 1);
  writeLabels(fs::path(e.predictions()) / "sequences" / "0523" / "predictions" / "tok.label",
              e.pred);
}

TEST(NuScenesCli, EvalWithTheNuScenesSchemaAndMinimum15) {
  LPS_REQUIRE_SHARED_DATA();
  EvalLayout e;
  buildEvalLayout(e);
  const std::string base = test::lpsBinary() + " eval --dataset " + e.dataset() +
                           " --predictions " + e.predictions() + " --schema " +
                           nuScenesSchemaPath() + " --json";
  auto r = test::runCommand(base + " --min-points 15");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  // Hand count: the merged prediction overlaps each one-point car with IoU 1/2 (not > 0.5), so
  // no TP; every segment is below 15 points, so no FP or FN either.
  const auto& car = j["classes"]["vehicle.car"];
  EXPECT_EQ(car["tp"], 0);
  EXPECT_EQ(car["fp"], 0);
  EXPECT_EQ(car["fn"], 0);
  // Stuff present in the sample is predicted exactly: one TP each.
  for (const char* stuff : {"flat.driveable_surface", "static.manmade"}) {
    EXPECT_EQ(j["classes"][stuff]["tp"], 1) << stuff;
    EXPECT_DOUBLE_EQ(j["classes"][stuff]["pq"].get<double>(), 1.0) << stuff;
  }
  r = test::runCommand(base + " --min-points 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["classes"]["vehicle.car"]["fn"], 2);
  EXPECT_EQ(j["classes"]["vehicle.car"]["fp"], 1);
}

TEST(NuScenesCli, ExportWritesChallengeNpzPerScan) {
  LPS_REQUIRE_SHARED_DATA();
  EvalLayout e;
  buildEvalLayout(e);
  // A second scene whose car instance 4 must again be numbered 1.
  PanopticLabels other(3);
  other.set(0, 17, 4);
  other.set(1, 2, 9);
  other.set(2, 26, 0);
  writeLabels(fs::path(e.predictions()) / "sequences" / "0524" / "predictions" / "tok2.label",
              other);
  const std::string out = e.dir.file("results");
  auto r = test::runCommand(test::lpsBinary() + " nuscenes-export --predictions " +
                            e.predictions() + " --out " + out + " --split val");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // General class -> challenge value, worked from the challenge's class table.
  const std::map<uint32_t, uint16_t> stuff = {
      {24, 11000}, {27, 14000}, {28, 15000}, {30, 16000}, {31, 0}};
  auto first = readPanopticNpz(out + "/panoptic/val/tok_panoptic.npz", 40);
  ASSERT_TRUE(first) << first.message();
  auto values = encodeNuScenesPanoptic(*first);
  ASSERT_TRUE(values);
  for (std::size_t i = 0; i < 40; ++i) {
    const uint32_t cls = e.pred.semantic(i);
    const uint16_t expected = cls == 17 ? 4001 : stuff.at(cls);  // both cars: one instance
    EXPECT_EQ((*values)[i], expected) << "point " << i;
  }
  auto second = readPanopticNpz(out + "/panoptic/val/tok2_panoptic.npz", 3);
  ASSERT_TRUE(second) << second.message();
  auto second_values = encodeNuScenesPanoptic(*second);
  EXPECT_EQ(*second_values, (std::vector<uint16_t>{4001, 7001, 13000}));
  std::ifstream meta_in(out + "/val/submission.json");
  const auto meta = nlohmann::json::parse(meta_in);
  EXPECT_EQ(meta["meta"]["task"], "segmentation");
  EXPECT_EQ(meta["meta"]["use_lidar"], true);
  EXPECT_EQ(meta["meta"]["use_camera"], false);

  // The challenge folder is flat: a frame name used by two scenes is refused.
  writeLabels(fs::path(e.predictions()) / "sequences" / "0525" / "predictions" / "tok.label",
              other);
  r = test::runCommand(test::lpsBinary() + " nuscenes-export --predictions " + e.predictions() +
                       " --out " + e.dir.file("results2"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("occurs twice"), std::string::npos) << r.err;
  r = test::runCommand(test::lpsBinary() + " nuscenes-export --predictions " +
                       e.dir.file("absent") + " --out " + e.dir.file("results3"));
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace lps
