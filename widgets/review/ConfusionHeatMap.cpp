#include "widgets/review/ConfusionHeatMap.h"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <algorithm>
#include <cmath>

namespace lps {
namespace {

constexpr int kMinCell = 26;  // px: room for a four-character count in the default font
constexpr int kPreferredCell = 34;
constexpr int kScaleBar = 14;     // px, the colour scale's width
constexpr int kScaleLabels = 46;  // px, its tick labels

// A count in at most four or five characters: 987, 12.3k, 123k, 1.2M.
QString compactCount(int64_t n) {
  if (n < 10000) return QString::number(n);
  if (n < 100000) return QString::number(n / 1000.0, 'f', 1) + "k";
  if (n < 1000000) return QString::number(n / 1000) + "k";
  return QString::number(n / 1e6, 'f', 1) + "M";
}

QString percent(double share) {
  const double p = 100.0 * share;
  if (p >= 9.95) return QString::number(p, 'f', 0);
  if (p >= 0.05) return QString::number(p, 'f', 1);
  return p > 0 ? QStringLiteral("<.1") : QStringLiteral("0");
}

// White (nothing) to dark blue (all of the row, or the largest count).
QColor shadeColour(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return QColor(static_cast<int>(255 - 225 * s), static_cast<int>(255 - 175 * s),
                static_cast<int>(255 - 55 * s));
}

}  // namespace

ConfusionHeatMap::ConfusionHeatMap(QWidget* parent) : QWidget(parent) {
  setObjectName("ConfusionHeatMap");
  setMouseTracking(true);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void ConfusionHeatMap::setMatrix(ConfusionMatrix matrix) {
  matrix_ = std::move(matrix);
  label_width_ = -1;
  marked_row_ = marked_column_ = -1;
  updateGeometry();
  update();
}

void ConfusionHeatMap::setNormalised(bool on) {
  if (on == normalised_) return;
  normalised_ = on;
  update();
}

void ConfusionHeatMap::markCell(int row, int column) {
  marked_row_ = row;
  marked_column_ = column;
  update();
}

int64_t ConfusionHeatMap::maxCount() const {
  return matrix_.counts.empty() ? 0
                                : *std::max_element(matrix_.counts.begin(), matrix_.counts.end());
}

double ConfusionHeatMap::shade(int row, int column) const {
  if (normalised_) return matrix_.rowShare(row, column);
  const int64_t top = maxCount();
  return top > 0 ? static_cast<double>(matrix_.at(row, column)) / static_cast<double>(top) : 0.0;
}

QString ConfusionHeatMap::cellText(int row, int column) const {
  const int64_t n = matrix_.at(row, column);
  if (n == 0) return QString();
  const QString text = normalised_ ? percent(matrix_.rowShare(row, column)) : compactCount(n);
  const QRect r = cellRect(row, column);
  const QFontMetrics metrics(font());
  if (metrics.horizontalAdvance(text) > r.width() - 2 || metrics.height() > r.height()) {
    return QString();
  }
  return text;
}

QString ConfusionHeatMap::cellToolTip(int row, int column) const {
  if (row < 0 || column < 0 || row >= matrix_.rows() || column >= matrix_.columns()) return {};
  const QString gt = QString::fromStdString(matrix_.row_names[static_cast<std::size_t>(row)]);
  const QString pred =
      QString::fromStdString(matrix_.column_names[static_cast<std::size_t>(column)]);
  return tr("GT class: %1\npredicted class: %2\n%L3 points\n%4% of the %L5 GT %1 points\n"
            "click: select these points")
      .arg(gt, pred)
      .arg(matrix_.at(row, column))
      .arg(100.0 * matrix_.rowShare(row, column), 0, 'f', 2)
      .arg(matrix_.rowTotal(row));
}

int ConfusionHeatMap::labelWidth() const {
  if (label_width_ >= 0) return label_width_;
  const QFontMetrics metrics(font());
  int widest = 0;
  for (const std::string& n : matrix_.column_names) {
    widest = std::max(widest, metrics.horizontalAdvance(QString::fromStdString(n)));
  }
  label_width_ = std::min(widest, 160) + 8;
  return label_width_;
}

void ConfusionHeatMap::changeEvent(QEvent* event) {
  if (event->type() == QEvent::FontChange) label_width_ = -1;
  QWidget::changeEvent(event);
}

ConfusionHeatMap::Layout ConfusionHeatMap::layout() const {
  Layout l;
  const int title = QFontMetrics(font()).height() + 6;
  l.left = title + labelWidth();
  l.top = title + labelWidth();
  const int rows = std::max(1, matrix_.rows()), columns = std::max(1, matrix_.columns());
  const int room_w = width() - l.left - 16 - kScaleBar - kScaleLabels;
  const int room_h = height() - l.top - 8;
  l.cell = std::max<double>(kMinCell, std::min(room_w / double(columns), room_h / double(rows)));
  const int bottom = l.top + static_cast<int>(std::lround(rows * l.cell));
  l.scale = QRect(l.left + static_cast<int>(std::lround(columns * l.cell)) + 12, l.top, kScaleBar,
                  bottom - l.top);
  return l;
}

QRect ConfusionHeatMap::cellRect(int row, int column) const {
  if (row < 0 || column < 0 || row >= matrix_.rows() || column >= matrix_.columns()) return {};
  const Layout l = layout();
  const int x0 = l.left + static_cast<int>(std::lround(column * l.cell));
  const int x1 = l.left + static_cast<int>(std::lround((column + 1) * l.cell));
  const int y0 = l.top + static_cast<int>(std::lround(row * l.cell));
  const int y1 = l.top + static_cast<int>(std::lround((row + 1) * l.cell));
  return QRect(QPoint(x0, y0), QPoint(x1 - 1, y1 - 1));
}

bool ConfusionHeatMap::cellAt(const QPoint& position, int& row, int& column) const {
  if (matrix_.empty()) return false;
  const Layout l = layout();
  const double x = (position.x() - l.left) / l.cell, y = (position.y() - l.top) / l.cell;
  if (x < 0 || y < 0 || x >= matrix_.columns() || y >= matrix_.rows()) return false;
  column = static_cast<int>(x);
  row = static_cast<int>(y);
  return true;
}

QSize ConfusionHeatMap::minimumSizeHint() const {
  const Layout l = layout();
  return QSize(l.left + std::max(1, matrix_.columns()) * kMinCell + 16 + kScaleBar + kScaleLabels,
               l.top + std::max(1, matrix_.rows()) * kMinCell + 8);
}

QSize ConfusionHeatMap::sizeHint() const {
  const Layout l = layout();
  return QSize(
      l.left + std::max(1, matrix_.columns()) * kPreferredCell + 16 + kScaleBar + kScaleLabels,
      l.top + std::max(1, matrix_.rows()) * kPreferredCell + 8);
}

bool ConfusionHeatMap::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(event);
    int row = -1, column = -1;
    if (cellAt(help->pos(), row, column)) {
      QToolTip::showText(help->globalPos(), cellToolTip(row, column), this, cellRect(row, column));
    } else {
      QToolTip::hideText();
      event->ignore();
    }
    return true;
  }
  return QWidget::event(event);
}

