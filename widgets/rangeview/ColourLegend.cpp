#include "widgets/rangeview/ColourLegend.h"

#include <QLinearGradient>
#include <QPainter>

namespace lps {

ColourLegend::ColourLegend(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void ColourLegend::showEntries(std::vector<Entry> entries) {
  entries_ = std::move(entries);
  ramp_.clear();
  update();
}

void ColourLegend::showRamp(std::vector<QColor> stops, QString low, QString high) {
  entries_.clear();
  ramp_ = std::move(stops);
  low_ = std::move(low);
  high_ = std::move(high);
  update();
}

void ColourLegend::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().window());
  const QFontMetrics metrics(font());
  const int h = height();
  if (!ramp_.empty()) {
    const int low_w = metrics.horizontalAdvance(low_) + 8;
    const int high_w = metrics.horizontalAdvance(high_) + 8;
    painter.drawText(QRect(0, 0, low_w, h), Qt::AlignCenter, low_);
    const QRect bar(low_w, 4, std::max(10, width() - low_w - high_w), h - 8);
    QLinearGradient gradient(bar.topLeft(), bar.topRight());
    for (std::size_t i = 0; i < ramp_.size(); ++i) {
      gradient.setColorAt(ramp_.size() > 1 ? double(i) / (ramp_.size() - 1) : 0.0, ramp_[i]);
    }
    painter.fillRect(bar, gradient);
    painter.drawText(QRect(bar.right() + 1, 0, high_w, h), Qt::AlignCenter, high_);
    return;
  }
  // Entries flow left to right; those that do not fit are left out rather than squeezed.
  int x = 4;
  for (const Entry& e : entries_) {
    const int w = 14 + 4 + metrics.horizontalAdvance(e.label) + 10;
    if (x + w > width()) break;
    painter.fillRect(QRect(x, (h - 12) / 2, 14, 12), e.colour);
    painter.drawText(QRect(x + 18, 0, w - 18, h), Qt::AlignVCenter | Qt::AlignLeft, e.label);
    x += w;
  }
}

}  // namespace lps
