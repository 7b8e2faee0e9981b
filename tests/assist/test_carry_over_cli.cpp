// `lps propagate` and `lps interactive-eval` end to end on the real run: the documented JSON
// keys, the labels --out writes equal the library's carry-over by the sequence's poses, and a
// scan that is not there is bad input.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "model/assist/LabelCarryOver.h"
#include "model/io/LabelFile.h"
#include "model/io/SemanticKittiDataset.h"
#include "tests/support/RunCommand.h"

namespace lps {
namespace {

std::string run() { return test::sharedData("semantickitti_seq00_run"); }

TEST(PropagateCli, CarriesByPosesAndWritesTheLibrarysLabels) {
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir out;
  const auto r =
      test::runCommand("'" + test::lpsBinary() + "' propagate --dataset '" + run() +
                       "' --from 00/000000 --to 00/000001 --json --out '" + out.path() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["targets"].size(), 1u);
  const auto& t = j["targets"][0];
  for (const char* key :
       {"scan", "registration", "carried_points", "carried_share", "moving_points",
        "moved_instances", "carry_ms", "accuracy", "miou", "miou_static", "class_iou"}) {
    EXPECT_TRUE(t.contains(key)) << key;
  }
  EXPECT_EQ(t["registration"], "poses");
  EXPECT_GT(t["accuracy"].get<double>(), 0.95);

  auto dataset = SemanticKittiDataset::open(run());
  ASSERT_TRUE(dataset) << dataset.message();
  const SequenceInfo* seq = dataset->sequence("00");
  ASSERT_NE(seq, nullptr);
  auto source = SemanticKittiDataset::loadScan(seq->scans[0]);
  auto target = SemanticKittiDataset::loadScan(seq->scans[1]);
  ASSERT_TRUE(source && target);
  auto labels = SemanticKittiDataset::loadLabels(seq->scans[0], source->size());
  auto poses = dataset->lidarPoses("00");
  ASSERT_TRUE(labels && poses);
  auto m = sourceToTargetFromPoses(*poses, 0, 1);
  ASSERT_TRUE(m) << m.message();
  const CarriedLabels expected = carryLabels(*source, *labels, *target, *m);
  auto written = readLabelFile(out.file("sequences/00/labels/000001.label"), target->size());
  ASSERT_TRUE(written) << written.message();
  EXPECT_EQ(*written, expected.labels);
  EXPECT_EQ(t["carried_points"].get<std::size_t>(), expected.carried_points);
}

TEST(PropagateCli, AMissingScanIsBadInput) {
  LPS_REQUIRE_SHARED_DATA();
  const auto r = test::runCommand("'" + test::lpsBinary() + "' propagate --dataset '" + run() +
                                  "' --from 00/999999 --to 00/000001 --json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("999999"), std::string::npos) << r.err;
}

TEST(InteractiveEvalCli, PrintsTheDocumentedKeys) {
  LPS_REQUIRE_SHARED_DATA();
  const auto r = test::runCommand("'" + test::lpsBinary() + "' interactive-eval --dataset '" +
                                  test::sharedData("semantickitti") +
                                  "' --sequences 00 --max-clicks 5 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"iou_at_1", "iou_at_3", "iou_at_5", "noc_80", "noc_85", "noc_90",
                          "instances", "classes", "ms_per_click", "scans"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["scans"], 3);
  EXPECT_EQ(j["instances"], 33);  // 30 cars and 3 motorcyclists with >= 50 points
  EXPECT_TRUE(j["classes"].contains("car"));
  EXPECT_LE(j["noc_90"].get<double>(), 5.0);
  // The goals, which the ground prior once missed (0.848 after 5 clicks when the road in
  // front of the cars joined them; README, click-to-segment). The clicks before the 5th are the
  // same with --max-clicks 5 as with 20.
  EXPECT_GE(j["iou_at_5"].get<double>(), 0.85);
  EXPECT_LE(j["classes"]["car"]["noc_85"].get<double>(), 3.0);
}

}  // namespace
}  // namespace lps
