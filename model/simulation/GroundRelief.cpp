#include "model/simulation/GroundRelief.h"

#include <algorithm>
#include <cmath>

#include "model/simulation/GroundMap.h"
#include "model/simulation/ScenePrimitive.h"
#include "model/simulation/SimRandom.h"

namespace lps {
namespace {

bool paved(GroundKind kind) {
  return kind == GroundKind::kRoad || kind == GroundKind::kLaneMarking ||
         kind == GroundKind::kParking || kind == GroundKind::kSidewalk;
}

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// Two-pass chamfer distance (in nodes) from every node to the nearest marked node.
std::vector<float> chamferDistance(const std::vector<uint8_t>& marked, int columns, int rows) {
  const float far = 1e9f, straight = 1.0f, diagonal = 1.41421356f;
  std::vector<float> d(marked.size());
  for (std::size_t i = 0; i < marked.size(); ++i) d[i] = marked[i] ? 0.f : far;
  auto at = [&](int c, int r) -> float& { return d[static_cast<std::size_t>(r) * columns + c]; };
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      float& v = at(c, r);
      if (c > 0) v = std::min(v, at(c - 1, r) + straight);
      if (r > 0) {
        v = std::min(v, at(c, r - 1) + straight);
        if (c > 0) v = std::min(v, at(c - 1, r - 1) + diagonal);
        if (c + 1 < columns) v = std::min(v, at(c + 1, r - 1) + diagonal);
      }
    }
  }
  for (int r = rows - 1; r >= 0; --r) {
    for (int c = columns - 1; c >= 0; --c) {
      float& v = at(c, r);
      if (c + 1 < columns) v = std::min(v, at(c + 1, r) + straight);
      if (r + 1 < rows) {
        v = std::min(v, at(c, r + 1) + straight);
        if (c + 1 < columns) v = std::min(v, at(c + 1, r + 1) + diagonal);
        if (c > 0) v = std::min(v, at(c - 1, r + 1) + diagonal);
      }
    }
  }
  return d;
}

// The zero of `gap` between lo (gap > 0) and hi (gap < 0), to 1e-6 m. The gap along a ray is
// piecewise quadratic (bilinear cells), so the Illinois variant of regula falsi lands in a few
// evaluations where bisection needs about 15; bisection steps take over if it stalls.
template <class Gap>
double crossingInBracket(const Gap& gap, double lo, double f_lo, double hi, double f_hi) {
  Eigen::Vector2d unused;
  int same_side = 0;  // consecutive updates of the same end
  for (int k = 0; k < 60 && hi - lo > 1e-6; ++k) {
    double mid = hi - f_hi * (hi - lo) / (f_hi - f_lo);
    if (!(mid > lo && mid < hi) || std::abs(same_side) > 3) mid = 0.5 * (lo + hi);
    const double f = gap(mid, unused);
    if (std::abs(f) < 1e-7) return mid;
    if (f < 0.0) {
      hi = mid;
      f_hi = f;
      same_side = same_side < 0 ? same_side - 1 : -1;
      if (same_side < -1) f_lo *= 0.5;  // Illinois: pull the stale end's value in
    } else {
      lo = mid;
      f_lo = f;
      same_side = same_side > 0 ? same_side + 1 : 1;
      if (same_side > 1) f_hi *= 0.5;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace

GroundRelief::GroundRelief(const GroundReliefOptions& options, const GroundMap& ground,
                           const std::vector<Footprint>& flat)
    : options_(options) {
  if (options_.bump_amplitude <= 0.0) return;
  min_x_ = ground.minX();
  min_y_ = ground.minY();
  columns_ = static_cast<int>(std::ceil((ground.maxX() - min_x_) / cell_)) + 1;
  rows_ = static_cast<int>(std::ceil((ground.maxY() - min_y_) / cell_)) + 1;
  std::vector<uint8_t> marked(static_cast<std::size_t>(columns_) * rows_);
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < columns_; ++c) {
      marked[static_cast<std::size_t>(r) * columns_ + c] =
          paved(ground.at(min_x_ + c * cell_, min_y_ + r * cell_));
    }
  }
  for (const Footprint& quad : flat) markInside(quad, marked);
  const std::vector<float> distance = chamferDistance(marked, columns_, rows_);
  // Three waves of falling wavelength in random directions; their weights sum to one, so the
  // bumps stay within +-amplitude.
  SimRandom rng(options_.seed);
  struct Wave {
    double kx, ky, phase, weight;
  };
  Wave waves[3];
  const double weights[3] = {0.55, 0.3, 0.15}, shrink[3] = {1.0, 1.9, 3.7};
  for (int i = 0; i < 3; ++i) {
    const double angle = rng.uniform(0.0, 6.283185307179586);
    const double k = 6.283185307179586 * shrink[i] / options_.bump_wavelength;
    waves[i] = {k * std::cos(angle), k * std::sin(angle), rng.uniform(0.0, 6.283185307179586),
                weights[i]};
  }
  bumps_.resize(marked.size());
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < columns_; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * columns_ + c;
      const double x = min_x_ + c * cell_, y = min_y_ + r * cell_;
      double wave = 0.0;
      for (const Wave& w : waves) wave += w.weight * std::sin(w.kx * x + w.ky * y + w.phase);
      const double fade = smoothstep(distance[i] * cell_ / std::max(1e-6, options_.bump_fade));
      bumps_[i] = static_cast<float>(options_.bump_amplitude * fade * wave);
    }
  }
  // Steepest bilinear slope per cell, gathered per tile, then spread to the neighbouring tiles
  // so that a step of up to half a tile never leaves the region its bound covers.
  tile_columns_ = (columns_ + kTileNodes - 1) / kTileNodes;
  tile_rows_ = (rows_ + kTileNodes - 1) / kTileNodes;
  std::vector<float> own(static_cast<std::size_t>(tile_columns_) * tile_rows_, 0.f);
  for (int r = 0; r + 1 < rows_; ++r) {
    for (int c = 0; c + 1 < columns_; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * columns_ + c;
      bump_high_ = std::max(bump_high_, static_cast<double>(bumps_[i]));
      bump_low_ = std::min(bump_low_, static_cast<double>(bumps_[i]));
      const double gx = std::max(std::abs(bumps_[i + 1] - bumps_[i]),
                                 std::abs(bumps_[i + columns_ + 1] - bumps_[i + columns_]));
      const double gy = std::max(std::abs(bumps_[i + columns_] - bumps_[i]),
                                 std::abs(bumps_[i + columns_ + 1] - bumps_[i + 1]));
      const double slope = std::hypot(gx, gy) / cell_;
      float& tile = own[static_cast<std::size_t>(r / kTileNodes) * tile_columns_ + c / kTileNodes];
      tile = std::max(tile, static_cast<float>(slope));
      max_slope_ = std::max(max_slope_, slope);
    }
  }
  tile_slope_.assign(own.size(), 0.f);
  for (int tr = 0; tr < tile_rows_; ++tr) {
    for (int tc = 0; tc < tile_columns_; ++tc) {
      float steepest = 0.f;
      for (int r = std::max(0, tr - 1); r <= std::min(tile_rows_ - 1, tr + 1); ++r) {
        for (int c = std::max(0, tc - 1); c <= std::min(tile_columns_ - 1, tc + 1); ++c)
          steepest = std::max(steepest, own[static_cast<std::size_t>(r) * tile_columns_ + c]);
      }
      tile_slope_[static_cast<std::size_t>(tr) * tile_columns_ + tc] = steepest;
    }
  }
}

