#pragma once
// The height of a simulated scene's ground: a tilted plane (the street's grade and bank), the
// road's cross-fall (its centre line is highest, water runs to the kerbs) and gentle bumps in
// unpaved ground that fade out towards paved surfaces. Heights are relative to the main street's
// centre line at x = 0; the bumps are kept in a raster so that a height costs one bilinear look-up.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace lps {

struct SceneRay;
class GroundMap;

struct GroundReliefOptions {
  double grade = 0.0;             // rise per metre along +x
  double bank = 0.0;              // rise per metre along +y
  double cross_fall = 0.0;        // fall per metre away from y = 0 ...
  double cross_fall_width = 0.0;  // ... up to |y| = this (the kerbs)
  double bump_amplitude = 0.0;    // metres, in unpaved ground far enough from paved ground
  double bump_fade = 4.0;         // metres from paved ground over which the bumps grow in
  double bump_wavelength = 14.0;  // metres, of the longest of the bump waves
  uint64_t seed = 1;
};

class GroundRelief {
 public:
  GroundRelief() = default;  // flat: z = 0 everywhere
  // The bumps cover `ground`'s extent; paved kinds (road, markings, parking, sidewalk) and the
  // `flat` footprints (convex quads, corners in order: buildings) stay smooth. Outside the
  // extent only the plane and the cross-fall apply.
  using Footprint = std::array<Eigen::Vector2d, 4>;
  GroundRelief(const GroundReliefOptions& options, const GroundMap& ground,
               const std::vector<Footprint>& flat = {});

  double height(double x, double y) const;
  // Height plus its gradient (dh/dx, dh/dy).
  double height(double x, double y, Eigen::Vector2d& gradient) const;
  // Unit normal, pointing up.
  Eigen::Vector3d normal(double x, double y) const;

  // Distance along the ray at which it meets the ground, in (min_distance, max_distance).
  bool intersect(const SceneRay& ray, double min_distance, double max_distance,
                 double& distance) const;

  const GroundReliefOptions& options() const { return options_; }

 private:
  double bump(double x, double y, Eigen::Vector2d& gradient) const;
  void markInside(const Footprint& quad, std::vector<uint8_t>& marked) const;
  // Bound on the bumps' slope anywhere within half a tile of (x, y).
  double bumpSlopeNear(double x, double y) const;

  GroundReliefOptions options_;
  double min_x_ = 0.0, min_y_ = 0.0, cell_ = 0.5;
  int columns_ = 0, rows_ = 0;  // raster nodes
  std::vector<float> bumps_;    // node heights, row-major
  double bump_high_ = 0.0;      // highest and lowest bump
  double bump_low_ = 0.0;
  double max_slope_ = 0.0;               // bound on the bumps' |gradient| anywhere
  static constexpr int kTileNodes = 16;  // 8 m tiles
  int tile_columns_ = 0, tile_rows_ = 0;
  std::vector<float> tile_slope_;  // per tile: the steepest bump slope in it or its neighbours
};

}  // namespace lps
