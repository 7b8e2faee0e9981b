// `lps stats` figures of the three labelled real scans (../shared/data) against a brute count.

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/io/ResourcePaths.h"
#include "model/statistics/DatasetMeasurement.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {
namespace fs = std::filesystem;

TEST(StatisticsRealData, ClassSharesEqualABruteForceCount) {
  LPS_REQUIRE_SHARED_DATA();
  const LabelSchema schema = *LabelSchema::load(defaultSchemaPath());
  const std::string root = test::sharedData("semantickitti");
  auto m = measureDataset(root, schema, DatasetMeasurementOptions().setSequences({"00"}));
  ASSERT_TRUE(m) << m.message();
  const DatasetStatistics& s = m->statistics;

  std::map<int, std::size_t> counts;
  std::size_t total = 0, scans = 0;
  std::set<uint32_t> cars;  // (scan, instance) of car points
  const fs::path labels = fs::path(root) / "sequences/00/labels";
  for (const auto& entry : fs::directory_iterator(labels)) {
    auto l = readLabelFile(entry.path().string());
    ASSERT_TRUE(l) << l.message();
    ++scans;
    for (std::size_t i = 0; i < l->size(); ++i) {
      const int c = schema.toLearning(l->semantic(i));
      ++counts[c < 0 ? 0 : c];
      if (c == 1 && l->instance(i) != 0) cars.insert(scans << 16 | l->instance(i));
    }
    total += l->size();
  }
  ASSERT_EQ(scans, 3u);
  EXPECT_EQ(s.scans, 3u);
  EXPECT_EQ(s.points, total);
  EXPECT_EQ(s.points, 124668u + 124605u + 124478u);  // SOURCES.md
  for (const ClassStatistics& c : s.classes) {
    EXPECT_EQ(c.points, counts[c.learning_id]) << c.name;
    EXPECT_DOUBLE_EQ(c.share, static_cast<double>(counts[c.learning_id]) / total) << c.name;
  }
  ASSERT_EQ(s.classes[1].name, "car");
  EXPECT_EQ(s.classes[1].instances, cars.size());
  EXPECT_DOUBLE_EQ(s.classes[1].instances_per_scan.mean, cars.size() / 3.0);
  // Every real row returns: 64 rows found, each with most of its 2048 pixels set.
  ASSERT_EQ(s.row_return_rate.size(), 64u);
  for (double rate : s.row_return_rate) {
    EXPECT_GT(rate, 0.2);
    EXPECT_LE(rate, 1.0);
  }
}

}  // namespace
}  // namespace lps