void ConfusionHeatMap::mouseReleaseEvent(QMouseEvent* event) {
  int row = -1, column = -1;
  if (event->button() == Qt::LeftButton && cellAt(event->pos(), row, column)) {
    markCell(row, column);
    emit cellClicked(row, column);
  }
  QWidget::mouseReleaseEvent(event);
}

void ConfusionHeatMap::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().base());
  painter.setPen(palette().text().color());
  if (matrix_.empty()) {
    painter.drawText(rect(), Qt::AlignCenter, tr("No review open"));
    return;
  }
  const Layout l = layout();
  const QFontMetrics metrics(font());
  const int title = metrics.height() + 6, names = labelWidth();
  const int rows = matrix_.rows(), columns = matrix_.columns();
  const int right = l.left + static_cast<int>(std::lround(columns * l.cell));
  const int bottom = l.top + static_cast<int>(std::lround(rows * l.cell));

  // Axis titles and class names: GT down the left, predictions along the top.
  painter.drawText(QRect(l.left, 0, right - l.left, title), Qt::AlignCenter, tr("predicted class"));
  painter.save();
  painter.translate(0, bottom);
  painter.rotate(-90);
  painter.drawText(QRect(0, 0, bottom - l.top, title), Qt::AlignCenter, tr("ground-truth class"));
  painter.restore();
  for (int r = 0; r < rows; ++r) {
    const QRect cell = cellRect(r, 0);
    painter.drawText(QRect(title, cell.top(), names - 4, cell.height()),
                     Qt::AlignRight | Qt::AlignVCenter,
                     metrics.elidedText(QString::fromStdString(matrix_.row_names[r]),
                                        Qt::ElideRight, names - 4));
  }
  painter.save();
  painter.translate(l.left, l.top - 4);
  painter.rotate(-90);
  for (int c = 0; c < columns; ++c) {
    const QRect cell = cellRect(0, c);
    painter.drawText(QRect(0, cell.left() - l.left, names - 4, cell.width()),
                     Qt::AlignLeft | Qt::AlignVCenter,
                     metrics.elidedText(QString::fromStdString(matrix_.column_names[c]),
                                        Qt::ElideRight, names - 4));
  }
  painter.restore();

  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      const QRect cell = cellRect(r, c);
      const double s = shade(r, c);
      painter.fillRect(cell, shadeColour(s));
      const QString text = cellText(r, c);
      if (text.isEmpty()) continue;
      painter.setPen(s > 0.55 ? Qt::white : Qt::black);
      painter.drawText(cell, Qt::AlignCenter, text);
    }
  }
  // Grid, the diagonal (correct) framed, the last clicked cell marked.
  painter.setPen(QColor(0, 0, 0, 40));
  for (int c = 0; c <= columns; ++c) {
    const int x = l.left + static_cast<int>(std::lround(c * l.cell));
    painter.drawLine(x, l.top, x, bottom);
  }
  for (int r = 0; r <= rows; ++r) {
    const int y = l.top + static_cast<int>(std::lround(r * l.cell));
    painter.drawLine(l.left, y, right, y);
  }
  painter.setPen(QPen(QColor(90, 90, 90), 1));
  for (int d = 0; d < std::min(rows, columns); ++d) painter.drawRect(cellRect(d, d));
  if (marked_row_ >= 0) {
    painter.setPen(QPen(QColor(255, 140, 0), 3));
    painter.drawRect(cellRect(marked_row_, marked_column_).adjusted(1, 1, -1, -1));
  }

  // Colour scale: full at the top, with five labelled ticks.
  QLinearGradient ramp(l.scale.topLeft(), l.scale.bottomLeft());
  for (int i = 0; i <= 8; ++i) ramp.setColorAt(i / 8.0, shadeColour(1.0 - i / 8.0));
  painter.fillRect(l.scale, ramp);
  painter.setPen(palette().text().color());
  painter.drawRect(l.scale);
  const int64_t top = maxCount();
  for (int t = 0; t <= 4; ++t) {
    const double v = t / 4.0;
    const int y = l.scale.bottom() - static_cast<int>(std::lround(v * l.scale.height()));
    painter.drawLine(l.scale.right(), y, l.scale.right() + 4, y);
    const QString label = normalised_ ? QString("%1%").arg(static_cast<int>(100 * v))
                                      : compactCount(static_cast<int64_t>(std::llround(v * top)));
    painter.drawText(
        QRect(l.scale.right() + 6, y - metrics.height() / 2, kScaleLabels, metrics.height()),
        Qt::AlignLeft | Qt::AlignVCenter, label);
  }
  painter.drawText(QRect(l.scale.left() - 8, l.scale.top() - title, kScaleLabels + 30, title),
                   Qt::AlignLeft | Qt::AlignVCenter, normalised_ ? tr("of GT row") : tr("points"));
}

}  // namespace lps
