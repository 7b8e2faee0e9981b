#pragma once
// The left-button tool strokes of the 3D view: brush, lasso and box. It takes the widget's mouse
// events before VTK's interactor sees them (else the camera turns while the user draws), keeps
// the stroke's shape so far, draws the tool's outline and reports the strokes in widget
// coordinates (origin top-left, logical pixels). The camera keeps the middle and right buttons.

#include <QObject>
#include <QPointF>
#include <QRectF>
#include <functional>
#include <memory>
#include <vector>

class QEvent;
class QMouseEvent;
class vtkRenderer;

namespace lps {

class ToolOutlineOverlay;

// What the left button does.
enum class CloudTool { kNone, kBrush, kLasso, kBox };

class CloudToolInput : public QObject {
  Q_OBJECT
 public:
  // `request_render` asks the view for a frame after the outline changed.
  CloudToolInput(vtkRenderer* renderer, double device_pixel_ratio,
                 std::function<void()> request_render, QObject* parent = nullptr);
  ~CloudToolInput() override;

  void setTool(CloudTool tool);
  CloudTool tool() const { return tool_; }
  bool drawing() const { return drawing_; }
  // Radius of the brush outline drawn around the cursor, in widget pixels.
  void setBrushOutlineRadius(double widget_pixels);
  void setDevicePixelRatio(double ratio);
  const ToolOutlineOverlay& outline() const { return *outline_; }

  // True when the event was a stroke's and must not reach the camera. A press starts a stroke
  // only when `can_start` (the view has a scan).
  bool handleEvent(QEvent* event, bool can_start);

 signals:
  void brushPressed(QPointF pos, Qt::KeyboardModifiers modifiers);
  void brushMoved(QPointF pos);
  void brushReleased();
  void lassoFinished(std::vector<float> xs, std::vector<float> ys, Qt::KeyboardModifiers modifiers);
  void boxFinished(QRectF box, Qt::KeyboardModifiers modifiers);
  // The shape so far while the button is held, for a preview.
  void boxMoved(QRectF box);
  void lassoMoved(std::vector<float> xs, std::vector<float> ys);
  void brushRadiusWheel(int steps);  // Ctrl + wheel while a tool is active

 private:
  void press(const QMouseEvent& event);
  void move(const QMouseEvent& event);
  void release(const QMouseEvent& event);
  void showOutline(QPointF pos);
  QRectF boxTo(QPointF pos) const;

  std::unique_ptr<ToolOutlineOverlay> outline_;
  std::function<void()> request_render_;
  CloudTool tool_ = CloudTool::kNone;
  bool drawing_ = false;
  double brush_outline_radius_ = 10.0;
  QPointF outline_cursor_;  // where the outline was last drawn for
  std::vector<float> xs_, ys_;
};

}  // namespace lps
