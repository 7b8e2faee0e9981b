#pragma once
// What an editing tool is about to touch, drawn over the 3D view while the user drags: the brush
// circle, the lasso polygon (closed back to its first vertex) or the box. Positions are widget
// coordinates (origin top-left, logical pixels), as the tools receive them.

#include <vtkSmartPointer.h>

#include <QPointF>
#include <QRectF>
#include <vector>

class vtkActor2D;
class vtkPolyData;
class vtkRenderer;

namespace lps {

class ToolOutlineOverlay {
 public:
  ToolOutlineOverlay(vtkRenderer* renderer, double device_pixel_ratio);
  ~ToolOutlineOverlay();

  void showCircle(QPointF centre, double radius);
  void showPolygon(const std::vector<float>& xs, const std::vector<float>& ys);
  void showBox(QRectF box);
  void hide();
  void setDevicePixelRatio(double ratio) { ratio_ = ratio; }

  bool visible() const;
  // The outline's vertices in widget coordinates (the last equals the first: it is closed).
  const std::vector<QPointF>& vertices() const { return vertices_; }

 private:
  void show(std::vector<QPointF> vertices);

  vtkRenderer* renderer_;
  double ratio_;
  vtkSmartPointer<vtkPolyData> outline_;
  vtkSmartPointer<vtkActor2D> actor_;
  std::vector<QPointF> vertices_;
};

}  // namespace lps
