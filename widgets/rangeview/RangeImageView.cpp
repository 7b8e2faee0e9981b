#include "widgets/rangeview/RangeImageView.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace lps {

namespace {
constexpr double kDragThreshold = 4.0;  // screen pixels before a press counts as a pan
constexpr double kMinZoom = 0.25;
constexpr double kMaxZoom = 64.0;
}  // namespace

RangeImageView::RangeImageView(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setFocusPolicy(Qt::ClickFocus);
}

void RangeImageView::setImage(const std::vector<Rgb>& pixels, int height, int width) {
  const bool same_size = image_.width() == width && image_.height() == height;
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
  if (!same_size) {
    hover_pixel_ = -1;
    selected_pixels_.clear();
    updateGeometry();
  }
  update();
}

void RangeImageView::setRowStretch(int screen_pixels_per_row) {
  row_stretch_ = std::clamp(screen_pixels_per_row, 1, 32);
  updateGeometry();
  update();
}

void RangeImageView::setZoom(double zoom, QPointF anchor) {
  zoom = std::clamp(zoom, kMinZoom, kMaxZoom);
  if (image_.isNull()) return;
  // Keep the image point under the anchor fixed on screen.
  const QPointF image_pos((anchor.x() - offset_.x()) / columnScale(),
                          (anchor.y() - offset_.y()) / rowScale());
  zoom_ = zoom;
  offset_ =
      QPointF(anchor.x() - image_pos.x() * columnScale(), anchor.y() - image_pos.y() * rowScale());
  update();
}

void RangeImageView::resetView() {
  zoom_ = 1.0;
  offset_ = QPointF(0.0, 0.0);
  update();
}

void RangeImageView::setHoverMarker(int pixel) {
  if (pixel == hover_pixel_) return;
  hover_pixel_ = pixel;
  update();
}

void RangeImageView::setSelectedPixels(std::vector<int> pixels) {
  selected_pixels_ = std::move(pixels);
  update();
}

double RangeImageView::columnScale() const {
  if (image_.isNull()) return 1.0;
  return zoom_ * std::max(1, width()) / static_cast<double>(image_.width());
}

double RangeImageView::rowScale() const { return zoom_ * row_stretch_; }

int RangeImageView::pixelAt(QPointF pos) const {
  if (image_.isNull()) return -1;
  const int col = static_cast<int>(std::floor((pos.x() - offset_.x()) / columnScale()));
  const int row = static_cast<int>(std::floor((pos.y() - offset_.y()) / rowScale()));
  if (row < 0 || col < 0 || row >= image_.height() || col >= image_.width()) return -1;
  return row * image_.width() + col;
}

QPointF RangeImageView::pixelCentre(int pixel) const { return pixelRect(pixel).center(); }

QRectF RangeImageView::pixelRect(int pixel) const {
  if (image_.isNull() || pixel < 0) return QRectF();
  const int row = pixel / image_.width(), col = pixel % image_.width();
  return QRectF(offset_.x() + col * columnScale(), offset_.y() + row * rowScale(), columnScale(),
                rowScale());
}

QSize RangeImageView::sizeHint() const {
  return QSize(1024, (image_.isNull() ? 64 : image_.height()) * row_stretch_);
}

QSize RangeImageView::minimumSizeHint() const { return QSize(128, 64); }

void RangeImageView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), Qt::black);
  if (image_.isNull()) return;
  const QRectF target(offset_.x(), offset_.y(), image_.width() * columnScale(),
                      image_.height() * rowScale());
  painter.drawImage(target, image_);
  // Markers are at least 3 screen pixels wide so that they stay visible when zoomed out.
  auto marker = [&](int pixel) {
    QRectF r = pixelRect(pixel);
    if (r.width() < 3.0) r.adjust(-(3.0 - r.width()) / 2, 0, (3.0 - r.width()) / 2, 0);
    return r;
  };
  painter.setBrush(Qt::NoBrush);
  painter.setPen(QPen(QColor(255, 230, 0), 1.5));
  for (int p : selected_pixels_) painter.drawRect(marker(p));
  if (hover_pixel_ >= 0) {
    painter.setPen(QPen(Qt::white, 1.5));
    painter.drawRect(marker(hover_pixel_));
  }
}

void RangeImageView::mouseMoveEvent(QMouseEvent* event) {
  if (dragging_) {
    const QPointF delta = event->localPos() - press_pos_;
    if (dragged_ || std::hypot(delta.x(), delta.y()) > kDragThreshold) {
      dragged_ = true;
      offset_ = press_offset_ + delta;
      update();
    }
  }
  emit pixelHovered(pixelAt(event->localPos()));
}

void RangeImageView::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton && event->button() != Qt::MiddleButton) return;
  dragging_ = true;
  dragged_ = false;
  press_pos_ = event->localPos();
  press_offset_ = offset_;
}

void RangeImageView::mouseReleaseEvent(QMouseEvent* event) {
  const bool was_click = dragging_ && !dragged_ && event->button() == Qt::LeftButton;
  dragging_ = false;
  if (was_click) emit pixelClicked(pixelAt(event->localPos()));
}

void RangeImageView::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  setZoom(zoom_ * std::pow(1.25, steps), event->position());
  event->accept();
}

void RangeImageView::leaveEvent(QEvent*) { emit pixelHovered(-1); }

}  // namespace lps
