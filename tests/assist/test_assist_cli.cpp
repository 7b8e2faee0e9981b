// `lps ground` and `lps cluster` end to end on the real labelled scans: the documented JSON keys,
// the masks and cluster files that --out writes, and the same figures for one scan as the
// library gives.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "model/assist/GroundSegmentation.h"
#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "tests/support/RunCommand.h"

namespace lps {
namespace {

std::string kitti() { return test::sharedData("semantickitti"); }
std::string scan0() { return kitti() + "/sequences/00/velodyne/000000.bin"; }

TEST(GroundCli, ScoresTheDatasetAndWritesMasks) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir out;
  const auto r = test::runCommand("'" + test::lpsBinary() + "' ground '" + kitti() +
                                  "' --sequences 00 --json --out '" + out.path() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"scans", "points", "ground_points", "ms_per_scan", "scored_scans", "precision", "recall",
        "f1", "true_positives", "false_positives", "false_negatives", "unlabelled_false_positives",
        "precision_without_unlabelled", "f1_without_unlabelled"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["scans"], 3);
  EXPECT_EQ(j["scored_scans"], 3);
  EXPECT_GT(j["f1"].get<double>(), 0.97);
  EXPECT_GE(j["f1_without_unlabelled"].get<double>(), j["f1"].get<double>());
  EXPECT_LE(j["unlabelled_false_positives"].get<uint64_t>(), j["false_positives"].get<uint64_t>());

  auto scan = readPointCloud(scan0());
  ASSERT_TRUE(scan) << scan.message();
  auto mask = readLabelFile(out.file("sequences/00/ground/000000.label"), scan->size());
  ASSERT_TRUE(mask) << mask.message();
  const GroundSegmentation g = segmentGround(*scan);
  for (std::size_t i = 0; i < scan->size(); ++i) {
    ASSERT_EQ(mask->raw(i), g.is_ground[i] ? 49u : 0u) << "point " << i;
  }
}

TEST(GroundCli, OneScanFindsItsLabelsAndABadPathIsBadInput) {
  LPS_REQUIRE_SHARED_DATA();
  const auto r = test::runCommand("'" + test::lpsBinary() + "' ground '" + scan0() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["scored_scans"], 1);
  const auto bad = test::runCommand("'" + test::lpsBinary() + "' ground /nonexistent --json");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("/nonexistent"), std::string::npos) << bad.err;
}

TEST(ClusterCli, ReportsThingRecallAndWritesInstanceIds) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir out;
  const auto r = test::runCommand("'" + test::lpsBinary() + "' cluster '" + kitti() +
                                  "' --json --out '" + out.path() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"scans", "clusters", "clusters_per_scan", "ms_per_scan", "scored_scans", "thing_recall",
        "instances", "recovered", "over_segmented", "under_segmented", "classes"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  ASSERT_TRUE(j["classes"].contains("car"));
  EXPECT_GE(j["classes"]["car"]["thing_recall"].get<double>(), 0.8);
  auto ids = readLabelFile(out.file("sequences/00/clusters/000001.label"));
  ASSERT_TRUE(ids) << ids.message();
  uint32_t largest = 0;
  for (uint32_t v : ids->values()) {
    EXPECT_EQ(PanopticLabels::semanticOf(v), 0u);
    largest = std::max(largest, PanopticLabels::instanceOf(v));
  }
  EXPECT_GT(largest, 10u);
  // per_scan lists each cluster's size by id: the file holds the same.
  const auto& scan1 = j["per_scan"][1];
  EXPECT_EQ(scan1["frame"], "000001");
  ASSERT_EQ(scan1["clusters"].get<uint32_t>(), largest);
  std::vector<uint32_t> counted(largest, 0);
  for (uint32_t v : ids->values()) {
    if (PanopticLabels::instanceOf(v)) ++counted[PanopticLabels::instanceOf(v) - 1];
  }
  EXPECT_EQ(scan1["cluster_points"].get<std::vector<uint32_t>>(), counted);
}

}  // namespace
}  // namespace lps
