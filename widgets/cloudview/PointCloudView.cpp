#include "widgets/cloudview/PointCloudView.h"

#include <QVTKInteractor.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkIntArray.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <QMouseEvent>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <cstring>

#include "widgets/cloudview/InstanceBoxOverlay.h"
#include "widgets/cloudview/ToolOutlineOverlay.h"
#include "widgets/cloudview/VtkActors.h"

namespace lps {

namespace {

constexpr double kClickTolerancePx = 4.0;  // a press that moves less than this is a click
constexpr double kPickTolerancePx = 6.0;   // how far from the cursor a picked point may appear
const char* kIdsArray = "point_ids";

// Overlays are drawn over the cloud at the same positions, so pull them towards the camera.
void drawOnTop(vtkActor* actor, double offset = -20.0) {
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
  mapper->SetResolveCoincidentTopologyToPolygonOffset();
  mapper->SetRelativeCoincidentTopologyPointOffsetParameter(offset);
}

// The hovered point: a white square in a black frame, of a fixed size whatever the cloud's point
// size, so that it stands out on every class colour (magenta, the old marker, is road's).
constexpr double kHoverCorePixels = 7.0;
constexpr double kHoverHaloPixels = 13.0;

}  // namespace

PointCloudView::PointCloudView(QWidget* parent) : QVTKOpenGLNativeWidget(parent) {
  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  // Multisampling multiplies the fragment work of software GL; points do not need it.
  window_->SetMultiSamples(0);
  setRenderWindow(window_);
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  window_->AddRenderer(renderer_);
  setBackgroundColour(background_);

  cloud_ = vtkSmartPointer<vtkPolyData>::New();
  cloud_actor_ = makeUnlitActor(cloud_);
  highlight_ = vtkSmartPointer<vtkPolyData>::New();
  highlight_halo_actor_ = makeUnlitActor(highlight_);
  highlight_halo_actor_->GetMapper()->ScalarVisibilityOff();
  highlight_halo_actor_->GetProperty()->SetColor(0.0, 0.0, 0.0);
  highlight_halo_actor_->GetProperty()->SetPointSize(kHoverHaloPixels * devicePixelRatioF());
  drawOnTop(highlight_halo_actor_, -30.0);
  highlight_actor_ = makeUnlitActor(highlight_);
  highlight_actor_->GetMapper()->ScalarVisibilityOff();
  highlight_actor_->GetProperty()->SetColor(1.0, 1.0, 1.0);
  highlight_actor_->GetProperty()->SetPointSize(kHoverCorePixels * devicePixelRatioF());
  drawOnTop(highlight_actor_, -40.0);
  selection_ = vtkSmartPointer<vtkPolyData>::New();
  selection_actor_ = makeUnlitActor(selection_);
  selection_actor_->GetMapper()->ScalarVisibilityOff();
  selection_actor_->GetProperty()->SetColor(1.0, 0.9, 0.0);
  drawOnTop(selection_actor_);
  origin_actor_ = makeSensorOriginMarker();
  for (vtkActor* actor : {cloud_actor_.Get(), origin_actor_.Get(), selection_actor_.Get(),
                          highlight_halo_actor_.Get(), highlight_actor_.Get()}) {
    renderer_->AddActor(actor);
  }
  boxes_ = std::make_unique<InstanceBoxOverlay>(renderer_);
  outline_ = std::make_unique<ToolOutlineOverlay>(renderer_, devicePixelRatioF());
  setPointSize(point_size_);
  applyCameraPreset(CameraPreset::kOrbit, 0.0);

  // Trackball camera (rotate, pan with shift, wheel zoom); its start and end of interaction
  // switch the sparse cloud on and off.
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  interactor()->SetInteractorStyle(style);
  style->AddObserver(vtkCommand::StartInteractionEvent, this, &PointCloudView::onStartInteraction);
  style->AddObserver(vtkCommand::EndInteractionEvent, this, &PointCloudView::onEndInteraction);

  orbit_timer_.setInterval(40);
  connect(&orbit_timer_, &QTimer::timeout, this, &PointCloudView::orbitStep);
  render_timer_.setSingleShot(true);
  render_timer_.setInterval(0);
  connect(&render_timer_, &QTimer::timeout, this, &PointCloudView::renderNow);
}

PointCloudView::~PointCloudView() = default;

void PointCloudView::setScan(const ViewedScanPtr& scan) {
  scan_ = scan;
  visible_.clear();
  const std::size_t n = scan_ ? scan_->pointCount() : 0;
  auto coords = vtkSmartPointer<vtkFloatArray>::New();
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(static_cast<vtkIdType>(n));
  float* xyz = coords->GetPointer(0);
  for (std::size_t i = 0; i < n; ++i) {
    const LidarPoint& p = scan_->scan.points[i];
    // Non-finite points keep their slot (indices stay those of the file) but are not drawn.
    const bool finite = p.isFinite();
    xyz[3 * i] = finite ? p.x : 0.f;
    xyz[3 * i + 1] = finite ? p.y : 0.f;
    xyz[3 * i + 2] = finite ? p.z : 0.f;
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coords);
  cloud_->SetPoints(points);
  rebuildCells();
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(static_cast<vtkIdType>(n));
  colours->FillValue(160);
  cloud_->GetPointData()->SetScalars(colours);
  cloud_->Modified();
  setOverlayPoints(highlight_, {});
  setOverlayPoints(selection_, {});
}

void PointCloudView::setPointColours(const std::vector<Rgb>& colours) {
  auto* array = vtkUnsignedCharArray::SafeDownCast(cloud_->GetPointData()->GetScalars());
  if (!array || static_cast<std::size_t>(array->GetNumberOfTuples()) != colours.size()) return;
  static_assert(sizeof(Rgb) == 3, "Rgb must be three packed bytes");
  std::memcpy(array->GetPointer(0), colours.data(), colours.size() * 3);
  array->Modified();
}

void PointCloudView::updatePointColours(const std::vector<uint32_t>& points,
                                        const std::vector<Rgb>& colours) {
  auto* array = vtkUnsignedCharArray::SafeDownCast(cloud_->GetPointData()->GetScalars());
  if (!array || points.size() != colours.size()) return;
  const std::size_t n = static_cast<std::size_t>(array->GetNumberOfTuples());
  unsigned char* data = array->GetPointer(0);
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (points[k] >= n) continue;
    std::memcpy(data + 3 * std::size_t(points[k]), &colours[k], 3);
  }
  array->Modified();
}

