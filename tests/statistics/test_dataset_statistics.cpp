// Every figure of DatasetStatistics against hand-worked values and a brute-force computation.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <stdexcept>

#include "model/io/ResourcePaths.h"
#include "model/statistics/DatasetStatistics.h"
#include "tests/statistics/HandMadeScans.h"

namespace lps {
namespace {

LabelSchema semanticKitti() {
  auto schema = LabelSchema::load(defaultSchemaPath());
  EXPECT_TRUE(schema) << schema.message();
  return *schema;
}

const ClassStatistics& byName(const DatasetStatistics& s, const std::string& name) {
  for (const ClassStatistics& c : s.classes) {
    if (c.name == name) return c;
  }
  throw std::runtime_error("no class " + name);
}

DatasetStatistics measure(const LabelSchema& schema, const std::vector<test::LabelledScan>& scans) {
  DatasetStatisticsAccumulator acc(schema);
  for (const auto& s : scans) EXPECT_TRUE(acc.addScan(s.scan(), s.panoptic()).isOk());
  return acc.finish();
}

void expectDistribution(const Distribution& d, std::uint64_t count, double mean, double p10,
                        double p50, double p90, double tolerance, const std::string& what) {
  EXPECT_EQ(d.count, count) << what;
  EXPECT_NEAR(d.mean, mean, 1e-5) << what;
  EXPECT_NEAR(d.p10, p10, tolerance) << what;
  EXPECT_NEAR(d.p50, p50, tolerance) << what;
  EXPECT_NEAR(d.p90, p90, tolerance) << what;
}

TEST(DatasetStatistics, HandWorkedTotalsSharesAndRows) {
  const LabelSchema schema = semanticKitti();
  const DatasetStatistics s = measure(schema, test::handWorkedScans());
  EXPECT_EQ(s.scans, 2u);
  EXPECT_EQ(s.points, 11u);
  expectDistribution(s.points_per_scan, 2, 5.5, 2, 2, 9, 0.0, "points per scan");
  EXPECT_DOUBLE_EQ(s.zero_remission_share, 3.0 / 11.0);
  EXPECT_EQ(s.unknown_label_points, 1u);
  EXPECT_EQ(s.non_finite_points, 0u);
  EXPECT_EQ(s.clamped_values, 0u);

  ASSERT_EQ(s.classes.size(), 20u);  // unlabeled + the 19 benchmark classes
  EXPECT_DOUBLE_EQ(byName(s, "car").share, 4.0 / 11.0);
  EXPECT_DOUBLE_EQ(byName(s, "road").share, 3.0 / 11.0);
  EXPECT_DOUBLE_EQ(byName(s, "person").share, 1.0 / 11.0);
  EXPECT_DOUBLE_EQ(byName(s, "building").share, 1.0 / 11.0);
  EXPECT_DOUBLE_EQ(byName(s, "unlabeled").share, 2.0 / 11.0);
  double total = 0.0;
  for (const ClassStatistics& c : s.classes) total += c.share;
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_EQ(byName(s, "sidewalk").points, 0u);
  EXPECT_TRUE(std::isnan(byName(s, "sidewalk").range.mean));

  // Occupied pixels per row over two scans of 2048 columns: 3 + 2, 4, 1, then none.
  EXPECT_EQ(s.rows, 64);
  EXPECT_EQ(s.columns, 2048);
  ASSERT_EQ(s.row_return_rate.size(), 64u);
  EXPECT_DOUBLE_EQ(s.row_return_rate[0], 5.0 / 4096.0);
  EXPECT_DOUBLE_EQ(s.row_return_rate[1], 4.0 / 4096.0);
  EXPECT_DOUBLE_EQ(s.row_return_rate[2], 1.0 / 4096.0);
  for (int r = 3; r < 64; ++r) EXPECT_EQ(s.row_return_rate[r], 0.0) << r;
}

TEST(DatasetStatistics, HandWorkedPointFiguresPerClass) {
  const LabelSchema schema = semanticKitti();
  const DatasetStatistics s = measure(schema, test::handWorkedScans());
  // Nearest rank among n: p10 -> ceil(0.1 n), p50 -> ceil(0.5 n), p90 -> ceil(0.9 n).
  const ClassStatistics& car = byName(s, "car");  // ranges 5, 6, 10 (moving), 7
  expectDistribution(car.range, 4, 7.0, 5.0, 6.0, 10.0, 1e-9, "car range");
  expectDistribution(car.remission, 4, 1.4 / 4, 0.0, 0.3, 0.6, 1e-9, "car remission");
  expectDistribution(car.height, 4, -4.7 / 4, -1.5, -1.2, -1.0, 1e-9, "car height");
  const ClassStatistics& road = byName(s, "road");
  expectDistribution(road.range, 3, 29.0 / 3, 8.0, 9.0, 12.0, 1e-9, "road range");
  expectDistribution(road.remission, 3, 0.55 / 3, 0.1, 0.2, 0.25, 1e-9, "road remission");
  expectDistribution(road.height, 3, -5.13 / 3, -1.73, -1.7, -1.7, 1e-9, "road height");
  const ClassStatistics& unlabelled = byName(s, "unlabeled");  // id 0 and unknown id 999
  expectDistribution(unlabelled.range, 2, 9.0, 3.0, 3.0, 15.0, 1e-9, "unlabeled range");
}

TEST(DatasetStatistics, HandWorkedInstances) {
  const LabelSchema schema = semanticKitti();
  const DatasetStatistics s = measure(schema, test::handWorkedScans());
  // Car: scan 0 has instance 1 (2 points) and moving instance 2 (1 point), scan 1 instance 7.
  const ClassStatistics& car = byName(s, "car");
  EXPECT_TRUE(car.thing);
  EXPECT_EQ(car.instances, 3u);
  expectDistribution(car.instances_per_scan, 2, 1.5, 1, 1, 2, 0.0, "car instances per scan");
  expectDistribution(car.points_per_instance, 3, 4.0 / 3, 1, 1, 2, 0.0, "car points/instance");
  const ClassStatistics& person = byName(s, "person");
  EXPECT_EQ(person.instances, 1u);
  expectDistribution(person.instances_per_scan, 2, 0.5, 0, 0, 1, 0.0, "person per scan");
  expectDistribution(person.points_per_instance, 1, 1, 1, 1, 1, 0.0, "person points");
  // A thing class that never occurs: zero instances in each scan, no instance sizes.
  const ClassStatistics& bicycle = byName(s, "bicycle");
  expectDistribution(bicycle.instances_per_scan, 2, 0, 0, 0, 0, 0.0, "bicycle per scan");
  EXPECT_EQ(bicycle.points_per_instance.count, 0u);
  EXPECT_TRUE(std::isnan(bicycle.points_per_instance.mean));
  // Stuff classes carry no instance figures.
  EXPECT_FALSE(byName(s, "road").thing);
  EXPECT_EQ(byName(s, "road").instances_per_scan.count, 0u);
}

TEST(DatasetStatistics, NonFinitePointsCountInSharesButNotInPointFigures) {
  const LabelSchema schema = semanticKitti();
  std::vector<test::LabelledScan> scans = test::handWorkedScans();
  scans[1].points.push_back({std::nanf(""), 1.0f, 0.0f, 0.3f});
  scans[1].labels.push_back(test::kRoad);
  const DatasetStatistics s = measure(schema, scans);
  EXPECT_EQ(s.non_finite_points, 1u);
  EXPECT_EQ(s.points, 12u);
  EXPECT_DOUBLE_EQ(byName(s, "road").share, 4.0 / 12.0);
  EXPECT_EQ(byName(s, "road").range.count, 3u);
  EXPECT_NEAR(byName(s, "road").range.mean, 29.0 / 3, 1e-5);
  EXPECT_DOUBLE_EQ(s.row_return_rate[0], 5.0 / 4096.0);  // no pixel for it either
}

TEST(DatasetStatistics, LabelCountMismatchIsBadInput) {
  const LabelSchema schema = semanticKitti();
  DatasetStatisticsAccumulator acc(schema);
  test::LabelledScan s = test::handWorkedScans()[0];
  s.labels.pop_back();
  Scan scan = s.scan();
  scan.source_path = "scan.bin";
  const Status added = acc.addScan(scan, s.panoptic());
  ASSERT_FALSE(added);
  EXPECT_EQ(added.error().kind, ErrorKind::kBadInput);
  EXPECT_NE(added.message().find("scan.bin"), std::string::npos) << added.message();
}

// ---- Brute force on random scans -----------------------------------------------------------

// The nearest-rank quantile, computed directly.
double bruteQuantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const std::size_t rank =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(q * v.size() - 1e-9)));
  return v[rank - 1];
}

