#include "widgets/studio/RangeImagePanel.h"

#include <QVBoxLayout>

namespace lps {

RangeImagePanel::RangeImagePanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  view_ = new RangeImageView(this);
  legend_ = new ColourLegend(this);
  layout->addWidget(view_, 1);
  layout->addWidget(legend_);
}

}  // namespace lps