void PointCloudView::setVisiblePoints(const std::vector<uint8_t>& visible) {
  if (!scan_) return;
  visible_ = visible;
  rebuildCells();
}

void PointCloudView::rebuildCells() {
  const std::size_t n = scan_ ? scan_->pointCount() : 0;
  const bool use_mask = visible_.size() == n;
  std::vector<vtkIdType> ids;
  ids.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if ((!use_mask || visible_[i]) && scan_->scan.points[i].isFinite()) {
      ids.push_back(static_cast<vtkIdType>(i));
    }
  }
  full_cells_ = makeVertexCell(ids);
  // Every k-th drawn point, spread over the whole scan because file order walks the rows.
  const std::size_t stride =
      std::max<std::size_t>(1, (ids.size() + interactive_budget_ - 1) / interactive_budget_);
  std::vector<vtkIdType> sparse;
  sparse.reserve(ids.size() / stride + 1);
  for (std::size_t i = 0; i < ids.size(); i += stride) sparse.push_back(ids[i]);
  interactive_cells_ = makeVertexCell(sparse);
  cloud_->SetVerts(interacting_ ? interactive_cells_ : full_cells_);
  cloud_->Modified();
}

void PointCloudView::setInteractivePointBudget(std::size_t points) {
  interactive_budget_ = std::max<std::size_t>(1000, points);
  rebuildCells();
}

void PointCloudView::setInteracting(bool interacting) {
  if (interacting == interacting_) return;
  interacting_ = interacting;
  if (full_cells_) {
    cloud_->SetVerts(interacting_ ? interactive_cells_ : full_cells_);
    cloud_->Modified();
  }
  boxes_->setTagsHeldBack(interacting_);
  if (!interacting_) requestRender();
}

