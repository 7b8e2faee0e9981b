#include "widgets/rangeview/RangeImageView.h"

#include <QPainter>

namespace lps {

RangeImageView::RangeImageView(QWidget* parent) : QWidget(parent) {
  setMinimumHeight(64);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
}

void RangeImageView::setImage(const std::vector<Rgb>& pixels, int height, int width) {
  image_ = QImage(width, height, QImage::Format_RGB888);
  for (int r = 0; r < height; ++r) {
    uchar* line = image_.scanLine(r);
    for (int c = 0; c < width; ++c) {
      const Rgb& p = pixels[static_cast<std::size_t>(r) * width + c];
      line[3 * c] = p.r;
      line[3 * c + 1] = p.g;
      line[3 * c + 2] = p.b;
    }
  }
  updateGeometry();
  update();
}

void RangeImageView::setRowStretch(int screen_pixels_per_row) {
  row_stretch_ = std::max(1, screen_pixels_per_row);
  updateGeometry();
  update();
}

QSize RangeImageView::sizeHint() const {
  return QSize(image_.isNull() ? 1024 : image_.width() / 2,
               (image_.isNull() ? 64 : image_.height()) * row_stretch_);
}

void RangeImageView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), Qt::black);
  if (image_.isNull()) return;
  painter.drawImage(QRect(0, 0, width(), image_.height() * row_stretch_), image_);
}

}  // namespace lps