struct GeneratedPoint {
  int row;
  int column;
};

// Points on `rows` rows at the centres of chosen columns, in KITTI order (yaw rising within a
// row). Column c covers yaw phi with c = floor(0.5 (1 - phi / pi) 2048); every row holds columns
// 1000 (yaw ~4 degrees) and 1050 (yaw ~355 degrees) so that the unfolding sees its start and end.
test::LabelledScan randomScan(std::mt19937& rng, int rows, std::vector<GeneratedPoint>& where) {
  const std::vector<uint32_t> classes = {0, 10, 252, 11, 30, 254, 40, 48, 50, 70, 72, 80, 81};
  std::uniform_int_distribution<int> column(0, 2047), pick(0, static_cast<int>(classes.size()) - 1),
      instance(0, 3), extra(0, 2);
  std::uniform_real_distribution<double> range(3.0, 80.0), height(-2.5, 1.5), rem(0.0, 1.0);
  test::LabelledScan scan;
  for (int r = 0; r < rows; ++r) {
    std::vector<int> columns = {1000, 1050};
    for (int k = 0; k < 40; ++k) columns.push_back(column(rng));
    // Yaw rises from 0 at column 1023.5 down to column 0, then from 2047 down to 1024.
    std::sort(columns.begin(), columns.end(), [](int a, int b) {
      const int ka = a < 1024 ? 1023 - a : 1024 + (2047 - a);
      const int kb = b < 1024 ? 1023 - b : 1024 + (2047 - b);
      return ka < kb;
    });
    for (int c : columns) {
      const int copies = 1 + extra(rng);  // some pixels hold several points
      for (int k = 0; k < copies; ++k) {
        const double phi = test::kPi * (1.0 - (2.0 * c + 1.0) / 2048.0);
        const double yaw = phi < 0 ? phi * 180.0 / test::kPi + 360.0 : phi * 180.0 / test::kPi;
        const uint32_t semantic = classes[pick(rng)];
        const float remission = extra(rng) == 0 ? 0.0f : static_cast<float>(rem(rng));
        test::add(scan, yaw, range(rng), height(rng), remission, semantic, instance(rng));
        where.push_back({r, c});
      }
    }
  }
  return scan;
}

