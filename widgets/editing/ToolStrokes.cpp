#include "widgets/editing/ToolStrokes.h"

#include "model/annotation/RangeImageSelection.h"
#include "model/viewing/DrawnShape.h"
#include "widgets/cloudview/CloudToolInput.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/editing/AnnotationController.h"
#include "widgets/rangeview/RangeImageView.h"

namespace lps {

namespace {
constexpr float kCloudBrushScale = 4.f;  // 3D brush radius in screen pixels per range pixel
}  // namespace

ToolStrokes::ToolStrokes(AnnotationController* controller, RangeImageView* range,
                         PointCloudView* cloud, const ToolSettings* settings,
                         std::function<ViewedScanPtr()> scan, QObject* parent)
    : QObject(parent),
      controller_(controller),
      range_(range),
      cloud_(cloud),
      settings_(settings),
      scan_(std::move(scan)) {
  connectRangeTools();
  connectCloudTools();
  updateCloudBrushOutline();
}

void ToolStrokes::updateCloudBrushOutline() {
  cloud_->setBrushOutlineRadius(kCloudBrushScale * settings_->brush_radius);
}

std::vector<uint32_t> ToolStrokes::rangeBrushPoints(int row, int col) {
  const ViewedScanPtr scan = scan_();
  if (!scan) return {};
  const RangeImage& image = scan->image;
  if (row < 0 || col < 0 || row >= image.height() || col >= image.width()) return {};
  // The brush sweeps from the stroke's previous sample, so a fast drag leaves no gaps.
  const QPoint from = last_range_sample_.value_or(QPoint(col, row));
  last_range_sample_ = QPoint(col, row);
  return rangePixelsPoints(brushStrokePixels(image, from.y(), from.x(), row, col,
                                             BrushOptions().radiusPixels(settings_->brush_radius)));
}

std::vector<uint32_t> ToolStrokes::rangePixelsPoints(const std::vector<int>& pixels) const {
  return editablePointsOfPixels(scan_()->image, pixels,
                                HiddenPointOptions().includeHidden(settings_->include_hidden),
                                controller_->editable());
}

void ToolStrokes::connectRangeTools() {
  connect(range_, &RangeImageView::brushPressed, this,
          [this](int row, int col, Qt::KeyboardModifiers modifiers) {
            controller_->beginStroke(strokeModeFor(modifiers));
            last_range_sample_.reset();
            controller_->strokePoints(rangeBrushPoints(row, col));
          });
  connect(range_, &RangeImageView::brushMoved, this, [this](int row, int col) {
    if (controller_->inStroke()) controller_->strokePoints(rangeBrushPoints(row, col));
  });
  connect(range_, &RangeImageView::brushReleased, controller_, &AnnotationController::endStroke);
  connect(range_, &RangeImageView::lassoFinished, this,
          [this](std::vector<float> xs, std::vector<float> ys, Qt::KeyboardModifiers modifiers) {
            const ViewedScanPtr scan = scan_();
            if (!scan) return;
            PixelPolygon polygon{std::move(xs), std::move(ys)};
            Result<std::vector<int>> pixels = lassoPixels(scan->image, polygon);
            if (!pixels) return;
            controller_->applyToPoints(strokeModeFor(modifiers), rangePixelsPoints(pixels.value()));
          });
  connect(range_, &RangeImageView::fillRequested, this,
          [this](int row, int col, Qt::KeyboardModifiers modifiers) {
            const ViewedScanPtr scan = scan_();
            if (!scan) return;
            // Neighbours join while their ranges differ by at most 0.3 m (RegionFillOptions).
            Result<std::vector<int>> pixels =
                regionFillPixels(scan->image, row, col, RegionFillOptions());
            if (!pixels) return;
            controller_->applyToPoints(strokeModeFor(modifiers), rangePixelsPoints(pixels.value()));
          });
  connect(range_, &RangeImageView::brushRadiusWheel, this, &ToolStrokes::brushRadiusWheel);
}

void ToolStrokes::beginCloudStroke() {
  stroke_projection_ = cloud_->projectDrawnPoints();
  stroke_eligible_.clear();
  if (settings_->visible_only) {
    stroke_eligible_ = depthVisiblePoints(stroke_projection_, cloud_->renderedDepth());
  }
}

std::vector<uint32_t> ToolStrokes::cloudBrushPoints(QPointF pos) {
  // Each sample sweeps the brush from the previous one, so a fast drag leaves no gaps.
  const float ratio = static_cast<float>(cloud_->devicePixelRatioOfView());
  const QPointF from = last_cloud_sample_;
  last_cloud_sample_ = pos;
  return pointsInScreenStroke(
      stroke_projection_, stroke_eligible_, static_cast<float>(from.x()) * ratio,
      static_cast<float>(from.y()) * ratio, static_cast<float>(pos.x()) * ratio,
      static_cast<float>(pos.y()) * ratio, kCloudBrushScale * settings_->brush_radius * ratio);
}

void ToolStrokes::connectCloudTools() {
  CloudToolInput* input = cloud_->toolInput();
  connect(input, &CloudToolInput::brushPressed, this,
          [this](QPointF pos, Qt::KeyboardModifiers modifiers) {
            beginCloudStroke();
            last_cloud_sample_ = pos;
            controller_->beginStroke(strokeModeFor(modifiers));
            controller_->strokePoints(cloudBrushPoints(pos));
          });
  connect(input, &CloudToolInput::brushMoved, this, [this](QPointF pos) {
    if (controller_->inStroke()) controller_->strokePoints(cloudBrushPoints(pos));
  });
  connect(input, &CloudToolInput::brushReleased, controller_, &AnnotationController::endStroke);
  connect(input, &CloudToolInput::lassoFinished, this,
          [this](std::vector<float> xs, std::vector<float> ys, Qt::KeyboardModifiers modifiers) {
            beginCloudStroke();
            controller_->applyToPoints(
                strokeModeFor(modifiers),
                pointsInDrawnShape(stroke_projection_, stroke_eligible_,
                                   DrawnShape::polygon(xs, ys), cloud_->devicePixelRatioOfView()));
          });
  connect(
      input, &CloudToolInput::boxFinished, this,
      [this](QRectF box, Qt::KeyboardModifiers modifiers) {
        beginCloudStroke();
        controller_->applyToPoints(
            strokeModeFor(modifiers),
            pointsInDrawnShape(stroke_projection_, stroke_eligible_,
                               DrawnShape::box(box.left(), box.top(), box.right(), box.bottom()),
                               cloud_->devicePixelRatioOfView()));
      });
  connect(input, &CloudToolInput::brushRadiusWheel, this, &ToolStrokes::brushRadiusWheel);
}

}  // namespace lps
