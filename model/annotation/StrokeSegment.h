#pragma once
// A brush stroke between two consecutive mouse samples sweeps its disk along the segment joining
// them: a point is under the stroke when its distance to that segment is at most the radius.
// Without this a fast drag leaves separate dabs and skips the points between samples.

namespace lps {

// Squared distance from (px, py) to the segment (x0, y0)-(x1, y1); a point segment is allowed.
inline double squaredDistanceToSegment(double px, double py, double x0, double y0, double x1,
                                       double y1) {
  const double dx = x1 - x0, dy = y1 - y0;
  const double length2 = dx * dx + dy * dy;
  double t = length2 > 0.0 ? ((px - x0) * dx + (py - y0) * dy) / length2 : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  const double ex = px - (x0 + t * dx), ey = py - (y0 + t * dy);
  return ex * ex + ey * ey;
}

}  // namespace lps
