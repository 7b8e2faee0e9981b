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
    resetView();
  }
  update();
}

void RangeImageView::setPixelColours(const std::vector<int>& pixels,
                                     const std::vector<Rgb>& colours) {
  if (image_.isNull() || pixels.size() != colours.size()) return;
  const int w = image_.width();
  for (std::size_t k = 0; k < pixels.size(); ++k) {
    const int p = pixels[k];
    if (p < 0 || p >= w * image_.height()) continue;
    uchar* px = image_.scanLine(p / w) + 3 * (p % w);
    px[0] = colours[k].r;
    px[1] = colours[k].g;
    px[2] = colours[k].b;
  }
  update();
}

void RangeImageView::setTool(RangeTool tool) {
  tool_ = tool;
  drawing_ = false;
  lasso_xs_.clear();
  lasso_ys_.clear();
  setCursor(tool == RangeTool::kNone ? Qt::ArrowCursor : Qt::CrossCursor);
  update();
}

void RangeImageView::setBrushRadius(float image_pixels) {
  brush_radius_ = std::clamp(image_pixels, 0.f, 200.f);
  update();
}

QPointF RangeImageView::imagePosition(QPointF pos) const {
  return QPointF((pos.x() - offset_.x()) / columnScale(), (pos.y() - offset_.y()) / rowScale());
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
  emit viewChanged();
}

void RangeImageView::resetView() {
  zoom_ = 1.0;
  const double spare = width() - contentWidth();
  offset_ = QPointF(scale_mode_ == RangeScale::kWholePixels ? std::floor(spare / 2) : 0.0, 0.0);
  update();
  emit viewChanged();
}

void RangeImageView::setScaleMode(RangeScale mode) {
  if (mode == scale_mode_) return;
  scale_mode_ = mode;
  resetView();
}

double RangeImageView::contentWidth() const {
  return image_.isNull() ? 0.0 : image_.width() * columnScale();
}

void RangeImageView::setHorizontalOffset(double scrolled) {
  if (-scrolled == offset_.x()) return;
  offset_.setX(-scrolled);
  update();
  emit viewChanged();
}

void RangeImageView::ensurePixelVisible(int pixel) {
  if (image_.isNull() || pixel < 0 || pixel >= image_.width() * image_.height()) return;
  const QRectF r = pixelRect(pixel);
  if (r.left() >= 0.0 && r.right() <= width()) return;
  const double spare = width() - contentWidth();
  // Centred, but never past the image's ends when it is wider than the widget.
  double scrolled = r.center().x() - offset_.x() - width() / 2.0;
  if (spare < 0) scrolled = std::clamp(scrolled, 0.0, -spare);
  setHorizontalOffset(std::round(scrolled));
}

void RangeImageView::setHoverMarker(int pixel) {
  if (pixel == hover_pixel_) return;
  hover_pixel_ = pixel;
  // Set from the 3D view (the mouse is not over this one): bring it on screen.
  if (pixel >= 0 && cursor_.x() < 0) ensurePixelVisible(pixel);
  update();
}

void RangeImageView::setSelectedPixels(std::vector<int> pixels) {
  selected_pixels_ = std::move(pixels);
  update();
}

double RangeImageView::columnScale() const {
  if (image_.isNull()) return 1.0;
  const double fit = std::max(1, width()) / static_cast<double>(image_.width());
  if (scale_mode_ == RangeScale::kFitWidth) return zoom_ * fit;
  return zoom_ * std::max(1.0, std::floor(fit));  // whole screen pixels per column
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
  painter.setRenderHint(QPainter::Antialiasing);
  if (tool_ == RangeTool::kBrush && cursor_.x() >= 0) {
    // The brush covers pixel centres within the radius in image pixels: an ellipse on screen.
    painter.setPen(QPen(QColor(255, 255, 255, 220), 1.0));
    painter.drawEllipse(cursor_, (brush_radius_ + 0.5) * columnScale(),
                        (brush_radius_ + 0.5) * rowScale());
  }
  if (tool_ == RangeTool::kLasso && lasso_xs_.size() > 1) {
    QPolygonF outline;
    for (std::size_t k = 0; k < lasso_xs_.size(); ++k) {
      outline << QPointF(offset_.x() + lasso_xs_[k] * columnScale(),
                         offset_.y() + lasso_ys_[k] * rowScale());
    }
    painter.setPen(QPen(QColor(255, 230, 0), 1.5, Qt::DashLine));
    painter.drawPolygon(outline);
  }
}

