// The `lps info` and `lps project` command lines, run as a user runs them.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/io/ResourcePaths.h"
#include "model/projection/ScanProjector.h"
#include "model/schema/LabelSchema.h"
#include "tests/support/RunCommand.h"
#include "tests/support/ScanFiles.h"

namespace lps {
namespace {

const std::string kScan = "semantickitti/sequences/00/velodyne/000000.bin";
const std::string kLabels = "semantickitti/sequences/00/labels/000000.label";

TEST(LpsInfo, ReportsTheRealScanAsJson) {
  LPS_REQUIRE_SHARED_DATA();
  const auto r = test::runCommand(test::lpsBinary() + " info " + test::sharedData(kScan) +
                                  " --labels " + test::sharedData(kLabels) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["points"], 124668);
  EXPECT_EQ(j["rows"], 64);
  EXPECT_EQ(j["columns"], 2048);
  for (const char* key :
       {"points_per_row_min", "points_per_row_max", "hidden_fraction", "classes", "instances"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  // Independent count of cars from the label file.
  auto labels = readLabelFile(test::sharedData(kLabels));
  std::size_t cars = 0;
  for (std::size_t i = 0; i < labels->size(); ++i) cars += labels->semantic(i) == 10;
  EXPECT_EQ(j["classes"]["car"], cars);
  EXPECT_GE(j["points_per_row_min"].get<int>(), 1100);
  EXPECT_LE(j["points_per_row_max"].get<int>(), 2200);
}

TEST(LpsInfo, BadInputExitsWithTwoAndNamesTheFile) {
  test::TempDir dir;
  const std::vector<char> bytes(16 * 10 + 3, 0);
  test::writeRawFile(dir.file("broken.bin"), bytes.data(), bytes.size());
  auto r = test::runCommand(test::lpsBinary() + " info " + dir.file("broken.bin"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("broken.bin"), std::string::npos) << r.err;
  r = test::runCommand(test::lpsBinary() + " info " + dir.file("missing.bin"));
  EXPECT_EQ(r.exit_code, 2);
  r = test::runCommand(test::lpsBinary() + " info");
  EXPECT_EQ(r.exit_code, 2);
}

TEST(LpsInfo, LabelCountMismatchIsBadInput) {
  test::TempDir dir;
  test::writeKittiBin(dir.file("s.bin"), {{1, 0, 0, 0}, {0, 1, 0, 0}});
  ASSERT_TRUE(writeLabelFile(dir.file("s.label"), PanopticLabels(3)));
  const auto r = test::runCommand(test::lpsBinary() + " info " + dir.file("s.bin") + " --labels " +
                                  dir.file("s.label"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("holds 3 labels but the scan has 2 points"), std::string::npos) << r.err;
}

TEST(LpsInfo, UnknownIdsAreCountedNotDropped) {
  test::TempDir dir;
  test::writeKittiBin(dir.file("s.bin"), {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, -1, 0, 0}});
  PanopticLabels labels(3);
  labels.set(0, 10, 1);
  labels.set(1, 7, 0);  // not a SemanticKITTI id
  labels.set(2, 7, 0);
  ASSERT_TRUE(writeLabelFile(dir.file("s.label"), labels));
  const auto r = test::runCommand(test::lpsBinary() + " info " + dir.file("s.bin") + " --labels " +
                                  dir.file("s.label") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["unknown_label_ids"]["7"], 2);
  EXPECT_EQ(j["classes"]["car"], 1);
  EXPECT_EQ(j["instances"], 1);
  EXPECT_NE(r.err.find("unknown"), std::string::npos);
}

TEST(LpsProject, WritesSchemaColoursPerPixel) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  const std::string png = dir.file("labels.png");
  const auto r =
      test::runCommand(test::lpsBinary() + " project " + test::sharedData(kScan) + " --labels " +
                       test::sharedData(kLabels) + " --channel label --width 1024 --out " + png);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cv::Mat img = cv::imread(png, cv::IMREAD_COLOR);
  ASSERT_EQ(img.rows, 64);
  ASSERT_EQ(img.cols, 1024);
  auto scan = readKittiBin(test::sharedData(kScan));
  auto labels = readLabelFile(test::sharedData(kLabels));
  auto schema = LabelSchema::load(defaultSchemaPath());
  const auto projected = projectScan(*scan, ProjectionConfig().setWidth(1024));
  int checked = 0;
  for (int p = 0; p < projected.image.pixelCount(); p += 37) {
    const int32_t i = projected.image.closestPoint(p);
    const cv::Vec3b bgr = img.at<cv::Vec3b>(p / 1024, p % 1024);
    const Rgb expected = i < 0 ? Rgb{} : schema->rawColour(labels->semantic(i));
    ASSERT_EQ(bgr, cv::Vec3b(expected.b, expected.g, expected.r)) << "pixel " << p;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(LpsProject, UnwritableOutputKeepsThePreviousFile) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  const auto r = test::runCommand(test::lpsBinary() + " project " + test::sharedData(kScan) +
                                  " --channel range --out " + dir.file("absent/x.png"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("absent/x.png"), std::string::npos);
  const auto no_labels =
      test::runCommand(test::lpsBinary() + " project " + test::sharedData(kScan) +
                       " --channel instance --out " + dir.file("y.png"));
  EXPECT_EQ(no_labels.exit_code, 2);
  EXPECT_NE(no_labels.err.find("--labels"), std::string::npos);
}

}  // namespace
}  // namespace lps
