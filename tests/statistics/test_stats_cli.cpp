// `lps stats` end to end: the built binary on hand-made datasets in a temporary folder.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "tests/statistics/HandMadeScans.h"
#include "tests/support/RunCommand.h"

namespace lps {
namespace {
namespace fs = std::filesystem;

test::CommandResult runStats(const std::string& args) {
  return test::runCommand("'" + test::lpsBinary() + "' stats " + args);
}

std::set<std::string> keysOf(const nlohmann::json& j) {
  std::set<std::string> keys;
  for (const auto& item : j.items()) keys.insert(item.key());
  return keys;
}

// The JSON keys README documents.
const std::set<std::string> kTopKeys = {"dataset",
                                        "sequences",
                                        "scans",
                                        "scans_without_labels",
                                        "points",
                                        "points_per_scan",
                                        "zero_remission_share",
                                        "non_finite_points",
                                        "unknown_label_points",
                                        "clamped_values",
                                        "rows",
                                        "columns",
                                        "row_return_rate",
                                        "classes",
                                        "quantile_bins"};
const std::set<std::string> kDistributionKeys = {"count", "mean", "p10", "p50", "p90"};
const std::set<std::string> kStuffKeys = {"learning_id", "thing",     "points", "share",
                                          "range",       "remission", "height"};

TEST(StatsCli, JsonHasTheDocumentedKeysAndTheHandWorkedFigures) {
  test::TempDir dir;
  test::writeDataset(dir.path(), "00", test::handWorkedScans());
  const auto r = runStats("'" + dir.path() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(keysOf(j), kTopKeys);
  EXPECT_EQ(keysOf(j["points_per_scan"]), kDistributionKeys);
  EXPECT_EQ(keysOf(j["quantile_bins"]),
            (std::set<std::string>{"range_m", "height_m", "remission"}));
  EXPECT_EQ(j["scans"], 2);
  EXPECT_EQ(j["points"], 11);
  EXPECT_EQ(j["rows"], 64);
  EXPECT_EQ(j["columns"], 2048);
  EXPECT_EQ(j["unknown_label_points"], 1);
  EXPECT_DOUBLE_EQ(j["zero_remission_share"].get<double>(), 3.0 / 11.0);
  EXPECT_DOUBLE_EQ(j["row_return_rate"][0].get<double>(), 5.0 / 4096.0);
  ASSERT_EQ(j["classes"].size(), 20u);
  std::set<std::string> thing_keys = kStuffKeys;
  thing_keys.insert({"instances", "instances_per_scan", "points_per_instance"});
  for (const auto& [name, c] : j["classes"].items()) {
    EXPECT_EQ(keysOf(c), c["thing"].get<bool>() ? thing_keys : kStuffKeys) << name;
    EXPECT_EQ(keysOf(c["range"]), kDistributionKeys) << name;
  }
  const auto& car = j["classes"]["car"];
  EXPECT_DOUBLE_EQ(car["share"].get<double>(), 4.0 / 11.0);
  EXPECT_NEAR(car["range"]["p90"].get<double>(), 10.0, 1e-9);
  EXPECT_EQ(car["instances"], 3);
  EXPECT_DOUBLE_EQ(car["instances_per_scan"]["mean"].get<double>(), 1.5);
  EXPECT_TRUE(j["classes"]["sidewalk"]["range"]["mean"].is_null());  // no points: no figure
}

TEST(StatsCli, CompareReportsDifferencesPerFigureAndWritesThePlot) {
  test::TempDir dir;
  const auto scans = test::handWorkedScans();
  test::writeDataset(dir.file("a"), "00", scans);
  test::writeDataset(dir.file("b"), "00", {scans[1]});
  const std::string plot = dir.file("stats.png");
  const auto r = runStats("'" + dir.file("a") + "' --compare '" + dir.file("b") +
                          "' --json --plot '" + plot + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(keysOf(j), (std::set<std::string>{"dataset", "other", "differences"}));
  EXPECT_EQ(j["dataset"]["points"], 11);
  EXPECT_EQ(j["other"]["points"], 2);
  const auto& car = j["differences"]["classes.car.share"];
  EXPECT_EQ(keysOf(car), (std::set<std::string>{"dataset", "other", "absolute", "relative"}));
  EXPECT_DOUBLE_EQ(car["absolute"].get<double>(), 4.0 / 11.0 - 0.5);
  EXPECT_DOUBLE_EQ(car["relative"].get<double>(), (4.0 / 11.0 - 0.5) / 0.5);
  EXPECT_TRUE(j["differences"]["scans"]["relative"].is_null());
  EXPECT_DOUBLE_EQ(j["differences"]["points"]["absolute"].get<double>(), 9.0);

  const cv::Mat image = cv::imread(plot, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty()) << plot;
  EXPECT_GT(image.cols, image.rows);

  // The text table shows both datasets and the difference columns.
  const auto text = runStats("'" + dir.file("a") + "' --compare '" + dir.file("b") + "'");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  for (const char* needle : {"share %", "other", "diff", "rel", "car", "36.36", "50.00", "-13.64",
                             "-27.3%", "instances per scan", "return rate"}) {
    EXPECT_NE(text.out.find(needle), std::string::npos) << needle << "\n" << text.out;
  }
}

TEST(StatsCli, SequencesAndMaxScansSelectScans) {
  test::TempDir dir;
  const auto scans = test::handWorkedScans();
  test::writeDataset(dir.path(), "00", {scans[0], scans[1], scans[0]});
  test::writeDataset(dir.path(), "01", {scans[1]});
  auto r = runStats("'" + dir.path() + "' --sequences 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["points"], 2);
  r = runStats("'" + dir.path() + "' --sequences 00 --max-scans 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["scans"], 2);
  EXPECT_EQ(nlohmann::json::parse(r.out)["points"], 9 + 2);  // scans 0 and 1 of 3
}

TEST(StatsCli, BadInputExitsWithTwoAndSaysWhichFile) {
  test::TempDir dir;
  auto r = runStats("'" + dir.file("missing") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;

  auto scans = test::handWorkedScans();
  scans[0].labels.pop_back();
  test::writeDataset(dir.file("broken"), "00", scans);
  r = runStats("'" + dir.file("broken") + "' --plot '" + dir.file("broken.png") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir.file("broken.png")));
  EXPECT_NE(r.err.find("labels/000000.label"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());

  test::writeDataset(dir.file("good"), "00", test::handWorkedScans());
  r = runStats("'" + dir.file("good") + "' --compare '" + dir.file("broken") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("000000.label"), std::string::npos) << r.err;
  r = runStats("'" + dir.file("good") + "' --sequences 07");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("07"), std::string::npos) << r.err;
  r = runStats("'" + dir.file("good") + "' --max-scans 0");
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace lps