void RangeImageView::mouseMoveEvent(QMouseEvent* event) {
  cursor_ = event->localPos();
  if (tool_ == RangeTool::kBrush) update();
  if (drawing_) {
    const QPointF at = imagePosition(event->localPos());
    if (tool_ == RangeTool::kBrush) {
      emit brushMoved(static_cast<int>(std::floor(at.y())), static_cast<int>(std::floor(at.x())));
    } else if (tool_ == RangeTool::kLasso) {
      lasso_xs_.push_back(static_cast<float>(at.x()));
      lasso_ys_.push_back(static_cast<float>(at.y()));
      update();
    }
  }
  if (dragging_) {
    const QPointF delta = event->localPos() - press_pos_;
    if (dragged_ || std::hypot(delta.x(), delta.y()) > kDragThreshold) {
      dragged_ = true;
      offset_ = press_offset_ + delta;
      update();
      emit viewChanged();
    }
  }
  emit pixelHovered(pixelAt(event->localPos()));
}

void RangeImageView::mousePressEvent(QMouseEvent* event) {
  if (tool_ == RangeTool::kFill && event->button() == Qt::LeftButton && !image_.isNull()) {
    const QPointF at = imagePosition(event->localPos());
    emit fillRequested(static_cast<int>(std::floor(at.y())), static_cast<int>(std::floor(at.x())),
                       event->modifiers());
    return;
  }
  if (tool_ != RangeTool::kNone && event->button() == Qt::LeftButton && !image_.isNull()) {
    drawing_ = true;
    const QPointF at = imagePosition(event->localPos());
    if (tool_ == RangeTool::kBrush) {
      emit brushPressed(static_cast<int>(std::floor(at.y())), static_cast<int>(std::floor(at.x())),
                        event->modifiers());
    } else {
      lasso_xs_.assign(1, static_cast<float>(at.x()));
      lasso_ys_.assign(1, static_cast<float>(at.y()));
    }
    return;
  }
  if (event->button() != Qt::LeftButton && event->button() != Qt::MiddleButton) return;
  dragging_ = true;
  dragged_ = false;
  press_pos_ = event->localPos();
  press_offset_ = offset_;
}

void RangeImageView::mouseReleaseEvent(QMouseEvent* event) {
  if (drawing_ && event->button() == Qt::LeftButton) {
    drawing_ = false;
    if (tool_ == RangeTool::kBrush) {
      emit brushReleased();
    } else if (tool_ == RangeTool::kLasso) {
      std::vector<float> xs, ys;
      xs.swap(lasso_xs_);
      ys.swap(lasso_ys_);
      update();
      if (xs.size() >= 3) emit lassoFinished(std::move(xs), std::move(ys), event->modifiers());
    }
    return;
  }
  const bool was_click = dragging_ && !dragged_ && event->button() == Qt::LeftButton;
  dragging_ = false;
  if (was_click) emit pixelClicked(pixelAt(event->localPos()));
}

void RangeImageView::wheelEvent(QWheelEvent* event) {
  if (tool_ != RangeTool::kNone && (event->modifiers() & Qt::ControlModifier)) {
    const int steps = event->angleDelta().y() / 120;
    if (steps != 0) emit brushRadiusWheel(steps);
    event->accept();
    return;
  }
  const double steps = event->angleDelta().y() / 120.0;
  setZoom(zoom_ * std::pow(1.25, steps), event->position());
  event->accept();
}

void RangeImageView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  // The base scale may change with the width (fit, or a whole multiple): keep the middle.
  emit viewChanged();
}

void RangeImageView::leaveEvent(QEvent*) {
  cursor_ = QPointF(-1.0, -1.0);
  if (tool_ != RangeTool::kNone) update();
  emit pixelHovered(-1);
}

}  // namespace lps
