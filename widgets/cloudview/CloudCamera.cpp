#include "widgets/cloudview/CloudCamera.h"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>

namespace lps {

namespace {
constexpr double kViewAngleDegrees = 40.0;
constexpr double kNearClipM = 0.5;
constexpr double kFarClipM = 400.0;
}  // namespace

CloudCamera::CloudCamera(vtkRenderer* renderer) : renderer_(renderer) {}

vtkCamera* CloudCamera::camera() const { return renderer_->GetActiveCamera(); }

CameraPose CloudCamera::pose() const {
  CameraPose pose;
  camera()->GetPosition(pose.position.data());
  camera()->GetFocalPoint(pose.focal_point.data());
  camera()->GetViewUp(pose.view_up.data());
  return pose;
}

void CloudCamera::setPose(const CameraPose& pose) {
  vtkCamera* c = camera();
  c->SetPosition(pose.position.data());
  c->SetFocalPoint(pose.focal_point.data());
  c->SetViewUp(pose.view_up.data());
  c->SetViewAngle(kViewAngleDegrees);
  c->SetClippingRange(kNearClipM, kFarClipM);
}

bool CloudCamera::frameBox(const PointBounds& box) {
  if (box.empty()) return false;
  const std::array<double, 3> centre = box.centre();
  CameraPose now = pose();
  double dir[3], norm = 0.0;
  for (int a = 0; a < 3; ++a) {
    dir[a] = now.position[a] - now.focal_point[a];
    norm += dir[a] * dir[a];
  }
  norm = std::sqrt(std::max(norm, 1e-12));
  const double distance = std::max(4.0, 3.0 * box.largestExtent());
  double position[3];
  for (int a = 0; a < 3; ++a) position[a] = centre[a] + dir[a] / norm * distance;
  camera()->SetFocalPoint(centre.data());
  camera()->SetPosition(position);
  return true;
}

void CloudCamera::orbit(double azimuth_degrees, double elevation_degrees) {
  camera()->Azimuth(azimuth_degrees);
  if (elevation_degrees != 0.0) {
    camera()->Elevation(elevation_degrees);
    camera()->OrthogonalizeViewUp();
  }
}

double CloudCamera::viewAngleRadians() const { return camera()->GetViewAngle() * M_PI / 180.0; }

std::array<double, 2> CloudCamera::clippingRange() const {
  std::array<double, 2> range{};
  camera()->GetClippingRange(range.data());
  return range;
}

Ray CloudCamera::rayThrough(double display_x, double display_y) const {
  double far[4];
  renderer_->SetDisplayPoint(display_x, display_y, 1.0);
  renderer_->DisplayToWorld();
  renderer_->GetWorldPoint(far);
  Ray ray;
  camera()->GetPosition(ray.origin.data());
  for (int a = 0; a < 3; ++a) ray.direction[a] = far[a] / far[3] - ray.origin[a];
  return ray;
}

std::array<double, 3> CloudCamera::toDisplay(double x, double y, double z) const {
  renderer_->SetWorldPoint(x, y, z, 1.0);
  renderer_->WorldToDisplay();
  std::array<double, 3> display{};
  renderer_->GetDisplayPoint(display.data());
  return display;
}

std::array<double, 16> CloudCamera::worldToClip(double aspect) const {
  vtkMatrix4x4* m = camera()->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  std::array<double, 16> out{};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out[4 * r + c] = m->GetElement(r, c);
  }
  return out;
}

}  // namespace lps
