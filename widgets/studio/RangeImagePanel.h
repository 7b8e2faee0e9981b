#pragma once
// The range image with its colour legend below it.

#include <QWidget>

#include "widgets/rangeview/ColourLegend.h"
#include "widgets/rangeview/RangeImageView.h"

namespace lps {

class RangeImagePanel : public QWidget {
  Q_OBJECT
 public:
  explicit RangeImagePanel(QWidget* parent = nullptr);
  RangeImageView* view() const { return view_; }
  ColourLegend* legend() const { return legend_; }

 private:
  RangeImageView* view_;
  ColourLegend* legend_;
};

}  // namespace lps
