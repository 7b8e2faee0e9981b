#pragma once
// Turns the views' tool gestures (brush samples, lassos, boxes, fills in the range image and the
// 3D view) into point sets for the annotation controller. A brush sweeps from its previous
// sample so that a fast drag leaves no gaps; a 3D stroke keeps the screen positions (and the
// visible points) of its start, so that it paints what the user saw when it began.

#include <QObject>
#include <QPoint>
#include <QPointF>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "model/viewing/ScreenSelection.h"
#include "model/viewing/ViewedScan.h"
#include "widgets/editing/EditTool.h"

namespace lps {

class AnnotationController;
class PointCloudView;
class RangeImageView;

class ToolStrokes : public QObject {
  Q_OBJECT
 public:
  // `settings` (owned by the caller) is read at every gesture; `scan` gives the scan on screen.
  ToolStrokes(AnnotationController* controller, RangeImageView* range, PointCloudView* cloud,
              const ToolSettings* settings, std::function<ViewedScanPtr()> scan,
              QObject* parent = nullptr);

  // The 3D view's brush outline follows the radius in its own (screen) pixels.
  void updateCloudBrushOutline();

 signals:
  void brushRadiusWheel(int steps);  // Ctrl+wheel over either view

 private:
  void connectRangeTools();
  void connectCloudTools();
  std::vector<uint32_t> rangeBrushPoints(int row, int col);  // advances the stroke's sample
  std::vector<uint32_t> rangePixelsPoints(const std::vector<int>& pixels) const;
  std::vector<uint32_t> cloudBrushPoints(QPointF pos);  // advances the stroke's sample
  void beginCloudStroke();

  AnnotationController* controller_;
  RangeImageView* range_;
  PointCloudView* cloud_;
  const ToolSettings* settings_;
  std::function<ViewedScanPtr()> scan_;
  ScreenProjection stroke_projection_;  // 3D stroke: screen positions fixed at its start
  std::vector<uint8_t> stroke_eligible_;
  // A brush stroke's previous sample: range image (x = column, y = row) and 3D view (widget).
  std::optional<QPoint> last_range_sample_;
  QPointF last_cloud_sample_;
};

}  // namespace lps
