#include "widgets/cloudview/ToolOutlineOverlay.h"

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>

namespace lps {

namespace {
// Enough segments that a 200-pixel brush still looks round.
constexpr int kCircleSegments = 64;
}  // namespace

ToolOutlineOverlay::ToolOutlineOverlay(vtkRenderer* renderer, double device_pixel_ratio)
    : renderer_(renderer), ratio_(device_pixel_ratio) {
  outline_ = vtkSmartPointer<vtkPolyData>::New();
  outline_->SetPoints(vtkSmartPointer<vtkPoints>::New());
  outline_->SetLines(vtkSmartPointer<vtkCellArray>::New());
  auto mapper = vtkSmartPointer<vtkPolyDataMapper2D>::New();
  mapper->SetInputData(outline_);
  actor_ = vtkSmartPointer<vtkActor2D>::New();
  actor_->SetMapper(mapper);
  actor_->GetProperty()->SetColor(1.0, 1.0, 1.0);
  actor_->GetProperty()->SetLineWidth(1.5);
  actor_->VisibilityOff();
  renderer_->AddActor2D(actor_);
}

ToolOutlineOverlay::~ToolOutlineOverlay() { renderer_->RemoveActor2D(actor_); }

void ToolOutlineOverlay::showCircle(QPointF centre, double radius) {
  std::vector<QPointF> v;
  const double r = std::max(1.0, radius);
  for (int i = 0; i <= kCircleSegments; ++i) {
    const double a = 2.0 * M_PI * (i % kCircleSegments) / kCircleSegments;
    v.emplace_back(centre.x() + r * std::cos(a), centre.y() + r * std::sin(a));
  }
  show(std::move(v));
}

void ToolOutlineOverlay::showPolygon(const std::vector<float>& xs, const std::vector<float>& ys) {
  std::vector<QPointF> v;
  const std::size_t n = std::min(xs.size(), ys.size());
  for (std::size_t i = 0; i < n; ++i) v.emplace_back(xs[i], ys[i]);
  if (!v.empty()) v.push_back(v.front());
  show(std::move(v));
}

void ToolOutlineOverlay::showBox(QRectF box) {
  const QRectF b = box.normalized();
  show({b.topLeft(), b.topRight(), b.bottomRight(), b.bottomLeft(), b.topLeft()});
}

void ToolOutlineOverlay::hide() {
  vertices_.clear();
  actor_->VisibilityOff();
}

bool ToolOutlineOverlay::visible() const { return actor_->GetVisibility() != 0; }

void ToolOutlineOverlay::show(std::vector<QPointF> vertices) {
  vertices_ = std::move(vertices);
  if (vertices_.size() < 2) {
    actor_->VisibilityOff();
    return;
  }
  // VTK's display coordinates are device pixels with the origin at the bottom left.
  int viewport_height = renderer_->GetSize()[1];
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto line = vtkSmartPointer<vtkCellArray>::New();
  line->InsertNextCell(static_cast<vtkIdType>(vertices_.size()));
  for (const QPointF& p : vertices_) {
    line->InsertCellPoint(
        points->InsertNextPoint(p.x() * ratio_, viewport_height - p.y() * ratio_, 0.0));
  }
  outline_->SetPoints(points);
  outline_->SetLines(line);
  outline_->Modified();
  actor_->VisibilityOn();
}

}  // namespace lps
