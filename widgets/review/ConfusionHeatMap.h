#pragma once
// The failure review's confusion matrix as a heat map: rows are ground-truth classes, columns
// predicted classes (the last column: predicted as an ignored class), class names on both axes.
// Cells are shaded by the share of their row (per GT class, so rare classes show as clearly as
// frequent ones) or by the raw count, with the count or share written in when it fits, a colour
// scale with labelled ticks beside, a tooltip per cell, and a click that asks for the cell's
// points (cellClicked). Cells grow with the widget; below a readable size it asks for room (a
// scroll area around it scrolls).

#include <QWidget>

#include "model/review/ReviewConfusion.h"

namespace lps {

class ConfusionHeatMap : public QWidget {
  Q_OBJECT
 public:
  explicit ConfusionHeatMap(QWidget* parent = nullptr);

  void setMatrix(ConfusionMatrix matrix);
  const ConfusionMatrix& matrix() const { return matrix_; }
  int classCount() const { return matrix_.rows(); }
  // Shading and cell text by row share (true, the default) or by count.
  void setNormalised(bool on);
  bool normalised() const { return normalised_; }
  // The value a cell is shaded by, in [0, 1]: its row share, or its count over the largest.
  double shade(int row, int column) const;
  // What the cell shows: its count or its share in percent; empty for zero or when it does not
  // fit the cell.
  QString cellText(int row, int column) const;
  QString cellToolTip(int row, int column) const;
  // The cell's rectangle in widget coordinates (empty when out of range), and the cell at a
  // position (false outside the cells).
  QRect cellRect(int row, int column) const;
  bool cellAt(const QPoint& position, int& row, int& column) const;
  // A cell drawn with a frame (the one last clicked); -1 none.
  void markCell(int row, int column);

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 signals:
  void cellClicked(int row, int column);

 protected:
  bool event(QEvent* event) override;
  void changeEvent(QEvent* event) override;
  void paintEvent(QPaintEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  struct Layout {
    int left = 0, top = 0;  // where the cells start
    double cell = 0;
    QRect scale;  // the colour scale's bar
  };
  Layout layout() const;
  int labelWidth() const;
  int64_t maxCount() const;

  ConfusionMatrix matrix_;
  bool normalised_ = true;
  int marked_row_ = -1, marked_column_ = -1;
  mutable int label_width_ = -1;  // the class names' room, measured once per matrix and font
};

}  // namespace lps
