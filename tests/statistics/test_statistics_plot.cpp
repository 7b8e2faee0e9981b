// The plot of `lps stats`: bars and curve points where the layout puts them, in series colours.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>

#include "model/io/ResourcePaths.h"
#include "model/statistics/StatisticsPlot.h"
#include "tests/statistics/HandMadeScans.h"

namespace lps {
namespace {

DatasetStatistics measure(const std::vector<test::LabelledScan>& scans) {
  static const LabelSchema schema = *LabelSchema::load(defaultSchemaPath());
  DatasetStatisticsAccumulator acc(schema);
  for (const auto& s : scans) EXPECT_TRUE(acc.addScan(s.scan(), s.panoptic()).isOk());
  return acc.finish();
}

bool hasColour(const cv::Mat& image, int x, int y, const Rgb& c) {
  const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
  return p[0] == c.b && p[1] == c.g && p[2] == c.r;
}

TEST(StatisticsPlot, BarsAndCurvesStandWhereTheFiguresSay) {
  const auto scans = test::handWorkedScans();
  DatasetStatistics a = measure(scans);
  DatasetStatistics b = measure({scans[1]});
  // Return rates large enough to be told apart in the 400-pixel panel.
  for (int r = 0; r < 64; ++r) {
    a.row_return_rate[r] = 0.5 + 0.4 * std::sin(r / 5.0);
    b.row_return_rate[r] = 0.3 + 0.01 * r;
  }
  const std::vector<StatisticsPlotSeries> series = {{"hand-made", &a}, {"second", &b}};
  auto png = renderStatisticsPlotPng(series);
  ASSERT_TRUE(png) << png.message();
  const cv::Mat image = cv::imdecode(*png, cv::IMREAD_COLOR);
  const StatisticsPlotLayout layout = layoutStatisticsPlot(series);
  ASSERT_EQ(image.cols, layout.image_width);
  ASSERT_EQ(image.rows, layout.image_height);
  EXPECT_LT(png->size(), 200u * 1024u);
  EXPECT_EQ(layout.classes, 20);
  EXPECT_EQ(layout.rows, 64);
  EXPECT_DOUBLE_EQ(layout.share_axis_max, 0.5);  // largest share 0.5 (car and road of b)

  int bars = 0;
  for (int s = 0; s < 2; ++s) {
    const DatasetStatistics& stats = s == 0 ? a : b;
    const Rgb colour = plotSeriesColour(s);
    for (int c = 0; c < 20; ++c) {
      const double share = stats.classes[c].share;
      const PlotRect bar = layout.bar(c, s, share);
      const int x = bar.x + bar.width / 2;
      EXPECT_EQ(bar.bottom(), layout.share_panel.bottom());
      EXPECT_NEAR(bar.height, share / 0.5 * layout.share_panel.height, 0.5) << c;
      if (share == 0.0) {
        EXPECT_FALSE(hasColour(image, x, layout.share_panel.bottom() - 2, colour)) << c;
        continue;
      }
      ++bars;
      EXPECT_TRUE(hasColour(image, x, bar.y + bar.height / 2, colour)) << "class " << c;
      EXPECT_TRUE(hasColour(image, x, bar.y + 1, colour)) << "class " << c;
      EXPECT_FALSE(hasColour(image, x, bar.y - 3, colour)) << "class " << c;
    }
  }
  EXPECT_EQ(bars, 5 + 2);  // a: car, person, road, building, unlabeled; b: car, road

  // Curve markers; where the two series nearly meet the second is drawn on top.
  for (int r = 0; r < 64; ++r) {
    const auto [xb, yb] = layout.curvePoint(r, b.row_return_rate[r]);
    EXPECT_TRUE(hasColour(image, xb, yb, plotSeriesColour(1))) << "row " << r;
    const auto [xa, ya] = layout.curvePoint(r, a.row_return_rate[r]);
    if (std::abs(ya - yb) > 8) {
      EXPECT_TRUE(hasColour(image, xa, ya, plotSeriesColour(0))) << r;
    }
  }
  EXPECT_EQ(layout.curvePoint(0, 0.0).first, layout.row_panel.x);
  EXPECT_EQ(layout.curvePoint(63, 1.0).first, layout.row_panel.right());
  EXPECT_EQ(layout.curvePoint(63, 1.0).second, layout.row_panel.y);
}

TEST(StatisticsPlot, RefusesDatasetsOfDifferentSchemas) {
  DatasetStatistics a = measure(test::handWorkedScans());
  DatasetStatistics b = a;
  b.classes.pop_back();
  EXPECT_FALSE(renderStatisticsPlotPng({{"a", &a}, {"b", &b}}));
  EXPECT_FALSE(renderStatisticsPlotPng({}));
  EXPECT_TRUE(renderStatisticsPlotPng({{"a", &a}}));
}

}  // namespace
}  // namespace lps
