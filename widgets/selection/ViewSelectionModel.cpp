#include "widgets/selection/ViewSelectionModel.h"

#include <algorithm>

#include "model/viewing/PixelLinks.h"

namespace lps {

ViewSelectionModel::ViewSelectionModel(QObject* parent) : QObject(parent) {}

void ViewSelectionModel::setScan(ViewedScanPtr scan) {
  scan_ = std::move(scan);
  hovered_pixel_ = -1;
  hovered_points_.clear();
  selected_points_.clear();
  selected_pixels_.clear();
  emit hoverChanged();
  emit selectionChanged();
}

void ViewSelectionModel::updateScan(ViewedScanPtr scan) {
  if (!scan_ || !scan || scan->pointCount() != scan_->pointCount() ||
      scan->image.pixelCount() != scan_->image.pixelCount()) {
    setScan(std::move(scan));
    return;
  }
  scan_ = std::move(scan);
  emit hoverChanged();
}

void ViewSelectionModel::hoverPixel(int pixel) {
  if (!scan_ || pixel < 0 || pixel >= scan_->image.pixelCount()) pixel = -1;
  if (pixel == hovered_pixel_) return;
  hovered_pixel_ = pixel;
  hovered_points_ = scan_ ? pointsAtPixel(scan_->image, pixel) : std::vector<int32_t>();
  emit hoverChanged();
}

void ViewSelectionModel::selectPixel(int pixel) {
  if (!scan_) return;
  selectPoints(pointsAtPixel(scan_->image, pixel));
}

void ViewSelectionModel::selectPoints(std::vector<int32_t> points) {
  if (!scan_) return;
  const auto n = static_cast<int32_t>(scan_->pointCount());
  points.erase(
      std::remove_if(points.begin(), points.end(), [n](int32_t p) { return p < 0 || p >= n; }),
      points.end());
  selected_points_ = std::move(points);
  selected_pixels_ = pixelsOfPoints(scan_->image, selected_points_);
  emit selectionChanged();
}

void ViewSelectionModel::clearSelection() { selectPoints({}); }

}  // namespace lps
