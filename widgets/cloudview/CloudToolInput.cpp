#include "widgets/cloudview/CloudToolInput.h"

#include <QMouseEvent>
#include <QWheelEvent>

#include "widgets/cloudview/ToolOutlineOverlay.h"

namespace lps {

CloudToolInput::CloudToolInput(vtkRenderer* renderer, double device_pixel_ratio,
                               std::function<void()> request_render, QObject* parent)
    : QObject(parent),
      outline_(std::make_unique<ToolOutlineOverlay>(renderer, device_pixel_ratio)),
      request_render_(std::move(request_render)) {}

CloudToolInput::~CloudToolInput() = default;

void CloudToolInput::setTool(CloudTool tool) {
  tool_ = tool;
  drawing_ = false;
  outline_->hide();
  request_render_();
}

void CloudToolInput::setDevicePixelRatio(double ratio) { outline_->setDevicePixelRatio(ratio); }

void CloudToolInput::setBrushOutlineRadius(double widget_pixels) {
  brush_outline_radius_ = widget_pixels;
  if (tool_ == CloudTool::kBrush && outline_->visible()) showOutline(outline_cursor_);
}

bool CloudToolInput::handleEvent(QEvent* event, bool can_start) {
  if (tool_ == CloudTool::kNone) return false;
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::LeftButton || !can_start) return false;
      press(*mouse);
      return true;
    }
    case QEvent::MouseMove:
      if (drawing_) {
        move(*static_cast<QMouseEvent*>(event));
        return true;
      }
      if (tool_ == CloudTool::kBrush) {  // the brush outline follows the hovering cursor
        showOutline(static_cast<QMouseEvent*>(event)->localPos());
      }
      return false;
    case QEvent::Leave:
      if (!drawing_ && outline_->visible()) {
        outline_->hide();
        request_render_();
      }
      return false;
    case QEvent::MouseButtonRelease: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (!drawing_ || mouse->button() != Qt::LeftButton) return false;
      release(*mouse);
      return true;
    }
    case QEvent::Wheel: {
      auto* wheel = static_cast<QWheelEvent*>(event);
      if (!(wheel->modifiers() & Qt::ControlModifier)) return false;
      const int steps = wheel->angleDelta().y() / 120;
      if (steps != 0) emit brushRadiusWheel(steps);
      return true;
    }
    default:
      return false;
  }
}

QRectF CloudToolInput::boxTo(QPointF pos) const {
  return QRectF(QPointF(xs_.front(), ys_.front()), pos).normalized();
}

void CloudToolInput::press(const QMouseEvent& event) {
  drawing_ = true;
  const QPointF pos = event.localPos();
  xs_.assign(1, static_cast<float>(pos.x()));
  ys_.assign(1, static_cast<float>(pos.y()));
  showOutline(pos);
  if (tool_ == CloudTool::kBrush) emit brushPressed(pos, event.modifiers());
}

void CloudToolInput::move(const QMouseEvent& event) {
  const QPointF pos = event.localPos();
  if (tool_ == CloudTool::kBrush) {
    emit brushMoved(pos);
  } else {
    xs_.push_back(static_cast<float>(pos.x()));
    ys_.push_back(static_cast<float>(pos.y()));
    if (tool_ == CloudTool::kBox) {
      emit boxMoved(boxTo(pos));
    } else if (tool_ == CloudTool::kLasso && xs_.size() >= 3) {
      emit lassoMoved(xs_, ys_);
    }
  }
  showOutline(pos);
}

void CloudToolInput::release(const QMouseEvent& event) {
  drawing_ = false;
  const QPointF pos = event.localPos();
  if (tool_ == CloudTool::kBrush) {
    showOutline(pos);  // stays as the hover outline
  } else {
    outline_->hide();
    request_render_();
  }
  if (tool_ == CloudTool::kBrush) {
    emit brushReleased();
  } else if (tool_ == CloudTool::kBox) {
    emit boxFinished(boxTo(pos), event.modifiers());
  } else if (tool_ == CloudTool::kLasso && xs_.size() >= 3) {
    emit lassoFinished(std::move(xs_), std::move(ys_), event.modifiers());
  }
  xs_.clear();
  ys_.clear();
}

void CloudToolInput::showOutline(QPointF pos) {
  outline_cursor_ = pos;
  if (tool_ == CloudTool::kBrush) {
    outline_->showCircle(pos, brush_outline_radius_);
  } else if (tool_ == CloudTool::kBox) {
    outline_->showBox(QRectF(QPointF(xs_.front(), ys_.front()), pos));
  } else if (tool_ == CloudTool::kLasso) {
    outline_->showPolygon(xs_, ys_);
  }
  request_render_();
}

}  // namespace lps
