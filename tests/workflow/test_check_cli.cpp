// `lps check` end to end: the built binary on hand-made datasets in a temporary folder.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "tests/support/RunCommand.h"
#include "tests/workflow/DatasetFiles.h"

namespace lps {
namespace {

test::CommandResult runCheck(const std::string& args) {
  return test::runCommand("'" + test::lpsBinary() + "' check " + args);
}

std::set<std::string> keysOf(const nlohmann::json& j) {
  std::set<std::string> keys;
  for (const auto& item : j.items()) keys.insert(item.key());
  return keys;
}

const std::set<std::string> kKinds = {
    "thing_without_instance", "stuff_with_instance",  "instance_multiple_classes",
    "instance_split",         "small_instance",       "isolated_points",
    "unlabelled_share",       "point_count_mismatch", "unknown_label",
    "instance_class_change",  "class_flicker"};

TEST(CheckCli, CleanDatasetExitsZeroWithAllCountsZero) {
  test::TempDir dir;
  test::writeSequence(dir.path(), "00", {{test::cleanScene()}, {test::cleanScene()}});
  const auto r = runCheck("'" + dir.path() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(keysOf(j),
            (std::set<std::string>{"dataset", "scans_checked", "scans_without_labels",
                                   "sequences_without_poses", "thresholds", "counts", "problems"}));
  EXPECT_EQ(j["scans_checked"], 2);
  EXPECT_TRUE(j["problems"].empty());
  EXPECT_EQ(keysOf(j["counts"]), kKinds);
  for (const auto& [kind, n] : j["counts"].items()) EXPECT_EQ(n, 0) << kind;
  EXPECT_EQ(j["thresholds"]["split_distance_m"], 1.5);
}

TEST(CheckCli, PlantedProblemsAsJsonObjectsAndExitOne) {
  test::TempDir dir;
  test::PlantedScan small = test::cleanScene();
  const auto tiny =
      small.addGrid(10.f, 10.f, -1.5f, 2, 2, 2, 0.1f, PanopticLabels::compose(test::kPersonId, 3));
  test::PlantedScan unknown = test::cleanScene();
  unknown.relabel({41, 42}, 999);
  test::writeSequence(dir.path(), "03", {{test::cleanScene()}, {small}, {unknown}});
  const auto r = runCheck("'" + dir.path() + "' --json");
  ASSERT_EQ(r.exit_code, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["problems"].size(), 2u) << r.out;
  const auto& p = j["problems"][0];
  EXPECT_EQ(keysOf(p),
            (std::set<std::string>{"scan", "kind", "points", "instance", "class", "class_name",
                                   "other_class", "detail", "point_indices"}));
  EXPECT_EQ(p["scan"], "03/000001");
  EXPECT_EQ(p["kind"], "small_instance");
  EXPECT_EQ(p["points"], 8);
  EXPECT_EQ(p["instance"], 3);
  EXPECT_EQ(p["class"], 30);
  EXPECT_EQ(p["class_name"], "person");
  EXPECT_EQ(p["point_indices"].get<std::vector<uint32_t>>(), tiny);
  EXPECT_EQ(j["problems"][1]["kind"], "unknown_label");
  EXPECT_EQ(j["problems"][1]["class"], 999);
  EXPECT_TRUE(j["problems"][1]["class_name"].is_null());
  EXPECT_EQ(j["counts"]["small_instance"], 1);

  // The threshold moves the verdict.
  const auto lower = runCheck("'" + dir.path() + "' --sequences 03 --min-instance-points 8");
  EXPECT_EQ(lower.exit_code, 1) << lower.err;
  EXPECT_EQ(lower.out.find("small_instance"), std::string::npos) << lower.out;
  EXPECT_NE(lower.out.find("03/000002  unknown_label  2 points"), std::string::npos) << lower.out;
  EXPECT_NE(lower.out.find("3 scans checked, 1 problems"), std::string::npos) << lower.out;
}

TEST(CheckCli, SequenceKindsAndAMismatchingLabelFile) {
  test::TempDir dir;
  std::vector<test::SequenceFrame> frames(3);
  frames[0].scan = test::wallAndCar(0.0, test::kCarId, 5);
  frames[1].scan = test::wallAndCar(1.0, test::kPersonId, 5);
  frames[1].x = 1.0;
  frames[2].scan = test::wallAndCar(1.0, test::kPersonId, 5);
  frames[2].x = 1.0;
  frames[2].extra_labels = 1;
  test::writeSequence(dir.path(), "07", frames);
  const auto r = runCheck("'" + dir.path() + "' --json");
  ASSERT_EQ(r.exit_code, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  std::vector<std::string> kinds;
  for (const auto& p : j["problems"])
    kinds.push_back(p["scan"].get<std::string>() + " " + p["kind"].get<std::string>());
  EXPECT_EQ(kinds, (std::vector<std::string>{"07/000001 instance_class_change",
                                             "07/000002 point_count_mismatch"}));
  EXPECT_EQ(j["problems"][0]["other_class"], 10);
}

TEST(CheckCli, BadInputExitsTwo) {
  test::TempDir dir;
  EXPECT_EQ(runCheck("'" + dir.file("missing") + "'").exit_code, 2);
  test::writeSequence(dir.path(), "00", {{test::cleanScene()}});
  EXPECT_EQ(runCheck("'" + dir.path() + "' --max-unlabelled-share 2").exit_code, 2);
  EXPECT_EQ(runCheck("'" + dir.path() + "' --split-distance 0").exit_code, 2);
  const auto help = runCheck("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--flicker-voxel"), std::string::npos);
  EXPECT_NE(help.out.find("1.5"), std::string::npos) << help.out;  // defaults are shown
}

}  // namespace
}  // namespace lps
