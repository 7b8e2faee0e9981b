#pragma once
// The 3D view's camera: poses and presets, framing a box, turning around the focal point, and
// the conversions between display pixels (device pixels, origin bottom-left, as VTK counts them)
// and the scan's frame that picking and the selection tools need.

#include <array>

#include "model/annotation/PointBounds.h"
#include "model/viewing/CameraPresets.h"
#include "model/viewing/RayPicking.h"

class vtkCamera;
class vtkRenderer;

namespace lps {

class CloudCamera {
 public:
  explicit CloudCamera(vtkRenderer* renderer);

  CameraPose pose() const;
  // Also sets the view angle (40 degrees) and a fixed clipping range that holds the whole 80 m
  // scan, so that no reset follows outliers.
  void setPose(const CameraPose& pose);
  // Moves the focal point to the centre of `box` and the camera along its viewing direction to
  // three times the box's largest extent (4 m at least). False (camera unchanged) when empty.
  bool frameBox(const PointBounds& box);
  // Turns the camera around the focal point: azimuth about the view-up, then elevation.
  void orbit(double azimuth_degrees, double elevation_degrees = 0.0);
  double viewAngleRadians() const;
  std::array<double, 2> clippingRange() const;

  // The viewing ray through a display position.
  Ray rayThrough(double display_x, double display_y) const;
  // Display position (x, y, depth) of a point of the scan's frame.
  std::array<double, 3> toDisplay(double x, double y, double z) const;
  // World -> clip transform (row-major) for a viewport of `aspect` = width / height.
  std::array<double, 16> worldToClip(double aspect) const;

 private:
  vtkCamera* camera() const;

  vtkRenderer* renderer_;
};

}  // namespace lps
