#pragma once
// The 3D view of a scan (VTK): points in the colours it is given, classes hidden by leaving their
// points out of the drawn cells, hovered and selected points drawn larger on top, instance boxes
// with class tags, a sensor origin marker. Clicking a point reports its index (CPU ray search,
// independent of the GL driver). The camera is reached through the view's camera API (poses,
// presets, framing, orbit); left-button tool strokes come from its toolInput().

#include <QVTKOpenGLNativeWidget.h>
#include <vtkSmartPointer.h>

#include <QColor>
#include <QPointF>
#include <QTimer>
#include <cstdint>
#include <memory>
#include <vector>

#include "model/annotation/PointBounds.h"
#include "model/schema/LabelSchema.h"
#include "model/viewing/CameraPresets.h"
#include "model/viewing/InstanceBoxes.h"
#include "model/viewing/RayPicking.h"
#include "model/viewing/ScreenSelection.h"
#include "model/viewing/ViewedScan.h"
#include "widgets/cloudview/CloudCamera.h"
#include "widgets/cloudview/CloudToolInput.h"

class vtkActor;
class vtkCellArray;
class vtkGenericOpenGLRenderWindow;
class vtkPolyData;
class vtkRenderer;

namespace lps {

class InstanceBoxOverlay;
class ToolOutlineOverlay;

class PointCloudView : public QVTKOpenGLNativeWidget {
  Q_OBJECT
 public:
  explicit PointCloudView(QWidget* parent = nullptr);
  ~PointCloudView() override;

  // Geometry of a new scan; every point drawn in grey until colours arrive.
  void setScan(const ViewedScanPtr& scan);
  void setPointColours(const std::vector<Rgb>& colours);
  // New colours for a few points only (`colours[k]` for `points[k]`), after an edit.
  void updatePointColours(const std::vector<uint32_t>& points, const std::vector<Rgb>& colours);
  // One flag per point; empty = all shown.
  void setVisiblePoints(const std::vector<uint8_t>& visible);
  void setHighlightedPoints(const std::vector<int32_t>& points);
  void setSelectedPoints(const std::vector<int32_t>& points);
  void setInstanceBoxes(const std::vector<InstanceBox>& boxes, const LabelSchema& schema);

  void setBoxesVisible(bool visible);
  bool boxesVisible() const;
  void setPointSize(double pixels);
  double pointSize() const { return point_size_; }
  void setBackgroundColour(const QColor& colour);
  QColor backgroundColour() const { return background_; }

  // The camera. Callers request a render (or call renderNow) after changing it.
  void applyCameraPreset(CameraPreset preset, double orbit_degrees = 0.0);
  // The camera as a review comment stores it, and back (model/workflow/ProjectDatabase).
  CameraPose currentCamera() const;
  void setCamera(const CameraPose& pose);
  // Centres the view on `box`, keeping the viewing direction, so that it fills about a third of
  // the view; false (camera unchanged) when the box holds no point. Requests a render.
  bool frameBox(const PointBounds& box);
  // Turns the camera around its focal point (what a Navigate drag does).
  void orbitCamera(double azimuth_degrees, double elevation_degrees = 0.0);
  // While the camera moves, only every k-th point is drawn so that software GL keeps up
  // (about 0.8 us per point with Mesa llvmpipe); the full cloud returns when it stops.
  void setInteractivePointBudget(std::size_t points);
  void setInteracting(bool interacting);
  bool interacting() const { return interacting_; }
  // Turns the camera slowly around the sensor.
  void setOrbiting(bool orbiting);
  bool orbiting() const { return orbit_timer_.isActive(); }
  void renderNow();
  // Renders once when control returns to the event loop, however many changes came before.
  void requestRender();

  // What is drawn, read back from the VTK data (for the status bar and tests).
  std::vector<int32_t> highlightedPointIds() const;
  std::vector<int32_t> selectedPointIds() const;
  std::vector<int32_t> shownPointIds() const;
  std::size_t boxCount() const;

  // The viewing ray through a widget position, and the point a click there picks (-1 none).
  Ray rayAt(QPointF widget_pos) const;
  int32_t pickAt(QPointF widget_pos) const;
  // Widget position where a scan point appears.
  QPointF widgetPositionOf(int32_t point) const;

  // Left-button tool strokes: connect to toolInput()'s signals.
  CloudToolInput* toolInput() const { return tools_.get(); }
  void setTool(CloudTool tool);
  CloudTool tool() const { return tools_->tool(); }
  // Radius of the brush outline drawn around the cursor, in widget pixels.
  void setBrushOutlineRadius(double widget_pixels) { tools_->setBrushOutlineRadius(widget_pixels); }
  const ToolOutlineOverlay& toolOutline() const { return tools_->outline(); }
  // Where the drawn points appear now, in device pixels (origin top-left).
  ScreenProjection projectDrawnPoints() const;
  // Renders and reads back the depth buffer the points were drawn with.
  DepthBuffer renderedDepth();
  double devicePixelRatioOfView() const { return devicePixelRatioF(); }

 signals:
  void pointPicked(int point);  // -1 when the click hit nothing

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  bool event(QEvent* event) override;

 private:
  void setOverlayPoints(vtkPolyData* overlay, const std::vector<int32_t>& points);
  static std::vector<int32_t> overlayIds(vtkPolyData* overlay);
  void orbitStep();
  void rebuildCells();
  void onStartInteraction();
  void onEndInteraction();

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkPolyData> cloud_;
  vtkSmartPointer<vtkActor> cloud_actor_;
  vtkSmartPointer<vtkPolyData> highlight_;
  vtkSmartPointer<vtkActor> highlight_actor_;       // white core of the hover marker
  vtkSmartPointer<vtkActor> highlight_halo_actor_;  // its black frame
  vtkSmartPointer<vtkPolyData> selection_;
  vtkSmartPointer<vtkActor> selection_actor_;
  std::unique_ptr<InstanceBoxOverlay> boxes_;
  std::unique_ptr<CloudCamera> camera_;
  std::unique_ptr<CloudToolInput> tools_;
  vtkSmartPointer<vtkActor> origin_actor_;

  ViewedScanPtr scan_;
  std::vector<uint8_t> visible_;
  vtkSmartPointer<vtkCellArray> full_cells_;
  vtkSmartPointer<vtkCellArray> interactive_cells_;
  std::size_t interactive_budget_ = 25000;
  bool interacting_ = false;
  double point_size_ = 2.0;
  QColor background_{20, 22, 28};
  QTimer orbit_timer_;
  QTimer render_timer_;
  QPointF press_pos_;
  bool press_left_ = false;
};

}  // namespace lps
