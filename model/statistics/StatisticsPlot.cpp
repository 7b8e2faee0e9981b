#include "model/statistics/StatisticsPlot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace lps {
namespace {

const cv::Scalar kBackground(255, 255, 255);
const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kGrid(225, 225, 225);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kSmall = 0.42;
constexpr double kLarge = 0.6;

cv::Scalar toScalar(const Rgb& c) { return cv::Scalar(c.b, c.g, c.r); }

std::string formatTick(double value, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

void drawText(cv::Mat& image, const std::string& text, cv::Point at, double scale = kSmall) {
  cv::putText(image, text, at, kFont, scale, kInk, 1, cv::LINE_AA);
}

// Text centred horizontally on `centre_x`, its baseline at `y`.
void putCentred(cv::Mat& image, const std::string& text, int centre_x, int y,
                double scale = kSmall) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, 1, &baseline);
  drawText(image, text, {centre_x - size.width / 2, y}, scale);
}

// Text turned 90 degrees counter-clockwise (read bottom to top), centred on anchor.x; its end
// at anchor.y (`end_at_anchor`, for labels hanging below an axis) or its middle there.
void putVertical(cv::Mat& image, const std::string& text, cv::Point anchor, double scale = kSmall,
                 bool end_at_anchor = true) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, 1, &baseline);
  cv::Mat horizontal(size.height + baseline + 2, size.width + 2, CV_8UC3, kBackground);
  cv::putText(horizontal, text, {1, size.height + 1}, kFont, scale, kInk, 1, cv::LINE_AA);
  cv::Mat vertical;
  cv::rotate(horizontal, vertical, cv::ROTATE_90_COUNTERCLOCKWISE);
  int x = anchor.x - vertical.cols / 2;
  int y = end_at_anchor ? anchor.y : anchor.y - vertical.rows / 2;
  const cv::Rect target =
      cv::Rect(x, y, vertical.cols, vertical.rows) & cv::Rect(0, 0, image.cols, image.rows);
  if (target.area() == 0) return;
  vertical(cv::Rect(target.x - x, target.y - y, target.width, target.height)).copyTo(image(target));
}

// Light grid lines and labelled ticks of a vertical axis from 0 to `top`.
void drawValueAxis(cv::Mat& image, const PlotRect& panel, double top, double label_scale,
                   int decimals) {
  constexpr int kTicks = 5;
  for (int t = 0; t <= kTicks; ++t) {
    const int y = panel.bottom() - panel.height * t / kTicks;
    cv::line(image, {panel.x, y}, {panel.right(), y}, kGrid, 1);
    const std::string label = formatTick(top * t / kTicks * label_scale, decimals);
    int baseline = 0;
    const cv::Size size = cv::getTextSize(label, kFont, kSmall, 1, &baseline);
    drawText(image, label, {panel.x - size.width - 6, y + size.height / 2});
  }
}

void drawFrame(cv::Mat& image, const PlotRect& panel) {
  cv::line(image, {panel.x, panel.y}, {panel.x, panel.bottom()}, kInk, 1);
  cv::line(image, {panel.x, panel.bottom()}, {panel.right(), panel.bottom()}, kInk, 1);
}

// One line of coloured squares and dataset labels, for both panels.
void drawLegend(cv::Mat& image, const std::vector<StatisticsPlotSeries>& series, int x, int y) {
  for (std::size_t i = 0; i < series.size(); ++i) {
    cv::rectangle(image, cv::Rect(x, y, 14, 14), toScalar(plotSeriesColour(static_cast<int>(i))),
                  cv::FILLED);
    drawText(image, series[i].label, {x + 20, y + 12});
    int baseline = 0;
    x += 20 + cv::getTextSize(series[i].label, kFont, kSmall, 1, &baseline).width + 30;
  }
}

void drawSharePanel(cv::Mat& image, const StatisticsPlotLayout& layout,
                    const std::vector<StatisticsPlotSeries>& series) {
  const PlotRect& p = layout.share_panel;
  drawValueAxis(image, p, layout.share_axis_max, 100.0, 0);
  const auto& classes = series.front().statistics->classes;
  for (int c = 0; c < layout.classes; ++c) {
    for (int s = 0; s < layout.series; ++s) {
      const PlotRect bar = layout.bar(c, s, series[s].statistics->classes[c].share);
      if (bar.height > 0) {
        cv::rectangle(image, cv::Rect(bar.x, bar.y, bar.width, bar.height),
                      toScalar(plotSeriesColour(s)), cv::FILLED);
      }
    }
    const PlotRect first = layout.bar(c, 0, 0.0);
    const PlotRect last = layout.bar(c, layout.series - 1, 0.0);
    putVertical(image, classes[c].name, {(first.x + last.right()) / 2, p.bottom() + 6});
  }
  drawFrame(image, p);
  putCentred(image, "Share of points per class", p.x + p.width / 2, p.y - 14, kLarge);
  putVertical(image, "share of points (%)", {p.x - 48, p.y + p.height / 2}, kSmall, false);
  putCentred(image, "class (learning map)", p.x + p.width / 2, layout.image_height - 12);
}