double GroundRelief::bumpSlopeNear(double x, double y) const {
  if (tile_slope_.empty()) return 0.0;
  const double tile = kTileNodes * cell_;
  const int tc = static_cast<int>(std::floor((x - min_x_) / tile));
  const int tr = static_cast<int>(std::floor((y - min_y_) / tile));
  // Outside the raster the bumps are 0, but a step may enter it: use the global bound there.
  if (tc < 0 || tr < 0 || tc >= tile_columns_ || tr >= tile_rows_) return max_slope_;
  return tile_slope_[static_cast<std::size_t>(tr) * tile_columns_ + tc];
}

void GroundRelief::markInside(const Footprint& quad, std::vector<uint8_t>& marked) const {
  double x0 = quad[0].x(), x1 = x0, y0 = quad[0].y(), y1 = y0;
  for (const auto& c : quad) {
    x0 = std::min(x0, c.x());
    x1 = std::max(x1, c.x());
    y0 = std::min(y0, c.y());
    y1 = std::max(y1, c.y());
  }
  // Inside a convex quad: on the same side of all four edges.
  auto inside = [&](const Eigen::Vector2d& p) {
    int sign = 0;
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d a = quad[k], b = quad[(k + 1) % 4];
      const double cross = (b - a).x() * (p - a).y() - (b - a).y() * (p - a).x();
      const int s = cross > 0 ? 1 : (cross < 0 ? -1 : 0);
      if (s != 0 && sign != 0 && s != sign) return false;
      if (s != 0) sign = s;
    }
    return true;
  };
  const int c0 = std::max(0, static_cast<int>(std::floor((x0 - min_x_) / cell_)));
  const int c1 = std::min(columns_ - 1, static_cast<int>(std::ceil((x1 - min_x_) / cell_)));
  const int r0 = std::max(0, static_cast<int>(std::floor((y0 - min_y_) / cell_)));
  const int r1 = std::min(rows_ - 1, static_cast<int>(std::ceil((y1 - min_y_) / cell_)));
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      if (inside(Eigen::Vector2d(min_x_ + c * cell_, min_y_ + r * cell_)))
        marked[static_cast<std::size_t>(r) * columns_ + c] = 1;
    }
  }
}

