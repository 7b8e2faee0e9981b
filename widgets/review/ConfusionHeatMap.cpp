#include "widgets/review/ConfusionHeatMap.h"

#include <QPainter>
#include <algorithm>

namespace lps {

ConfusionHeatMap::ConfusionHeatMap(QWidget* parent) : QWidget(parent) {
  setObjectName("ConfusionHeatMap");
  setMinimumSize(240, 240);
}

void ConfusionHeatMap::setMatrix(const QStringList& names, const std::vector<int64_t>& counts) {
  const std::size_t k = static_cast<std::size_t>(names.size());
  names_ = names;
  counts_ = counts.size() == k * k ? counts : std::vector<int64_t>(k * k, 0);
  column_totals_.assign(k, 0);
  for (std::size_t p = 0; p < k; ++p) {
    for (std::size_t g = 0; g < k; ++g) column_totals_[g] += counts_[p * k + g];
  }
  update();
}

double ConfusionHeatMap::share(int pred, int gt) const {
  const int k = names_.size();
  if (pred < 0 || gt < 0 || pred >= k || gt >= k || column_totals_[gt] == 0) return 0.0;
  return static_cast<double>(counts_[static_cast<std::size_t>(pred * k + gt)]) /
         static_cast<double>(column_totals_[gt]);
}

void ConfusionHeatMap::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().window());
  const int k = names_.size();
  if (k == 0) {
    painter.drawText(rect(), Qt::AlignCenter, tr("No review open"));
    return;
  }
  // Room for the class names on the left (predictions) and at the top (ground truth).
  const int margin = std::min(110, width() / 4);
  const double cell = std::max(1.0, std::min(width() - margin, height() - margin) / double(k));
  QFont font = painter.font();
  font.setPointSizeF(std::max(5.0, std::min(9.0, cell * 0.6)));
  painter.setFont(font);
  for (int p = 0; p < k; ++p) {
    for (int g = 0; g < k; ++g) {
      const double s = share(p, g);
      // White (nothing) to dark blue (every point of the GT class).
      const QColor colour(static_cast<int>(255 - 225 * s), static_cast<int>(255 - 175 * s),
                          static_cast<int>(255 - 55 * s));
      painter.fillRect(QRectF(margin + g * cell, margin + p * cell, cell, cell), colour);
    }
    painter.drawText(QRectF(0, margin + p * cell, margin - 4, cell),
                     Qt::AlignRight | Qt::AlignVCenter, names_[p]);
  }
  painter.save();
  painter.translate(margin, margin - 4);
  painter.rotate(-90);
  for (int g = 0; g < k; ++g) {
    painter.drawText(QRectF(0, g * cell, margin - 4, cell), Qt::AlignLeft | Qt::AlignVCenter,
                     names_[g]);
  }
  painter.restore();
  painter.setPen(palette().text().color());
  painter.drawRect(QRectF(margin, margin, k * cell, k * cell));
}

}  // namespace lps
