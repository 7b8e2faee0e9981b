#pragma once
// The hover and the selection shared by the range image and the 3D view. It lives outside both
// views: a view reports what the user points at, the model works out the linked pixels and
// points, and every view draws what the model holds.

#include <QObject>
#include <cstdint>
#include <vector>

#include "model/viewing/ViewedScan.h"

namespace lps {

class ViewSelectionModel : public QObject {
  Q_OBJECT
 public:
  explicit ViewSelectionModel(QObject* parent = nullptr);

  // A new scan clears hover and selection.
  void setScan(ViewedScanPtr scan);
  // The same scan with other data (labels, a prediction): hover and selection stay, and
  // hoverChanged tells the views to describe the hovered point again. Another number of points
  // is another scan: as setScan.
  void updateScan(ViewedScanPtr scan);
  const ViewedScanPtr& scan() const { return scan_; }

  // -1 clears. All points of the pixel are hovered, the hidden ones too.
  void hoverPixel(int pixel);
  int hoveredPixel() const { return hovered_pixel_; }
  const std::vector<int32_t>& hoveredPoints() const { return hovered_points_; }

  void selectPixel(int pixel);
  void selectPoints(std::vector<int32_t> points);
  void clearSelection();
  const std::vector<int32_t>& selectedPoints() const { return selected_points_; }
  const std::vector<int>& selectedPixels() const { return selected_pixels_; }

 signals:
  void hoverChanged();
  void selectionChanged();

 private:
  ViewedScanPtr scan_;
  int hovered_pixel_ = -1;
  std::vector<int32_t> hovered_points_;
  std::vector<int32_t> selected_points_;
  std::vector<int> selected_pixels_;
};

}  // namespace lps
