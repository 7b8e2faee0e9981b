#include "widgets/studio/RangeImagePanel.h"

#include <QScrollBar>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <cmath>

namespace lps {

RangeImagePanel::RangeImagePanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  view_ = new RangeImageView(this);
  legend_ = new ColourLegend(this);
  scroll_ = new QScrollBar(Qt::Horizontal, this);
  scroll_->setObjectName("RangeImageScrollBar");
  layout->addWidget(view_, 1);
  layout->addWidget(scroll_);
  layout->addWidget(legend_);
  connect(view_, &RangeImageView::viewChanged, this, &RangeImagePanel::syncScrollBar);
  connect(scroll_, &QScrollBar::valueChanged, this,
          [this](int value) { view_->setHorizontalOffset(value); });
  syncScrollBar();
}

void RangeImagePanel::syncScrollBar() {
  const int content = static_cast<int>(std::ceil(view_->contentWidth()));
  const int page = view_->width();
  const int scrolled = static_cast<int>(std::lround(view_->horizontalOffset()));
  QSignalBlocker block(scroll_);
  // A view panned past the ends still shows where it is.
  scroll_->setRange(std::min(0, scrolled), std::max(std::max(0, content - page), scrolled));
  scroll_->setPageStep(page);
  scroll_->setSingleStep(32);
  scroll_->setValue(scrolled);
  scroll_->setVisible(content > page);
}

}  // namespace lps
