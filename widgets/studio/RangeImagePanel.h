#pragma once
// The range image with a horizontal scroll bar (at one column per screen pixel the image is
// wider than the window) and its colour legend below it.

#include <QWidget>

class QScrollBar;

#include "widgets/rangeview/ColourLegend.h"
#include "widgets/rangeview/RangeImageView.h"

namespace lps {

class RangeImagePanel : public QWidget {
  Q_OBJECT
 public:
  explicit RangeImagePanel(QWidget* parent = nullptr);
  RangeImageView* view() const { return view_; }
  ColourLegend* legend() const { return legend_; }
  QScrollBar* scrollBar() const { return scroll_; }

 private:
  void syncScrollBar();

  QScrollBar* scroll_;
  RangeImageView* view_;
  ColourLegend* legend_;
};

}  // namespace lps
