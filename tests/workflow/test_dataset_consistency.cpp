// checkDataset on a hand-made sequence with poses (planted problems of every sequence kind and a
// mismatching label file), and on the real SemanticKITTI scans of sequence 00.

#include <gtest/gtest.h>

#include <map>

#include "model/workflow/DatasetConsistency.h"
#include "tests/support/KittiSchema.h"
#include "tests/support/TestData.h"
#include "tests/workflow/DatasetFiles.h"

namespace lps {
namespace {

std::vector<test::SequenceFrame> plantedSequence() {
  std::vector<test::SequenceFrame> frames(5);
  frames[0].scan = test::wallAndCar(0.0, test::kCarId, 5);
  frames[1].scan = test::wallAndCar(1.0, test::kCarId, 5);
  frames[1].with_labels = false;  // skipped; frame 2 is compared with frame 0
  frames[1].x = 1.0;
  frames[2].scan = test::wallAndCar(1.5, test::kPersonId, 5);  // class change of id 5
  frames[2].x = 1.5;
  // Flicker: the first 32 wall points (world x = 0.05 and 0.15: one voxel column) become
  // vegetation.
  std::vector<uint32_t> flipped(32);
  for (uint32_t p = 0; p < 32; ++p) flipped[p] = p;
  frames[2].scan.relabel(flipped, PanopticLabels::compose(test::kVegetationId, 0));
  frames[3].scan = test::wallAndCar(2.0, test::kPersonId, 5);
  frames[3].x = 2.0;
  frames[3].extra_labels = 3;
  frames[4].scan = test::wallAndCar(2.0, test::kPersonId, 5);
  frames[4].x = 2.0;
  return frames;
}

TEST(DatasetConsistency, FindsTheSequenceProblemsPlantedInAHandMadeSequence) {
  test::TempDir dir;
  test::writeSequence(dir.path(), "04", plantedSequence());
  auto dataset = SemanticKittiDataset::open(dir.path());
  ASSERT_TRUE(dataset.isOk()) << dataset.message();
  std::vector<std::string> visited;
  auto report = checkDataset(*dataset, test::kittiSchema(), {},
                             [&](const ScanEntry& e) { visited.push_back(scanName(e)); });
  ASSERT_TRUE(report.isOk()) << report.message();
  EXPECT_EQ(visited,
            (std::vector<std::string>{"04/000000", "04/000002", "04/000003", "04/000004"}));
  EXPECT_EQ(report->scans_checked, 4u);
  EXPECT_EQ(report->scans_without_labels, 1u);
  EXPECT_TRUE(report->sequences_without_poses.empty());
  std::vector<std::pair<std::string, ProblemKind>> found;
  for (const auto& p : report->problems) found.emplace_back(p.scan, p.kind);
  // Frame 4 follows the mismatching frame 3, so it is compared with frame 2: no change there.
  EXPECT_EQ(found, (std::vector<std::pair<std::string, ProblemKind>>{
                       {"04/000002", ProblemKind::kInstanceClassChange},
                       {"04/000002", ProblemKind::kClassFlicker},
                       {"04/000003", ProblemKind::kPointCountMismatch},
                       {"04/000004", ProblemKind::kClassFlicker}}));
  EXPECT_EQ(report->problems[1].points.size(), 32u);
  EXPECT_EQ(report->problems[1].other_semantic, test::kBuildingId);
  // Frame 4 is clean building again where frame 2 had vegetation.
  EXPECT_EQ(report->problems[3].semantic, test::kBuildingId);
  EXPECT_EQ(report->problems[3].other_semantic, test::kVegetationId);
}

TEST(DatasetConsistency, WithoutPosesThereIsNoFlickerButStillClassChanges) {
  test::TempDir dir;
  test::writeSequence(dir.path(), "04", plantedSequence(), /*with_poses=*/false);
  auto dataset = SemanticKittiDataset::open(dir.path());
  ASSERT_TRUE(dataset.isOk()) << dataset.message();
  auto report = checkDataset(*dataset, test::kittiSchema());
  ASSERT_TRUE(report.isOk()) << report.message();
  EXPECT_EQ(report->sequences_without_poses, std::vector<std::string>{"04"});
  ASSERT_EQ(report->problems.size(), 2u);
  EXPECT_EQ(report->problems[0].kind, ProblemKind::kInstanceClassChange);
  EXPECT_EQ(report->problems[1].kind, ProblemKind::kPointCountMismatch);
}

// Measuring on the validation scans is fine (HELPERS.md); the counts go to README.
TEST(DatasetConsistency, RealScansOfSequence00) {
  LPS_REQUIRE_SHARED_DATA();
  const std::string root = test::sharedData("semantickitti_seq00_run");
  if (!std::filesystem::exists(root + "/sequences/00/poses.txt"))
    GTEST_SKIP() << "no real sequence with poses at " << root;
  auto dataset = SemanticKittiDataset::open(root);
  ASSERT_TRUE(dataset.isOk()) << dataset.message();
  auto report = checkDataset(*dataset, test::kittiSchema());
  ASSERT_TRUE(report.isOk()) << report.message();
  EXPECT_EQ(report->scans_checked, 3u);
  std::map<std::string, std::size_t> counts, points;
  for (const auto& p : report->problems) {
    ++counts[problemKindName(p.kind)];
    points[problemKindName(p.kind)] += p.points.size();
  }
  for (const auto& [kind, n] : counts)
    std::cout << kind << ": " << n << " problems, " << points[kind] << " points\n";
  // Real ground truth: every file matches its scan and every raw id is in the schema.
  EXPECT_EQ(counts.count("point_count_mismatch"), 0u);
  EXPECT_EQ(counts.count("unknown_label"), 0u);
}

}  // namespace
}  // namespace lps
