#pragma once
// Ground points of one scan, in the spirit of Patchwork++ (Lee, Lim, Myung; IROS 2022): the
// ground around the sensor is cut into a concentric zone model (bins that grow with range, so
// that far bins still hold points), a plane is fitted in each bin from its lowest points, and a
// bin's plane is refused as ground when it stands too steep, holds too few of the bin's points
// to be its surface, or, near the sensor, lies too high above the sensor's own ground and is not
// flat. The elevation limits adapt to the scan: they
// start from the sensor height (estimated from the scan when not given) and follow the bins that
// were accepted with certainty. Last, the feet of walls, fences and wheels, which a plane band
// cannot tell from the ground, are taken out: along the beams (a point with an upright surface
// right above it) and column by column, after the ground has grown along the beams where the
// surface bends away from its bin's plane. Pure function of the scan; no state carries between
// scans.

#include <array>
#include <cstdint>
#include <vector>

#include "model/core/ChainedSetter.h"
#include "model/core/Scan.h"

namespace lps {

struct GroundSegmentationOptions {
  // Metres above the ground; 0 estimates it from the scan (the lowest points near the sensor).
  float sensor_height = 0.f;
  float min_range = 2.7f;  // closer points are the recording car itself
  float max_range = 80.f;
  // Concentric zones: rings and sectors per zone, the outer range of each zone. The zone
  // layout is the paper's (4 zones, 2/4/4/4 rings, 16/32/54/32 sectors).
  std::array<int, 4> zone_rings = {2, 4, 4, 4};
  std::array<int, 4> zone_sectors = {16, 32, 54, 32};
  int seed_points = 20;           // the lowest points whose mean height starts the seeds
  float seed_margin = 0.125f;     // seeds: at most this far above that mean
  float plane_distance = 0.125f;  // a point this close to (or below) its bin's plane is ground
  int iterations = 3;             // refits of the plane on its own ground points
  // A sparser bin keeps its points unclassified (non-ground), and a bin's plane that holds fewer
  // of its points is not ground either (the lowest few of a wall or a tree, reflections).
  int min_bin_points = 10;
  float min_upright = 0.707f;  // |normal.z| of a ground plane, cos 45 degrees
  int near_rings = 4;          // the first rings over all zones get the elevation check
  // Initial elevation limit of the near rings, metres above the sensor's ground, and flatness
  // limit (smallest eigenvalue of the plane's covariance, m^2) under which an elevated plane
  // still counts as ground (a ramp, a raised car park).
  std::array<float, 4> elevation_limits = {0.523f, 0.746f, 0.879f, 1.125f};
  std::array<float, 4> flatness_limits = {0.0005f, 0.000725f, 0.001f, 0.001f};
  // Vertical planes under the seeds (walls) taken out first, up to this many per bin: seeds up
  // to `wall_seed_margin` above the lowest, wall points within `wall_distance` of its plane.
  int wall_rounds = 3;
  float wall_seed_margin = 0.25f;
  float wall_distance = 0.1f;
  // A near-ring bin refused as elevated and uneven comes back when its flatness is within this
  // many standard deviations of the ring's accepted bins (a gentle slope is not an object).
  float revert_sigmas = 1.5f;
  // Bins with too few points for a plane of their own test their points against the plane of
  // the next ground bin towards the sensor.
  bool borrow_inner_plane = true;
  // Feet of things standing on the ground: in a `foot_cell` square column of space (metres;
  // 0 = off) whose non-ground points start within `foot_start` of its lowest ground point and
  // reach `foot_height` above it, ground points more than `foot_lift` above that lowest point
  // are the thing's foot, not ground. Chosen on simulated sequences (README).
  float foot_cell = 0.2f;
  float foot_start = 0.3f;
  float foot_height = 0.5f;
  float foot_lift = 0.05f;
  // Before the column step, along the beams: first the ground grows outward from each beam's
  // ground hit to the next beam's where the slope between them is at most `grow_slope_degrees`
  // and the step shorter than `grow_max_gap` of the range (BeamGroundGrowth.h; 0 = off); then
  // ground points on upright surfaces are cleared: the step to the point's next beam up leans at
  // most `upright_lean_degrees` from the vertical (VerticalFeet.h; 0 = off). Both chosen on
  // simulated sequences (README).
  float grow_slope_degrees = 10.f;
  float grow_max_gap = 0.1f;
  float upright_lean_degrees = 20.f;
  float upright_min_height = 0.25f;  // how high that surface must reach (not a curb)
  // Adaptive limit per near ring: mean + this many standard deviations of the elevation of the
  // bins accepted there, never above the initial limit.
  float adaptive_sigmas = 2.f;

  LPS_SETTER(sensorHeight, sensor_height)
  LPS_SETTER(minRange, min_range)
  LPS_SETTER(maxRange, max_range)
  LPS_SETTER(planeDistance, plane_distance)
  LPS_SETTER(seedMargin, seed_margin)
  LPS_SETTER(footCell, foot_cell)
  LPS_SETTER(growSlopeDegrees, grow_slope_degrees)
  LPS_SETTER(uprightLeanDegrees, upright_lean_degrees)
  LPS_SETTER(minUpright, min_upright)
  LPS_SETTER(minBinPoints, min_bin_points)
  LPS_SETTER(wallRounds, wall_rounds)
  LPS_SETTER(revertSigmas, revert_sigmas)
  LPS_SETTER(adaptiveSigmas, adaptive_sigmas)
  LPS_SETTER(borrowInnerPlane, borrow_inner_plane)
};

struct GroundPlane {
  float nx = 0.f, ny = 0.f, nz = 1.f, d = 0.f;  // n . p + d = 0, nz >= 0
  float elevation = 0.f;                        // mean height of the plane's points, sensor frame
  float flatness = 0.f;                         // smallest covariance eigenvalue
  int points = 0;
  bool ground = false;
};

struct GroundSegmentation {
  std::vector<uint8_t> is_ground;  // per point, 1 = ground
  // Per point, 1 = taken into the ground by the plane band (or the growth) and out again by the
  // upright step: the foot of something upright, or the ground right in front of it (under a
  // car's side), which the beams cannot tell apart. Empty when the upright step is off.
  std::vector<uint8_t> upright_cleared;
  float sensor_height = 0.f;      // as given or estimated
  std::vector<GroundPlane> bins;  // per concentric bin (zone-major, ring, sector)
  std::size_t groundCount() const;
};

GroundSegmentation segmentGround(const Scan& scan, const GroundSegmentationOptions& options = {});

}  // namespace lps