void PointCloudView::setOverlayPoints(vtkPolyData* overlay, const std::vector<int32_t>& points) {
  auto coords = vtkSmartPointer<vtkPoints>::New();
  auto ids = vtkSmartPointer<vtkIntArray>::New();
  ids->SetName(kIdsArray);
  std::vector<vtkIdType> cell;
  const std::size_t n = scan_ ? scan_->pointCount() : 0;
  for (int32_t p : points) {
    if (p < 0 || static_cast<std::size_t>(p) >= n) continue;
    const LidarPoint& q = scan_->scan.points[p];
    if (!q.isFinite()) continue;
    cell.push_back(coords->InsertNextPoint(q.x, q.y, q.z));
    ids->InsertNextValue(p);
  }
  overlay->SetPoints(coords);
  overlay->SetVerts(makeVertexCell(cell));
  overlay->GetPointData()->Initialize();
  overlay->GetPointData()->AddArray(ids);
  overlay->Modified();
}

std::vector<int32_t> PointCloudView::overlayIds(vtkPolyData* overlay) {
  std::vector<int32_t> out;
  auto* ids = vtkIntArray::SafeDownCast(overlay->GetPointData()->GetArray(kIdsArray));
  if (!ids) return out;
  for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i) out.push_back(ids->GetValue(i));
  return out;
}

void PointCloudView::setHighlightedPoints(const std::vector<int32_t>& points) {
  setOverlayPoints(highlight_, points);
}

void PointCloudView::setSelectedPoints(const std::vector<int32_t>& points) {
  setOverlayPoints(selection_, points);
}

std::vector<int32_t> PointCloudView::highlightedPointIds() const { return overlayIds(highlight_); }
std::vector<int32_t> PointCloudView::selectedPointIds() const { return overlayIds(selection_); }

std::vector<int32_t> PointCloudView::shownPointIds() const {
  std::vector<int32_t> out;
  vtkCellArray* verts = full_cells_;
  if (!verts) return out;
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (vtkIdType c = 0; c < verts->GetNumberOfCells(); ++c) {
    verts->GetCellAtId(c, count, ids);
    for (vtkIdType i = 0; i < count; ++i) out.push_back(static_cast<int32_t>(ids[i]));
  }
  return out;
}

void PointCloudView::setInstanceBoxes(const std::vector<InstanceBox>& boxes,
                                      const LabelSchema& schema) {
  boxes_->setBoxes(boxes, schema);
}

void PointCloudView::setBoxesVisible(bool visible) { boxes_->setVisible(visible); }

bool PointCloudView::boxesVisible() const { return boxes_->visible(); }

std::size_t PointCloudView::boxCount() const { return boxes_->count(); }

void PointCloudView::setPointSize(double pixels) {
  point_size_ = std::clamp(pixels, 1.0, 12.0);
  cloud_actor_->GetProperty()->SetPointSize(point_size_);
  selection_actor_->GetProperty()->SetPointSize(point_size_ + 4.0);
}

void PointCloudView::setBackgroundColour(const QColor& colour) {
  background_ = colour;
  renderer_->SetBackground(colour.redF(), colour.greenF(), colour.blueF());
}

void PointCloudView::applyCameraPreset(CameraPreset preset, double orbit_degrees) {
  setCamera(cameraPose(preset, orbit_degrees));
}

CameraPose PointCloudView::currentCamera() const {
  vtkCamera* camera = renderer_->GetActiveCamera();
  CameraPose pose;
  camera->GetPosition(pose.position.data());
  camera->GetFocalPoint(pose.focal_point.data());
  camera->GetViewUp(pose.view_up.data());
  return pose;
}

void PointCloudView::setCamera(const CameraPose& pose) {
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->SetPosition(pose.position.data());
  camera->SetFocalPoint(pose.focal_point.data());
  camera->SetViewUp(pose.view_up.data());
  camera->SetViewAngle(40.0);
  // Fixed clipping range: the whole 80 m scan, no reset that would follow outliers.
  camera->SetClippingRange(0.5, 400.0);
}

void PointCloudView::setOrbiting(bool orbiting) {
  setInteracting(orbiting);
  if (orbiting) {
    orbit_timer_.start();
  } else {
    orbit_timer_.stop();
  }
}

void PointCloudView::onStartInteraction() { setInteracting(true); }
void PointCloudView::onEndInteraction() { setInteracting(false); }

void PointCloudView::orbitStep() {
  renderer_->GetActiveCamera()->Azimuth(1.5);
  renderNow();
}

void PointCloudView::renderNow() {
  render_timer_.stop();
  window_->Render();
}

void PointCloudView::requestRender() {
  if (!render_timer_.isActive()) render_timer_.start();
}

