#include "model/viewing/ScreenSelection.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/annotation/StrokeSegment.h"

namespace lps {

namespace {

bool onScreen(const ScreenProjection& p, std::size_t i) { return p.depth[i] > 0.f; }

bool eligibleAt(const ScreenProjection& p, const std::vector<uint8_t>& eligible, std::size_t i) {
  return onScreen(p, i) && (eligible.size() != p.depth.size() || eligible[i]);
}

template <class Inside>
std::vector<uint32_t> selectWhere(const ScreenProjection& p, const std::vector<uint8_t>& eligible,
                                  Inside inside) {
  std::vector<uint32_t> out;
  for (std::size_t i = 0; i < p.depth.size(); ++i) {
    if (eligibleAt(p, eligible, i) && inside(p.x[i], p.y[i])) {
      out.push_back(static_cast<uint32_t>(i));
    }
  }
  return out;
}

}  // namespace

ScreenProjection projectToScreen(const std::vector<LidarPoint>& points,
                                 const std::array<double, 16>& m, int width, int height,
                                 const std::vector<uint8_t>& drawn) {
  ScreenProjection out;
  out.width = width;
  out.height = height;
  const std::size_t n = points.size();
  out.x.assign(n, 0.f);
  out.y.assign(n, 0.f);
  out.depth.assign(n, 0.f);
  const bool use_mask = drawn.size() == n;
  for (std::size_t i = 0; i < n; ++i) {
    const LidarPoint& q = points[i];
    if ((use_mask && !drawn[i]) || !q.isFinite()) continue;
    const double cx = m[0] * q.x + m[1] * q.y + m[2] * q.z + m[3];
    const double cy = m[4] * q.x + m[5] * q.y + m[6] * q.z + m[7];
    const double cz = m[8] * q.x + m[9] * q.y + m[10] * q.z + m[11];
    const double cw = m[12] * q.x + m[13] * q.y + m[14] * q.z + m[15];
    // Behind the eye, or outside the clipping range: not drawn, so not selectable.
    if (cw <= 0.0 || cz < -cw || cz > cw) continue;
    out.x[i] = static_cast<float>((cx / cw + 1.0) * 0.5 * width);
    out.y[i] = static_cast<float>((1.0 - (cy / cw + 1.0) * 0.5) * height);
    out.depth[i] = static_cast<float>(cw);  // clip w of a perspective camera = eye depth
  }
  return out;
}

double DepthBuffer::eyeDepth(float window_depth) const {
  if (window_depth >= 1.f) return std::numeric_limits<double>::infinity();
  const double n = near_plane, f = far_plane;
  const double ndc = 2.0 * window_depth - 1.0;
  return 2.0 * n * f / (f + n - ndc * (f - n));
}

std::vector<uint8_t> depthVisiblePoints(const ScreenProjection& p, const DepthBuffer& buffer,
                                        const DepthTestOptions& options) {
  const std::size_t n = p.depth.size();
  std::vector<uint8_t> out(n, 0);
  const bool have_buffer = buffer.width == p.width && buffer.height == p.height &&
                           buffer.values.size() == std::size_t(buffer.width) * buffer.height;
  for (std::size_t i = 0; i < n; ++i) {
    if (!onScreen(p, i)) continue;
    const int col = static_cast<int>(std::floor(p.x[i]));
    const int row_from_top = static_cast<int>(std::floor(p.y[i]));
    if (col < 0 || col >= p.width || row_from_top < 0 || row_from_top >= p.height) continue;
    if (!have_buffer) {
      out[i] = 1;
      continue;
    }
    const int row = p.height - 1 - row_from_top;
    const double surface =
        buffer.eyeDepth(buffer.values[static_cast<std::size_t>(row) * buffer.width + col]);
    const double slack =
        std::max<double>(options.tolerance_m, options.relative_tolerance * p.depth[i]);
    out[i] = p.depth[i] <= surface + slack ? 1 : 0;
  }
  return out;
}

std::vector<uint32_t> pointsInScreenCircle(const ScreenProjection& p,
                                           const std::vector<uint8_t>& eligible, float cx, float cy,
                                           float radius) {
  const float r2 = radius * radius;
  return selectWhere(p, eligible, [&](float x, float y) {
    return (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r2;
  });
}

std::vector<uint32_t> pointsInScreenStroke(const ScreenProjection& p,
                                           const std::vector<uint8_t>& eligible, float x0, float y0,
                                           float x1, float y1, float radius) {
  const double r2 = static_cast<double>(radius) * radius;
  const float left = std::min(x0, x1) - radius, right = std::max(x0, x1) + radius;
  const float top = std::min(y0, y1) - radius, bottom = std::max(y0, y1) + radius;
  return selectWhere(p, eligible, [&](float x, float y) {
    if (x < left || x > right || y < top || y > bottom) return false;
    return squaredDistanceToSegment(x, y, x0, y0, x1, y1) <= r2;
  });
}

std::vector<uint32_t> pointsInScreenBox(const ScreenProjection& p,
                                        const std::vector<uint8_t>& eligible, float x0, float y0,
                                        float x1, float y1) {
  const float left = std::min(x0, x1), right = std::max(x0, x1);
  const float top = std::min(y0, y1), bottom = std::max(y0, y1);
  return selectWhere(p, eligible, [&](float x, float y) {
    return x >= left && x <= right && y >= top && y <= bottom;
  });
}

std::vector<uint32_t> pointsInScreenPolygon(const ScreenProjection& p,
                                            const std::vector<uint8_t>& eligible,
                                            const std::vector<float>& xs,
                                            const std::vector<float>& ys) {
  const std::size_t k = std::min(xs.size(), ys.size());
  if (k < 3) return {};
  const float left = *std::min_element(xs.begin(), xs.begin() + k);
  const float right = *std::max_element(xs.begin(), xs.begin() + k);
  const float top = *std::min_element(ys.begin(), ys.begin() + k);
  const float bottom = *std::max_element(ys.begin(), ys.begin() + k);
  return selectWhere(p, eligible, [&](float x, float y) {
    if (x < left || x > right || y < top || y > bottom) return false;
    bool inside = false;
    for (std::size_t a = 0, b = k - 1; a < k; b = a++) {
      // Edge (b, a) crosses the horizontal line through y to the right of x.
      if ((ys[a] > y) != (ys[b] > y) &&
          x < (xs[b] - xs[a]) * (y - ys[a]) / (ys[b] - ys[a]) + xs[a]) {
        inside = !inside;
      }
    }
    return inside;
  });
}

}  // namespace lps
