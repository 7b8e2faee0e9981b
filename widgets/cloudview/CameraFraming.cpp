#include "widgets/cloudview/CameraFraming.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "model/annotation/PointBounds.h"
#include "widgets/cloudview/PointCloudView.h"

namespace lps {

bool framePoints(PointCloudView* view, const Scan& scan, const std::vector<uint32_t>& points) {
  const PointBounds bounds = pointBounds(scan, points);
  if (bounds.empty()) return false;
  const std::array<double, 3> centre = bounds.centre();
  const double extent = bounds.largestExtent();
  vtkCamera* camera = view->renderer()->GetActiveCamera();
  double position[3], focal[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  double dir[3], norm = 0.0;
  for (int a = 0; a < 3; ++a) {
    dir[a] = position[a] - focal[a];
    norm += dir[a] * dir[a];
  }
  norm = std::sqrt(std::max(norm, 1e-12));
  const double distance = std::max(4.0, 3.0 * extent);
  for (int a = 0; a < 3; ++a) position[a] = centre[a] + dir[a] / norm * distance;
  camera->SetFocalPoint(centre.data());
  camera->SetPosition(position);
  view->requestRender();
  return true;
}

}  // namespace lps