vtkRenderer* PointCloudView::renderer() const { return renderer_; }

Ray PointCloudView::rayAt(QPointF widget_pos) const {
  const double ratio = devicePixelRatioF();
  const double x = widget_pos.x() * ratio;
  const double y = (height() - widget_pos.y()) * ratio;  // VTK's display origin is bottom-left
  double far[4];
  renderer_->SetDisplayPoint(x, y, 1.0);
  renderer_->DisplayToWorld();
  renderer_->GetWorldPoint(far);
  Ray ray;
  renderer_->GetActiveCamera()->GetPosition(ray.origin.data());
  for (int a = 0; a < 3; ++a) ray.direction[a] = far[a] / far[3] - ray.origin[a];
  return ray;
}

int32_t PointCloudView::pickAt(QPointF widget_pos) const {
  if (!scan_) return -1;
  // The tolerance is a few screen pixels, turned into an angle with the camera's view angle.
  const double view_angle = renderer_->GetActiveCamera()->GetViewAngle() * M_PI / 180.0;
  const double tolerance = view_angle * kPickTolerancePx / std::max(1, height());
  return pickPointAlongRay(scan_->scan.points, visible_, rayAt(widget_pos), tolerance);
}

QPointF PointCloudView::widgetPositionOf(int32_t point) const {
  if (!scan_ || point < 0 || static_cast<std::size_t>(point) >= scan_->pointCount()) {
    return QPointF(-1, -1);
  }
  const LidarPoint& p = scan_->scan.points[point];
  renderer_->SetWorldPoint(p.x, p.y, p.z, 1.0);
  renderer_->WorldToDisplay();
  double display[3];
  renderer_->GetDisplayPoint(display);
  const double ratio = devicePixelRatioF();
  return QPointF(display[0] / ratio, height() - display[1] / ratio);
}

void PointCloudView::setTool(CloudTool tool) {
  tool_ = tool;
  drawing_ = false;
  outline_->hide();
  requestRender();
  setCursor(tool == CloudTool::kNone ? Qt::ArrowCursor : Qt::CrossCursor);
}

ScreenProjection PointCloudView::projectDrawnPoints() const {
  const double ratio = devicePixelRatioF();
  const int w = static_cast<int>(std::lround(width() * ratio));
  const int h = static_cast<int>(std::lround(height() * ratio));
  if (!scan_) return ScreenProjection{w, h, {}, {}, {}};
  vtkMatrix4x4* m = renderer_->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
      static_cast<double>(w) / std::max(1, h), -1, 1);
  std::array<double, 16> world_to_clip{};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) world_to_clip[4 * r + c] = m->GetElement(r, c);
  }
  return projectToScreen(scan_->scan.points, world_to_clip, w, h, visible_);
}

DepthBuffer PointCloudView::renderedDepth() {
  renderNow();
  DepthBuffer buffer;
  const int* size = window_->GetSize();
  buffer.width = size[0];
  buffer.height = size[1];
  buffer.values.assign(static_cast<std::size_t>(buffer.width) * buffer.height, 1.f);
  double range[2];
  renderer_->GetActiveCamera()->GetClippingRange(range);
  buffer.near_plane = range[0];
  buffer.far_plane = range[1];
  if (buffer.values.empty()) return buffer;
  makeCurrent();
  window_->GetZbufferData(0, 0, buffer.width - 1, buffer.height - 1, buffer.values.data());
  doneCurrent();
  return buffer;
}

// The VTK widget hands every mouse event to its interactor in event(), before the mouse*Event
// handlers run; a tool's left-button drag must not reach it, or the camera turns while drawing.
bool PointCloudView::event(QEvent* event) {
  if (tool_ != CloudTool::kNone) {
    switch (event->type()) {
      case QEvent::MouseButtonPress: {
        auto* mouse = static_cast<QMouseEvent*>(event);
        if (mouse->button() == Qt::LeftButton && scan_) {
          toolPress(*mouse);
          return true;
        }
        break;
      }
      case QEvent::MouseMove:
        if (drawing_) {
          toolMove(*static_cast<QMouseEvent*>(event));
          return true;
        }
        if (tool_ == CloudTool::kBrush) {  // the brush outline follows the hovering cursor
          showToolOutline(static_cast<QMouseEvent*>(event)->localPos());
        }
        break;
      case QEvent::Leave:
        if (!drawing_ && outline_->visible()) {
          outline_->hide();
          requestRender();
        }
        break;
      case QEvent::MouseButtonRelease: {
        auto* mouse = static_cast<QMouseEvent*>(event);
        if (drawing_ && mouse->button() == Qt::LeftButton) {
          toolRelease(*mouse);
          return true;
        }
        break;
      }
      case QEvent::Wheel: {
        auto* wheel = static_cast<QWheelEvent*>(event);
        if (wheel->modifiers() & Qt::ControlModifier) {
          const int steps = wheel->angleDelta().y() / 120;
          if (steps != 0) emit brushRadiusWheel(steps);
          return true;
        }
        break;
      }
      default:
        break;
    }
  }
  return QVTKOpenGLNativeWidget::event(event);
}

