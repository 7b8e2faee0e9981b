// The review's confusion matrix (rows GT, columns prediction plus an ignored column) against a
// hand-worked example, and the points behind a cell; the Review colour mode.

#include <gtest/gtest.h>

#include "model/metrics/PanopticEvaluator.h"
#include "model/review/ReviewConfusion.h"
#include "model/viewing/ColourMode.h"
#include "tests/support/KittiSchema.h"

namespace lps {
namespace {

int rowOf(const ConfusionMatrix& m, const std::string& name) {
  for (int r = 0; r < m.rows(); ++r) {
    if (m.row_names[static_cast<std::size_t>(r)] == name) return r;
  }
  return -1;
}

TEST(ReviewConfusion, HandWorkedScanGivesTheExpectedCellsAndPoints) {
  const LabelSchema& schema = test::kittiSchema();
  // Raw ids: 10 car, 252 moving-car (learning car), 40 road, 48 sidewalk, 0 unlabelled,
  // 999 unknown to the learning map (evaluated as class 0, as the benchmark does).
  const PanopticLabels gt(std::vector<uint32_t>{10, 10, 10, 252, 40, 40, 40, 0, 999, 48});
  const PanopticLabels pred(std::vector<uint32_t>{10, 40, 0, 10, 40, 48, 999, 40, 10, 48});
  const PanopticEvaluator evaluator(schema);
  auto counts = evaluator.countScan(gt, pred);
  ASSERT_TRUE(counts) << counts.message();
  const ConfusionMatrix m = confusionFromCounts(*counts, schema);
  ASSERT_EQ(m.rows(), 19);
  ASSERT_EQ(m.columns(), 20);
  EXPECT_EQ(m.column_names.back(), "unlabeled");
  const int car = rowOf(m, "car"), road = rowOf(m, "road"), sidewalk = rowOf(m, "sidewalk");
  const int ignored = m.columns() - 1;
  ASSERT_GE(car, 0);
  ASSERT_GE(road, 0);
  ASSERT_GE(sidewalk, 0);
  // car: points 0 and 3 right, 1 as road, 2 unlabelled; road: 4 right, 5 sidewalk, 6 unknown.
  EXPECT_EQ(m.at(car, car), 2);
  EXPECT_EQ(m.at(car, road), 1);
  EXPECT_EQ(m.at(car, ignored), 1);
  EXPECT_EQ(m.at(road, road), 1);
  EXPECT_EQ(m.at(road, sidewalk), 1);
  EXPECT_EQ(m.at(road, ignored), 1);
  EXPECT_EQ(m.at(sidewalk, sidewalk), 1);
  EXPECT_EQ(m.total(), 8);  // points 7 and 8 have an ignored GT class
  EXPECT_DOUBLE_EQ(m.rowShare(car, car), 0.5);
  EXPECT_DOUBLE_EQ(m.rowShare(road, ignored), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(m.rowShare(rowOf(m, "truck"), 0), 0.0);  // an empty row

  auto cell = [&](int row, int column) {
    auto points = pointsOfConfusionCell(schema, gt, pred, row, column);
    EXPECT_TRUE(points) << points.message();
    return points ? *points : std::vector<int32_t>{};
  };
  EXPECT_EQ(cell(car, car), (std::vector<int32_t>{0, 3}));
  EXPECT_EQ(cell(car, road), (std::vector<int32_t>{1}));
  EXPECT_EQ(cell(car, ignored), (std::vector<int32_t>{2}));
  EXPECT_EQ(cell(road, ignored), (std::vector<int32_t>{6}));
  EXPECT_TRUE(cell(sidewalk, road).empty());
  EXPECT_FALSE(pointsOfConfusionCell(schema, gt, pred, 0, m.columns()));
  EXPECT_FALSE(pointsOfConfusionCell(schema, gt, PanopticLabels(std::vector<uint32_t>{1}), 0, 0));

  ConfusionMatrix sum = emptyConfusion(schema);
  ASSERT_TRUE(sum.add(m));
  ASSERT_TRUE(sum.add(m));
  EXPECT_EQ(sum.at(car, road), 2);
  ConfusionMatrix other;
  EXPECT_FALSE(sum.add(other));
}

TEST(ColourMode, ReviewModeIsAvailableWithAnErrorMapOfTheScanAndShowsIt) {
  const LabelSchema& schema = test::kittiSchema();
  ViewedScan scan;
  scan.scan.points = {{1, 0, 0, 0.5f}, {2, 0, 0, 1.0f}, {3, 0, 0, 0.f}};
  scan.labels = PanopticLabels(std::vector<uint32_t>{10, 40, 0});
  EXPECT_FALSE(colourModeAvailable(ColourMode::kReview, scan));
  auto map = classifyPointErrors(*scan.labels, PanopticLabels(std::vector<uint32_t>{10, 48, 40}),
                                 nullptr, schema);
  ASSERT_TRUE(map);
  scan.review_errors = std::make_shared<const PointErrorMap>(*map);
  ASSERT_TRUE(colourModeAvailable(ColourMode::kReview, scan));
  const ErrorMapColours colours;
  EXPECT_EQ(colourPoints(ColourMode::kReview, scan, schema),
            (std::vector<Rgb>{colours.correct, colours.wrong, colours.ignored}));
  EXPECT_FALSE(colourDependsOnLabels(ColourMode::kReview));
  // A map of another scan's size does not count.
  auto other = std::make_shared<PointErrorMap>(*map);
  other->points.pop_back();
  scan.review_errors = other;
  EXPECT_FALSE(colourModeAvailable(ColourMode::kReview, scan));
}

}  // namespace
}  // namespace lps
