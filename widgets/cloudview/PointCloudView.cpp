#include "widgets/cloudview/PointCloudView.h"

#include <QVTKInteractor.h>
#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkIntArray.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <QMouseEvent>
#include <algorithm>
#include <cmath>
#include <cstring>

#include "widgets/cloudview/InstanceBoxOverlay.h"
#include "widgets/cloudview/SoftwareGlHeap.h"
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
  keepFreedHeapBetweenFrames();
  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  // Multisampling multiplies the fragment work of software GL; points do not need it.
  window_->SetMultiSamples(0);
  setRenderWindow(window_);
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  // The standard passes, whose translucent step blends the (few, small) tag quads straight over
  // the image; without a pass VTK 9.1 renders translucent props through its order-independent
  // transparency pass, several full-viewport passes per frame in software GL (6 ms of 55 with
  // the 14 tags of 00/000000 in lps-studio's window, bench_studio).
  renderer_->SetPass(vtkSmartPointer<vtkRenderStepsPass>::New());
  window_->AddRenderer(renderer_);
  camera_ = std::make_unique<CloudCamera>(renderer_);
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
  tools_ =
      std::make_unique<CloudToolInput>(renderer_, devicePixelRatioF(), [this] { requestRender(); });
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

CameraPose PointCloudView::currentCamera() const { return camera_->pose(); }

void PointCloudView::setCamera(const CameraPose& pose) { camera_->setPose(pose); }

bool PointCloudView::frameBox(const PointBounds& box) {
  if (!camera_->frameBox(box)) return false;
  requestRender();
  return true;
}

void PointCloudView::orbitCamera(double azimuth_degrees, double elevation_degrees) {
  camera_->orbit(azimuth_degrees, elevation_degrees);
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
  camera_->orbit(1.5);
  renderNow();
}

void PointCloudView::renderNow() {
  render_timer_.stop();
  window_->Render();
}

void PointCloudView::requestRender() {
  if (!render_timer_.isActive()) render_timer_.start();
}

Ray PointCloudView::rayAt(QPointF widget_pos) const {
  const double ratio = devicePixelRatioF();
  // VTK's display origin is bottom-left.
  return camera_->rayThrough(widget_pos.x() * ratio, (height() - widget_pos.y()) * ratio);
}

int32_t PointCloudView::pickAt(QPointF widget_pos) const {
  if (!scan_) return -1;
  // The tolerance is a few screen pixels, turned into an angle with the camera's view angle.
  const double tolerance = camera_->viewAngleRadians() * kPickTolerancePx / std::max(1, height());
  return pickPointAlongRay(scan_->scan.points, visible_, rayAt(widget_pos), tolerance);
}

QPointF PointCloudView::widgetPositionOf(int32_t point) const {
  if (!scan_ || point < 0 || static_cast<std::size_t>(point) >= scan_->pointCount()) {
    return QPointF(-1, -1);
  }
  const LidarPoint& p = scan_->scan.points[point];
  const std::array<double, 3> display = camera_->toDisplay(p.x, p.y, p.z);
  const double ratio = devicePixelRatioF();
  return QPointF(display[0] / ratio, height() - display[1] / ratio);
}

void PointCloudView::setTool(CloudTool tool) {
  tools_->setTool(tool);
  setCursor(tool == CloudTool::kNone ? Qt::ArrowCursor : Qt::CrossCursor);
}

ScreenProjection PointCloudView::projectDrawnPoints() const {
  const double ratio = devicePixelRatioF();
  const int w = static_cast<int>(std::lround(width() * ratio));
  const int h = static_cast<int>(std::lround(height() * ratio));
  if (!scan_) return ScreenProjection{w, h, {}, {}, {}};
  const std::array<double, 16> world_to_clip =
      camera_->worldToClip(static_cast<double>(w) / std::max(1, h));
  return projectToScreen(scan_->scan.points, world_to_clip, w, h, visible_);
}

DepthBuffer PointCloudView::renderedDepth() {
  renderNow();
  DepthBuffer buffer;
  const int* size = window_->GetSize();
  buffer.width = size[0];
  buffer.height = size[1];
  buffer.values.assign(static_cast<std::size_t>(buffer.width) * buffer.height, 1.f);
  const std::array<double, 2> range = camera_->clippingRange();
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
  tools_->setDevicePixelRatio(devicePixelRatioF());
  if (tools_->handleEvent(event, scan_ != nullptr)) return true;
  return QVTKOpenGLNativeWidget::event(event);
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