void PointCloudView::toolPress(const QMouseEvent& event) {
  drawing_ = true;
  const QPointF pos = event.localPos();
  lasso_xs_.assign(1, static_cast<float>(pos.x()));
  lasso_ys_.assign(1, static_cast<float>(pos.y()));
  showToolOutline(pos);
  if (tool_ == CloudTool::kBrush) emit brushPressed(pos, event.modifiers());
}

void PointCloudView::toolMove(const QMouseEvent& event) {
  const QPointF pos = event.localPos();
  if (tool_ == CloudTool::kBrush) {
    emit brushMoved(pos);
  } else {
    lasso_xs_.push_back(static_cast<float>(pos.x()));
    lasso_ys_.push_back(static_cast<float>(pos.y()));
    if (tool_ == CloudTool::kBox) {
      emit boxMoved(QRectF(QPointF(lasso_xs_.front(), lasso_ys_.front()), pos).normalized());
    } else if (tool_ == CloudTool::kLasso && lasso_xs_.size() >= 3) {
      emit lassoMoved(lasso_xs_, lasso_ys_);
    }
  }
  showToolOutline(pos);
}

void PointCloudView::setBrushOutlineRadius(double widget_pixels) {
  brush_outline_radius_ = widget_pixels;
  if (tool_ == CloudTool::kBrush && outline_->visible()) showToolOutline(outline_cursor_);
}

void PointCloudView::showToolOutline(QPointF pos) {
  outline_cursor_ = pos;
  outline_->setDevicePixelRatio(devicePixelRatioF());
  if (tool_ == CloudTool::kBrush) {
    outline_->showCircle(pos, brush_outline_radius_);
  } else if (tool_ == CloudTool::kBox) {
    outline_->showBox(QRectF(QPointF(lasso_xs_.front(), lasso_ys_.front()), pos));
  } else if (tool_ == CloudTool::kLasso) {
    outline_->showPolygon(lasso_xs_, lasso_ys_);
  }
  requestRender();
}

void PointCloudView::toolRelease(const QMouseEvent& event) {
  drawing_ = false;
  if (tool_ == CloudTool::kBrush) {
    showToolOutline(event.localPos());  // stays as the hover outline
  } else {
    outline_->hide();
    requestRender();
  }
  const QPointF pos = event.localPos();
  if (tool_ == CloudTool::kBrush) {
    emit brushReleased();
  } else if (tool_ == CloudTool::kBox) {
    emit boxFinished(QRectF(QPointF(lasso_xs_.front(), lasso_ys_.front()), pos).normalized(),
                     event.modifiers());
  } else if (tool_ == CloudTool::kLasso && lasso_xs_.size() >= 3) {
    emit lassoFinished(std::move(lasso_xs_), std::move(lasso_ys_), event.modifiers());
  }
  lasso_xs_.clear();
  lasso_ys_.clear();
}

void PointCloudView::mousePressEvent(QMouseEvent* event) {
  press_pos_ = event->localPos();
  press_left_ = event->button() == Qt::LeftButton;
  QVTKOpenGLNativeWidget::mousePressEvent(event);
}

void PointCloudView::mouseReleaseEvent(QMouseEvent* event) {
  QVTKOpenGLNativeWidget::mouseReleaseEvent(event);
  const QPointF delta = event->localPos() - press_pos_;
  if (press_left_ && event->button() == Qt::LeftButton &&
      std::hypot(delta.x(), delta.y()) < kClickTolerancePx) {
    emit pointPicked(pickAt(event->localPos()));
  }
  press_left_ = false;
}

}  // namespace lps
