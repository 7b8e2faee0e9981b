#include "widgets/review/BorderIoUChart.h"

#include <QPainter>
#include <algorithm>

namespace lps {

BorderIoUChart::BorderIoUChart(QWidget* parent) : QWidget(parent) {
  setObjectName("BorderIoUChart");
  setMinimumSize(240, 160);
}

void BorderIoUChart::setValues(const QStringList& classes, const std::vector<double>& prediction,
                               const std::vector<double>& baseline) {
  classes_ = classes;
  prediction_ = prediction;
  baseline_ = baseline;
  update();
}

void BorderIoUChart::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().window());
  const int k = classes_.size();
  if (k == 0 || prediction_.size() != static_cast<std::size_t>(k)) {
    painter.drawText(rect(), Qt::AlignCenter, tr("No border IoU (needs the scans' points)"));
    return;
  }
  const bool two = baseline_.size() == prediction_.size();
  const QColor pred_colour(40, 110, 240), base_colour(160, 160, 160);
  const int label_width = std::min(110, width() / 3), legend_height = 18;
  const double row = std::max(4.0, (height() - legend_height) / double(k));
  const double bar_width = width() - label_width - 50;
  for (int c = 0; c < k; ++c) {
    const double top = legend_height + c * row;
    painter.setPen(palette().text().color());
    painter.drawText(QRectF(0, top, label_width - 4, row), Qt::AlignRight | Qt::AlignVCenter,
                     classes_[c]);
    const double h = two ? row * 0.4 : row * 0.7;
    painter.fillRect(QRectF(label_width, top + row * 0.1, bar_width * prediction_[c], h),
                     pred_colour);
    painter.drawText(QRectF(label_width + bar_width * prediction_[c] + 3, top + row * 0.1, 45, h),
                     Qt::AlignLeft | Qt::AlignVCenter,
                     QString::number(100.0 * prediction_[c], 'f', 1));
    if (two) {
      painter.fillRect(QRectF(label_width, top + row * 0.5, bar_width * baseline_[c], h),
                       base_colour);
    }
  }
  painter.fillRect(QRectF(label_width, 3, 12, 12), pred_colour);
  painter.drawText(QPointF(label_width + 16, 14), tr("prediction"));
  if (two) {
    painter.fillRect(QRectF(label_width + 110, 3, 12, 12), base_colour);
    painter.drawText(QPointF(label_width + 126, 14), tr("baseline"));
  }
}

}  // namespace lps
