// StatisticsComparison: dataset - other per figure, relative differences for shares only.

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "model/io/ResourcePaths.h"
#include "model/statistics/StatisticsComparison.h"
#include "tests/statistics/HandMadeScans.h"

namespace lps {
namespace {

DatasetStatistics measure(const std::vector<test::LabelledScan>& scans) {
  static const LabelSchema schema = *LabelSchema::load(defaultSchemaPath());
  DatasetStatisticsAccumulator acc(schema);
  for (const auto& s : scans) EXPECT_TRUE(acc.addScan(s.scan(), s.panoptic()).isOk());
  return acc.finish();
}

TEST(StatisticsComparison, DifferencesOfHandWorkedDatasets) {
  const auto scans = test::handWorkedScans();
  const DatasetStatistics a = measure(scans);       // 11 points, car 4, road 3
  const DatasetStatistics b = measure({scans[1]});  // 2 points, car 1, road 1
  const StatisticsComparison cmp(a, b);

  const FigureDifference car = cmp.at("classes.car.share");
  EXPECT_DOUBLE_EQ(car.value, 4.0 / 11.0);
  EXPECT_DOUBLE_EQ(car.other, 0.5);
  EXPECT_DOUBLE_EQ(car.absolute, 4.0 / 11.0 - 0.5);
  EXPECT_DOUBLE_EQ(car.relative, (4.0 / 11.0 - 0.5) / 0.5);
  EXPECT_TRUE(car.share);

  const FigureDifference scans_figure = cmp.at("scans");
  EXPECT_EQ(scans_figure.value, 2.0);
  EXPECT_EQ(scans_figure.other, 1.0);
  EXPECT_EQ(scans_figure.absolute, 1.0);
  EXPECT_TRUE(std::isnan(scans_figure.relative));  // not a share

  // Car ranges: 5, 6, 10, 7 against 7 alone.
  EXPECT_NEAR(cmp.at("classes.car.range.mean").absolute, 0.0, 1e-5);
  EXPECT_NEAR(cmp.at("classes.car.range.p90").absolute, 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(cmp.at("classes.car.instances_per_scan.mean").absolute, 1.5 - 1.0);
  // Person is absent from b: its share's relative difference divides by 0 and is NaN.
  const FigureDifference person = cmp.at("classes.person.share");
  EXPECT_DOUBLE_EQ(person.absolute, 1.0 / 11.0);
  EXPECT_TRUE(std::isnan(person.relative));
  // Row 0: 5 of 4096 pixels against 2 of 2048.
  const FigureDifference row0 = cmp.at("row_return_rate.0");
  EXPECT_DOUBLE_EQ(row0.absolute, 5.0 / 4096 - 2.0 / 2048);
  EXPECT_DOUBLE_EQ(row0.relative, (5.0 / 4096 - 2.0 / 2048) / (2.0 / 2048));
  EXPECT_DOUBLE_EQ(cmp.at("zero_remission_share").other, 0.0);

  EXPECT_TRUE(std::isnan(cmp.at("no.such.figure").value));
}

TEST(StatisticsComparison, KeysAreUniqueAndCoverBothSides) {
  const auto scans = test::handWorkedScans();
  DatasetStatistics a = measure(scans);
  DatasetStatistics b = measure({scans[1]});
  b.row_return_rate.resize(32);  // as if measured with a 32-row projection
  const StatisticsComparison cmp(a, b);
  std::set<std::string> keys;
  for (const FigureDifference& d : cmp.differences())
    EXPECT_TRUE(keys.insert(d.key).second) << d.key;
  // Totals 7, per class 2 + 12 (+ 9 for the 8 thing classes), 64 rows.
  EXPECT_EQ(keys.size(), 7u + 20u * 14u + 8u * 9u + 64u);
  const FigureDifference row40 = cmp.at("row_return_rate.40");
  EXPECT_EQ(row40.value, 0.0);
  EXPECT_TRUE(std::isnan(row40.other));
  EXPECT_TRUE(std::isnan(row40.absolute));
  // The flat keys of one dataset are its comparison's keys.
  std::set<std::string> flat;
  for (const Figure& f : flattenFigures(a)) flat.insert(f.key);
  EXPECT_EQ(flat, keys);
}

}  // namespace
}  // namespace lps
