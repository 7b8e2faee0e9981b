// measureDataset on hand-made datasets written to a temporary folder.

#include <gtest/gtest.h>

#include <filesystem>

#include "model/io/ResourcePaths.h"
#include "model/statistics/DatasetMeasurement.h"
#include "tests/statistics/HandMadeScans.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {
namespace fs = std::filesystem;

LabelSchema semanticKitti() { return *LabelSchema::load(defaultSchemaPath()); }

TEST(DatasetMeasurement, FiguresFromDiskEqualThoseOfTheScansInMemory) {
  const LabelSchema schema = semanticKitti();
  test::TempDir dir;
  const auto scans = test::handWorkedScans();
  test::writeDataset(dir.path(), "00", scans);
  auto m = measureDataset(dir.path(), schema);
  ASSERT_TRUE(m) << m.message();
  DatasetStatisticsAccumulator acc(schema);
  for (const auto& s : scans) ASSERT_TRUE(acc.addScan(s.scan(), s.panoptic()).isOk());
  const DatasetStatistics expected = acc.finish();
  const DatasetStatistics& got = m->statistics;
  EXPECT_EQ(got.scans, 2u);
  EXPECT_EQ(got.sequences, std::vector<std::string>{"00"});
  EXPECT_EQ(got.dataset, dir.path());
  EXPECT_EQ(got.points, expected.points);
  EXPECT_EQ(got.row_return_rate, expected.row_return_rate);
  ASSERT_EQ(got.classes.size(), expected.classes.size());
  for (std::size_t c = 0; c < got.classes.size(); ++c) {
    EXPECT_EQ(got.classes[c].points, expected.classes[c].points);
    if (expected.classes[c].points == 0) continue;
    EXPECT_EQ(got.classes[c].range.p50, expected.classes[c].range.p50) << got.classes[c].name;
    EXPECT_EQ(got.classes[c].remission.mean, expected.classes[c].remission.mean);
  }
  EXPECT_EQ(m->scans_without_labels, 0u);
}

TEST(DatasetMeasurement, SkipsScansWithoutLabelsAndSelectsSequences) {
  const LabelSchema schema = semanticKitti();
  test::TempDir dir;
  const auto scans = test::handWorkedScans();
  test::writeDataset(dir.path(), "00", scans);
  test::writeDataset(dir.path(), "01", {scans[1]});
  fs::remove(fs::path(dir.path()) / "sequences/00/labels/000001.label");
  auto m = measureDataset(dir.path(), schema);
  ASSERT_TRUE(m) << m.message();
  EXPECT_EQ(m->scans_without_labels, 1u);
  EXPECT_EQ(m->statistics.scans, 2u);  // 00/000000 and 01/000000
  EXPECT_EQ(m->statistics.points, 9u + 2u);
  auto only = measureDataset(dir.path(), schema, DatasetMeasurementOptions().setSequences({"01"}));
  ASSERT_TRUE(only) << only.message();
  EXPECT_EQ(only->statistics.points, 2u);
  EXPECT_EQ(only->statistics.sequences, std::vector<std::string>{"01"});
}

TEST(DatasetMeasurement, MaxScansTakesEvenlySpacedScans) {
  EXPECT_EQ(evenlySpacedScans(10, 3), (std::vector<std::size_t>{0, 3, 6}));
  EXPECT_EQ(evenlySpacedScans(4, 0), (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(evenlySpacedScans(2, 5), (std::vector<std::size_t>{0, 1}));
  const LabelSchema schema = semanticKitti();
  test::TempDir dir;
  const auto scans = test::handWorkedScans();
  test::writeDataset(dir.path(), "00", {scans[1], scans[0], scans[1], scans[0]});
  auto m = measureDataset(dir.path(), schema, DatasetMeasurementOptions().maxScans(2));
  ASSERT_TRUE(m) << m.message();
  EXPECT_EQ(m->statistics.scans, 2u);
  EXPECT_EQ(m->statistics.points, 4u);  // scans 0 and 2: two points each
}

TEST(DatasetMeasurement, BadInputNamesTheProblem) {
  const LabelSchema schema = semanticKitti();
  test::TempDir dir;
  auto missing = measureDataset(dir.file("nowhere"), schema);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().kind, ErrorKind::kBadInput);
  EXPECT_NE(missing.message().find("nowhere"), std::string::npos) << missing.message();

  auto scans = test::handWorkedScans();
  scans[1].labels.push_back(0);  // 3 labels for 2 points
  test::writeDataset(dir.path(), "00", scans);
  auto mismatch = measureDataset(dir.path(), schema);
  ASSERT_FALSE(mismatch);
  EXPECT_EQ(mismatch.error().kind, ErrorKind::kBadInput);
  EXPECT_NE(mismatch.message().find("labels/000001.label"), std::string::npos)
      << mismatch.message();

  test::TempDir unlabelled;
  test::writeDataset(unlabelled.path(), "00", test::handWorkedScans());
  fs::remove_all(fs::path(unlabelled.path()) / "sequences/00/labels");
  auto none = measureDataset(unlabelled.path(), schema);
  ASSERT_FALSE(none);
  EXPECT_NE(none.message().find("labels"), std::string::npos) << none.message();
}

}  // namespace
}  // namespace lps