TEST(DatasetStatistics, RandomScansMatchABruteForceComputation) {
  const LabelSchema schema = semanticKitti();
  std::mt19937 rng(7);
  std::vector<test::LabelledScan> scans;
  std::vector<std::vector<GeneratedPoint>> where(3);
  const int rows[] = {64, 10, 37};
  for (int i = 0; i < 3; ++i) scans.push_back(randomScan(rng, rows[i], where[i]));
  const DatasetStatistics s = measure(schema, scans);

  std::map<int, std::vector<double>> range, remission, height;
  std::map<int, std::size_t> points;
  std::map<int, std::vector<double>> per_scan, per_instance;
  std::size_t total = 0, zero = 0;
  std::vector<std::set<int>> pixels(64);
  for (std::size_t i = 0; i < scans.size(); ++i) {
    std::map<std::pair<int, uint32_t>, std::size_t> instances;
    for (std::size_t p = 0; p < scans[i].points.size(); ++p) {
      const LidarPoint& q = scans[i].points[p];
      const uint32_t raw = scans[i].labels[p];
      const int c = std::max(0, schema.toLearning(raw & 0xFFFF));
      ++points[c];
      ++total;
      zero += q.intensity == 0.0f;
      range[c].push_back(std::sqrt(double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z));
      remission[c].push_back(q.intensity);
      height[c].push_back(q.z);
      if (schema.isThing(c) && (raw >> 16) != 0) ++instances[{c, raw >> 16}];
      pixels[where[i][p].row].insert(static_cast<int>(i) * 10000 + where[i][p].column);
    }
    for (int c : schema.thingClasses()) {
      std::size_t n = 0;
      for (const auto& [key, count] : instances) {
        if (key.first == c) {
          ++n;
          per_instance[c].push_back(static_cast<double>(count));
        }
      }
      per_scan[c].push_back(static_cast<double>(n));
    }
  }
  EXPECT_EQ(s.points, total);
  EXPECT_DOUBLE_EQ(s.zero_remission_share, static_cast<double>(zero) / total);
  for (int r = 0; r < 64; ++r) {
    EXPECT_DOUBLE_EQ(s.row_return_rate[r], pixels[r].size() / (3.0 * 2048.0)) << "row " << r;
  }
  EXPECT_GT(s.row_return_rate[5], 0.0);
  for (const ClassStatistics& c : s.classes) {
    const int id = c.learning_id;
    EXPECT_DOUBLE_EQ(c.share, static_cast<double>(points[id]) / total) << c.name;
    if (points[id] == 0) continue;
    for (double q : {0.1, 0.5, 0.9}) {
      const auto got = [&](const Distribution& d) {
        return q == 0.1 ? d.p10 : q == 0.5 ? d.p50 : d.p90;
      };
      // Half a bin: 5 mm for range and height, 0.0005 for remission (plus float rounding).
      EXPECT_NEAR(got(c.range), bruteQuantile(range[id], q), 0.005 + 1e-4) << c.name << q;
      EXPECT_NEAR(got(c.height), bruteQuantile(height[id], q), 0.005 + 1e-4) << c.name << q;
      EXPECT_NEAR(got(c.remission), bruteQuantile(remission[id], q), 0.0005 + 1e-6) << c.name << q;
      if (c.thing) {
        EXPECT_EQ(got(c.instances_per_scan), bruteQuantile(per_scan[id], q)) << c.name << q;
        if (!per_instance[id].empty()) {
          EXPECT_EQ(got(c.points_per_instance), bruteQuantile(per_instance[id], q)) << c.name;
        }
      }
    }
    double sum = 0.0;
    for (double v : range[id]) sum += v;
    EXPECT_NEAR(c.range.mean, sum / range[id].size(), 1e-4) << c.name;
    if (c.thing) {
      EXPECT_EQ(c.instances, per_instance[id].size()) << c.name;
    }
  }
}

}  // namespace
}  // namespace lps