double GroundRelief::bump(double x, double y, Eigen::Vector2d& gradient) const {
  gradient.setZero();
  if (bumps_.empty()) return 0.0;
  const double u = (x - min_x_) / cell_, v = (y - min_y_) / cell_;
  const int c = static_cast<int>(std::floor(u)), r = static_cast<int>(std::floor(v));
  if (c < 0 || r < 0 || c + 1 >= columns_ || r + 1 >= rows_) return 0.0;
  const double fu = u - c, fv = v - r;
  const std::size_t i = static_cast<std::size_t>(r) * columns_ + c;
  const double h00 = bumps_[i], h10 = bumps_[i + 1];
  const double h01 = bumps_[i + columns_], h11 = bumps_[i + columns_ + 1];
  const double bottom = h00 + fu * (h10 - h00), top = h01 + fu * (h11 - h01);
  gradient.x() = ((h10 - h00) * (1.0 - fv) + (h11 - h01) * fv) / cell_;
  gradient.y() = (top - bottom) / cell_;
  return bottom + fv * (top - bottom);
}

double GroundRelief::height(double x, double y, Eigen::Vector2d& gradient) const {
  const GroundReliefOptions& o = options_;
  double h = o.grade * x + o.bank * y;
  const double ay = std::abs(y);
  h -= o.cross_fall * std::min(ay, o.cross_fall_width);
  const double fall_slope = ay < o.cross_fall_width ? (y > 0 ? -o.cross_fall : o.cross_fall) : 0.0;
  h += bump(x, y, gradient);
  gradient.x() += o.grade;
  gradient.y() += o.bank + fall_slope;
  return h;
}

double GroundRelief::height(double x, double y) const {
  Eigen::Vector2d unused;
  return height(x, y, unused);
}

Eigen::Vector3d GroundRelief::normal(double x, double y) const {
  Eigen::Vector2d g;
  height(x, y, g);
  return Eigen::Vector3d(-g.x(), -g.y(), 1.0).normalized();
}

bool GroundRelief::intersect(const SceneRay& ray, double min_distance, double max_distance,
                             double& distance) const {
  const Eigen::Vector3d& o = ray.origin;
  const Eigen::Vector3d& d = ray.direction;
  const GroundReliefOptions& p = options_;
  // Height of the ray above the tilted plane: `above0 + t * descent`. The ground lies between
  // plane + bump_high and plane - cross-fall - |bump_low|, so the first crossing is between the
  // times the ray passes those two levels.
  const double descent = d.z() - p.grade * d.x() - p.bank * d.y();
  if (descent >= -1e-12) return false;
  const double above0 = o.z() - p.grade * o.x() - p.bank * o.y();
  const double lowest = -p.cross_fall * p.cross_fall_width + bump_low_;
  double t = std::max(min_distance, (bump_high_ - above0) / descent);
  const double t_end = std::min(max_distance, (lowest - 1e-3 - above0) / descent);
  if (t >= t_end) return false;
  auto gap = [&](double at, Eigen::Vector2d& g) {
    return o.z() + at * d.z() - height(o.x() + at * d.x(), o.y() + at * d.y(), g);
  };
  // March from above the ground in steps that cannot pass it: the gap falls at most at
  // `fastest` per metre, with the slope bound of the bumps near the current point (steps stay
  // within half a tile of it); close to the ground, secant steps inside the bracket.
  const double horizontal = std::hypot(d.x(), d.y());
  const double plane_slope = std::hypot(p.grade, p.bank) + p.cross_fall;
  const double max_step = horizontal > 1e-9 ? 0.5 * kTileNodes * cell_ / horizontal : 1e9;
  Eigen::Vector2d g;
  double above = gap(t, g);
  if (above < 0.0) return false;  // starts under the ground
  // Steps of at least 2 cm keep grazing rays moving; a crossing inside one is found by regula
  // falsi.
  const double min_step = 0.02;
  for (int iteration = 0; iteration < 5000 && above > 1e-5; ++iteration) {
    const double x = o.x() + t * d.x(), y = o.y() + t * d.y();
    const double bumps_near = bumpSlopeNear(x, y);
    double step = 0.0;
    const double slope = d.z() - g.x() * d.x() - g.y() * d.y();
    if (bumps_near == 0.0 && slope < -1e-9) {
      // No bumps within reach: the ground is piecewise planar, so a Newton step lands on it or,
      // past a kink, either above it or under it (then bisected below).
      step = std::min(-above / slope, max_step);
    } else {
      const double fastest = -d.z() + (plane_slope + bumps_near) * horizontal;
      step = std::max(min_step, std::min(above / fastest, max_step));
    }
    const double next = std::min(t + step, t_end);
    Eigen::Vector2d next_g;
    const double next_above = gap(next, next_g);
    if (next_above < 0.0) {
      t = crossingInBracket(gap, t, above, next, next_above);
      above = 0.0;
      break;
    }
    if (next >= t_end) return false;
    t = next;
    above = next_above;
    g = next_g;
  }
  if (above > 1e-3 || !(t > min_distance && t < max_distance)) return false;
  distance = t;
  return true;
}
}  // namespace lps
