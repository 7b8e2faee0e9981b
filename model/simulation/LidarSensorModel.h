#pragma once
// The simulated Velodyne HDL-64E as mounted on the KITTI car. Defaults follow the real
// SemanticKITTI scan in ../shared/data (REFERENCE.md section 2): rows 0-31 about 1/3 degree
// apart from +2.5 degrees down, rows 32-63 about 1/2 degree apart down to about -23.8 degrees
// (the data sheet's nominal table is +2 to -24.9; KITTI's calibrated beams sit ~0.5 degree
// higher), about 2000 returns per row (a 0.18 degree step: the files keep about every second
// 0.09 degree firing), 80 m range, and the car's hood blocking the lowest beams straight ahead.

#include <vector>

#include "model/core/ChainedSetter.h"

namespace lps {

struct LidarSensorModel {
  int beams = 64;
  double top_elevation_degrees = 2.5;
  double upper_step_degrees = 1.0 / 3.0;        // beams 0-31
  double block_gap_degrees = 0.6;               // from beam 31 to beam 32
  double lower_step_degrees = 0.495;            // beams 32-63
  double beam_elevation_jitter_degrees = 0.05;  // per-laser calibration offsets
  double azimuth_step_degrees = 0.18;
  // Share of the firings half way between two kept ones that a file keeps as well, measured from
  // the yaw gaps within the rows of five scans of the real run (semantickitti_seq00_run frames
  // 10, 30, ..., 90): after a firing with a return 8.1% (pairs of half-step gaps, 43,756 among
  // 540,000 full steps), after one without 63% (5,929 gaps of 1.5 steps against 3,408 of 2).
  // Keeping them after misses is what keeps real upper rows 86-97% full.
  double kept_half_step_share = 0.081;
  double kept_half_step_after_miss_share = 0.63;
  double mount_height = 1.73;  // metres above the ground
  double min_range = 1.0;
  double max_range = 80.0;
  double range_noise_sigma = 0.02;  // metres
  double dropout_probability = 0.01;
  // Far returns read remission 0 more and more often: none below `zero_remission_start_m`, all
  // beyond `zero_remission_full_m` (fitted to SemanticKITTI 00/0-2: 32% zeros at 30-50 m, 77%
  // at 50-80 m).
  double zero_remission_start_m = 25.0;
  double zero_remission_full_m = 65.0;
  double rotation_hz = 10.0;
  // The recording car's body as measured on real KITTI scans (VehicleBodyMask.h): bonnet, boot,
  // rear posts, mast. When off, only a simple hood model below blocks the lowest beams ahead.
  bool kitti_body_mask = true;
  // Hood: beams below `hood_top_elevation` lose returns within a yaw half-width that grows by
  // `hood_widening` degrees per degree of elevation, up to `hood_max_half_width`.
  double hood_top_elevation_degrees = -20.5;
  double hood_base_half_width_degrees = 10.0;
  double hood_widening = 3.5;
  double hood_max_half_width_degrees = 21.0;

  LPS_SETTER(setBeams, beams)
  LPS_SETTER(topElevationDegrees, top_elevation_degrees)
  LPS_SETTER(upperStepDegrees, upper_step_degrees)
  LPS_SETTER(blockGapDegrees, block_gap_degrees)
  LPS_SETTER(lowerStepDegrees, lower_step_degrees)
  LPS_SETTER(beamElevationJitterDegrees, beam_elevation_jitter_degrees)
  LPS_SETTER(azimuthStepDegrees, azimuth_step_degrees)
  LPS_SETTER(keptHalfStepShare, kept_half_step_share)
  LPS_SETTER(keptHalfStepAfterMissShare, kept_half_step_after_miss_share)
  LPS_SETTER(mountHeight, mount_height)
  LPS_SETTER(minRange, min_range)
  LPS_SETTER(maxRange, max_range)
  LPS_SETTER(rangeNoiseSigma, range_noise_sigma)
  LPS_SETTER(dropoutProbability, dropout_probability)
  LPS_SETTER(rotationHz, rotation_hz)
  LPS_SETTER(kittiBodyMask, kitti_body_mask)
  LPS_SETTER(hoodTopElevationDegrees, hood_top_elevation_degrees)

  // Elevation of each beam in degrees, beam 0 (the top one, row 0 of the file) first.
  std::vector<double> beamElevationsDegrees() const;
  // Whether the car's hood blocks a beam at this elevation and yaw (degrees, 0 = ahead).
  bool hoodBlocks(double elevation_degrees, double yaw_degrees) const;
  // Share of the firings of `beam` (at `elevation_degrees`) at `yaw_degrees` that the car's
  // body blocks: the measured mask for 64 beams when it is on, else the hood model (0 or 1).
  double bodyBlockedShare(int beam, double elevation_degrees, double yaw_degrees) const;
  // Firings per beam per revolution.
  int firingsPerRevolution() const;
};

}  // namespace lps
