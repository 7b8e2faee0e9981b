#include "widgets/cloudview/CameraFraming.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>

#include "widgets/cloudview/PointCloudView.h"

namespace lps {

bool framePoints(PointCloudView* view, const Scan& scan, const std::vector<uint32_t>& points) {
  double lo[3] = {1e30, 1e30, 1e30}, hi[3] = {-1e30, -1e30, -1e30};
  bool any = false;
  for (uint32_t p : points) {
    if (p >= scan.size() || !scan.points[p].isFinite()) continue;
    const LidarPoint& q = scan.points[p];
    const double v[3] = {q.x, q.y, q.z};
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], v[a]), hi[a] = std::max(hi[a], v[a]);
    any = true;
  }
  if (!any) return false;
  double centre[3], extent = 0.0;
  for (int a = 0; a < 3; ++a) {
    centre[a] = 0.5 * (lo[a] + hi[a]);
    extent = std::max(extent, hi[a] - lo[a]);
  }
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
  camera->SetFocalPoint(centre);
  camera->SetPosition(position);
  view->requestRender();
  return true;
}

}  // namespace lps