void drawRowPanel(cv::Mat& image, const StatisticsPlotLayout& layout,
                  const std::vector<StatisticsPlotSeries>& series) {
  const PlotRect& p = layout.row_panel;
  drawValueAxis(image, p, 1.0, 1.0, 1);
  drawFrame(image, p);  // before the curves: the markers of row 0 sit on the axis
  for (int r = 0; r < layout.rows; r += 8) {
    const int x = layout.curvePoint(r, 0.0).first;
    cv::line(image, {x, p.bottom()}, {x, p.bottom() + 4}, kInk, 1);
    putCentred(image, std::to_string(r), x, p.bottom() + 20);
  }
  std::vector<std::vector<cv::Point>> curves;
  for (int s = 0; s < layout.series; ++s) {
    const std::vector<double>& rates = series[s].statistics->row_return_rate;
    curves.emplace_back();
    for (std::size_t r = 0; r < rates.size(); ++r) {
      const auto [x, y] = layout.curvePoint(static_cast<int>(r), rates[r]);
      curves.back().emplace_back(x, y);
    }
    cv::polylines(image, curves.back(), false, toScalar(plotSeriesColour(s)), 2, cv::LINE_8);
  }
  // Markers after every line, so that no line hides another series' measured rows.
  for (int s = 0; s < layout.series; ++s) {
    for (const cv::Point& q : curves[s]) {
      cv::circle(image, q, 3, toScalar(plotSeriesColour(s)), cv::FILLED, cv::LINE_8);
    }
  }
  putCentred(image, "Return rate per unfolded row", p.x + p.width / 2, p.y - 14, kLarge);
  putVertical(image, "return rate (share of pixels)", {p.x - 44, p.y + p.height / 2}, kSmall,
              false);
  putCentred(image, "row of the range image (0 = top beam)", p.x + p.width / 2, p.bottom() + 42);
}

}  // namespace

PlotRect StatisticsPlotLayout::bar(int class_index, int series_index, double share) const {
  const double group = static_cast<double>(share_panel.width) / std::max(1, classes);
  const double bar_width = group * 0.8 / std::max(1, series);
  PlotRect r;
  r.x = share_panel.x +
        static_cast<int>(std::lround(group * class_index + group * 0.1 + bar_width * series_index));
  r.width = std::max(1, static_cast<int>(std::floor(bar_width)));
  const double fraction = std::clamp(share / share_axis_max, 0.0, 1.0);
  r.height = static_cast<int>(std::lround(fraction * share_panel.height));
  r.y = share_panel.bottom() - r.height;
  return r;
}

std::pair<int, int> StatisticsPlotLayout::curvePoint(int row, double rate) const {
  const double step = rows > 1 ? static_cast<double>(row_panel.width) / (rows - 1) : 0.0;
  const int x = row_panel.x + static_cast<int>(std::lround(step * row));
  const int y = row_panel.bottom() -
                static_cast<int>(std::lround(std::clamp(rate, 0.0, 1.0) * row_panel.height));
  return {x, y};
}

Rgb plotSeriesColour(int series_index) {
  // Blue, orange, green, red: distinguishable in most colour-vision deficiencies.
  static const Rgb kColours[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40}};
  return kColours[series_index % 4];
}

StatisticsPlotLayout layoutStatisticsPlot(const std::vector<StatisticsPlotSeries>& series) {
  StatisticsPlotLayout l;
  l.series = static_cast<int>(series.size());
  double max_share = 0.0;
  for (const StatisticsPlotSeries& s : series) {
    l.classes = std::max(l.classes, static_cast<int>(s.statistics->classes.size()));
    l.rows = std::max(l.rows, static_cast<int>(s.statistics->row_return_rate.size()));
    for (const ClassStatistics& c : s.statistics->classes) max_share = std::max(max_share, c.share);
  }
  // Axis top: the largest share rounded up to the next 10%.
  l.share_axis_max = std::clamp(std::ceil(max_share * 10.0 - 1e-9) / 10.0, 0.1, 1.0);
  l.share_panel = PlotRect{80, 70, 900, 400};
  l.row_panel = PlotRect{1110, 70, 460, 400};
  return l;
}

Result<std::vector<unsigned char>> renderStatisticsPlotPng(
    const std::vector<StatisticsPlotSeries>& series) {
  if (series.empty()) return badInput("a plot needs at least one dataset");
  for (const StatisticsPlotSeries& s : series) {
    if (!s.statistics || s.statistics->classes.size() != series[0].statistics->classes.size()) {
      return badInput("the datasets of a plot must be measured with the same schema");
    }
  }
  const StatisticsPlotLayout layout = layoutStatisticsPlot(series);
  cv::Mat image(layout.image_height, layout.image_width, CV_8UC3, kBackground);
  drawSharePanel(image, layout, series);
  drawRowPanel(image, layout, series);
  drawLegend(image, series, layout.share_panel.x, 10);
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", image, png)) return internalError("PNG encoding failed");
  return png;
}

}  // namespace lps
