#pragma once
// `lps stats --plot`: one PNG with two panels, class shares as grouped bars (one bar per dataset)
// and the return rate of each unfolded row as one curve per dataset, with legend and axis labels.
// The layout is public so that tests can find the bars and curve points in the image.

#include <string>
#include <utility>
#include <vector>

#include "model/core/Result.h"
#include "model/schema/LabelSchema.h"
#include "model/statistics/DatasetStatistics.h"

namespace lps {

struct StatisticsPlotSeries {
  std::string label;  // legend text
  const DatasetStatistics* statistics = nullptr;
};

struct PlotRect {
  int x = 0, y = 0, width = 0, height = 0;  // pixels, y downwards
  int bottom() const { return y + height; }
  int right() const { return x + width; }
};

struct StatisticsPlotLayout {
  int image_width = 1600;
  int image_height = 620;
  PlotRect share_panel;  // inner plot area of the bars
  PlotRect row_panel;    // inner plot area of the curves
  int classes = 0;
  int series = 0;
  int rows = 0;
  double share_axis_max = 1.0;  // share at the top of the bar panel

  // The bar of `series` for the class at `class_index` (learning id), `share` high.
  PlotRect bar(int class_index, int series_index, double share) const;
  // Pixel of (row, return rate) in the row panel.
  std::pair<int, int> curvePoint(int row, double rate) const;
};

StatisticsPlotLayout layoutStatisticsPlot(const std::vector<StatisticsPlotSeries>& series);
// Colour of the n-th dataset in both panels.
Rgb plotSeriesColour(int series_index);
// PNG bytes; bad input without series or when the series have different classes.
Result<std::vector<unsigned char>> renderStatisticsPlotPng(
    const std::vector<StatisticsPlotSeries>& series);

}  // namespace lps
