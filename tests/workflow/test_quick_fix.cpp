// Quick fixes: each one removes its problem from a re-check, is one undo step, and undoing it
// restores the labels exactly. Also the sequence checks of one scan against the one before it.

#include <gtest/gtest.h>

#include <memory>

#include "model/workflow/DatasetConsistency.h"
#include "model/workflow/QuickFix.h"
#include "model/workflow/ScanConsistency.h"
#include "tests/support/KittiSchema.h"
#include "tests/support/TestData.h"
#include "tests/workflow/DatasetFiles.h"

namespace lps {
namespace {

using test::PlantedScan;

AnnotationDocument documentOf(const PlantedScan& s, const test::TempDir& dir) {
  auto doc = AnnotationDocument::create(std::make_shared<const Scan>(s.scan), s.labels,
                                        test::kittiSchema(), dir.file("000000.label"));
  EXPECT_TRUE(doc.isOk()) << doc.message();
  return std::move(doc.value());
}

std::vector<ConsistencyProblem> check(const AnnotationDocument& doc) {
  return checkScanLabels(doc.scan(), doc.labels(), doc.schema());
}

// Applies the fix of the only problem and checks that the scan is clean, and that one undo
// brings the problem back.
// `fixed`, when given, receives the labels after the fix.
void fixTheOnlyProblem(const PlantedScan& s, ProblemKind kind, const std::string& fix_name,
                       PanopticLabels* fixed = nullptr) {
  test::TempDir dir;
  AnnotationDocument doc = documentOf(s, dir);
  const auto before = check(doc);
  ASSERT_EQ(before.size(), 1u);
  ASSERT_EQ(before[0].kind, kind);
  const auto fix = quickFixFor(doc, before[0]);
  ASSERT_TRUE(fix.has_value());
  EXPECT_EQ(fix->name, fix_name);
  const Status applied = fix->apply(doc);
  ASSERT_TRUE(applied.isOk()) << applied.message();
  EXPECT_TRUE(check(doc).empty()) << check(doc)[0].detail;
  EXPECT_EQ(doc.history().size(), 1u);
  if (fixed) *fixed = doc.labels();
  ASSERT_TRUE(doc.undo());
  EXPECT_EQ(doc.labels(), s.labels);
}

TEST(QuickFix, ThingPointsTouchingAnInstanceJoinIt) {
  PlantedScan s = test::cleanScene();
  s.addGrid(1.0f, 0.5f, -1.5f, 1, 2, 2, 0.1f, test::kCarId);  // beside car 1
  fixTheOnlyProblem(s, ProblemKind::kThingWithoutInstance, "Add the points to car 1");
}

TEST(QuickFix, ThingPointsAloneBecomeANewInstance) {
  PlantedScan s = test::cleanScene();
  // Person 3 takes the id the car class would pick next: the new car must not share it.
  s.addGrid(20.f, 20.f, -1.5f, 3, 3, 2, 0.1f, PanopticLabels::compose(test::kPersonId, 3));
  const auto stray = s.addGrid(10.f, 10.f, -1.5f, 3, 3, 2, 0.1f, test::kCarId);
  PanopticLabels fixed;
  fixTheOnlyProblem(s, ProblemKind::kThingWithoutInstance, "Give the points a new instance",
                    &fixed);
  for (uint32_t p : stray) EXPECT_EQ(fixed.raw(p), PanopticLabels::compose(test::kCarId, 4));
}

TEST(QuickFix, StuffPointsLoseTheirInstanceId) {
  PlantedScan s = test::cleanScene();
  s.relabel({41, 42, 43, 81, 82, 83}, PanopticLabels::compose(test::kRoadId, 5));
  fixTheOnlyProblem(s, ProblemKind::kStuffWithInstance, "Clear the instance id");
}

TEST(QuickFix, AStrayLabelIsDropped) {
  PlantedScan s = test::cleanScene();
  s.relabel({820}, PanopticLabels::compose(test::kVegetationId, 0));
  fixTheOnlyProblem(s, ProblemKind::kIsolatedPoints, "Drop the stray label");
}

TEST(QuickFix, ASmallPieceBesideAnInstanceIsMergedIntoIt) {
  PlantedScan s = test::cleanScene();
  s.addGrid(1.0f, 0.5f, -1.5f, 1, 2, 2, 0.1f, PanopticLabels::compose(test::kCarId, 9));
  fixTheOnlyProblem(s, ProblemKind::kSmallInstance, "Merge into car 1");
  // Far from every car, a small instance has no obvious fix.
  PlantedScan far = test::cleanScene();
  far.addGrid(10.f, 10.f, -1.5f, 2, 2, 2, 0.1f, PanopticLabels::compose(test::kCarId, 9));
  test::TempDir dir;
  const AnnotationDocument doc = documentOf(far, dir);
  EXPECT_FALSE(quickFixFor(doc, check(doc).at(0)).has_value());
}

TEST(QuickFix, DistantPiecesBecomeInstancesOfTheirOwn) {
  PlantedScan s = test::cleanScene();
  s.addGrid(20.f, 20.f, -1.5f, 3, 3, 2, 0.1f, PanopticLabels::compose(test::kPersonId, 3));
  const auto near =
      s.addGrid(10.f, 0.f, -1.5f, 3, 2, 2, 0.1f, PanopticLabels::compose(test::kCarId, 1));
  const auto far =
      s.addGrid(20.f, 0.f, -1.5f, 3, 2, 2, 0.1f, PanopticLabels::compose(test::kCarId, 1));
  PanopticLabels fixed;
  fixTheOnlyProblem(s, ProblemKind::kInstanceSplit,
                    "Make the distant pieces instances of their own", &fixed);
  // Ids 4 and 5: person 3 holds the id the car class alone would have given.
  for (uint32_t p : near) EXPECT_EQ(fixed.instance(p), 4u);
  for (uint32_t p : far) EXPECT_EQ(fixed.instance(p), 5u);
  EXPECT_EQ(fixed.instance(1800), 1u);  // the largest piece keeps its id
}

TEST(QuickFix, NoneWhereAPersonMustJudge) {
  PlantedScan s = test::cleanScene();
  s.relabel({1800, 1801, 1802}, PanopticLabels::compose(test::kMovingCarId, 1));
  test::TempDir dir;
  const AnnotationDocument doc = documentOf(s, dir);
  const auto found = check(doc);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].kind, ProblemKind::kInstanceMultipleClasses);
  EXPECT_FALSE(quickFixFor(doc, found[0]).has_value());
}

TEST(CheckAgainstPreviousScan, ComparesWithTheLabelledScanBefore) {
  test::TempDir dir;
  std::vector<test::SequenceFrame> frames(3);
  frames[0].scan = test::wallAndCar(0.0, test::kCarId, 5);
  frames[1].scan = test::wallAndCar(0.5, test::kCarId, 5);
  frames[1].x = 0.5;
  frames[1].with_labels = false;
  frames[2].scan = test::wallAndCar(1.0, test::kPersonId, 5);
  frames[2].x = 1.0;
  test::writeSequence(dir.path(), "02", frames);
  auto dataset = SemanticKittiDataset::open(dir.path());
  ASSERT_TRUE(dataset.isOk()) << dataset.message();
  const ScanEntry& entry = dataset->sequences()[0].scans[2];
  PanopticLabels edited = frames[2].scan.labels;
  for (uint32_t p = 0; p < 32; ++p) edited.set(p, test::kVegetationId, 0);  // one voxel column
  auto found =
      checkAgainstPreviousScan(*dataset, entry, frames[2].scan.scan, edited, test::kittiSchema());
  ASSERT_TRUE(found.isOk()) << found.message();
  ASSERT_EQ(found->size(), 2u);
  EXPECT_EQ((*found)[0].kind, ProblemKind::kInstanceClassChange);
  EXPECT_EQ((*found)[1].kind, ProblemKind::kClassFlicker);
  EXPECT_EQ((*found)[1].points.size(), 32u);
  // The first scan has none before it.
  const ScanEntry& first = dataset->sequences()[0].scans[0];
  auto none = checkAgainstPreviousScan(*dataset, first, frames[0].scan.scan, frames[0].scan.labels,
                                       test::kittiSchema());
  ASSERT_TRUE(none.isOk());
  EXPECT_TRUE(none->empty());
}

}  // namespace
}  // namespace lps
