#pragma once
// Ground that the plane band misses where the surface bends (terrain rising beside the road, a
// bin whose plane the road sets): along the beams, the ground continues outward from one beam's
// hit to the next beam's at nearly the same height. So a non-ground point whose next beam down
// (same or neighbouring azimuth) is ground, a little closer to the sensor, with a slope between
// them of at most `max_slope_degrees`, is ground too; bottom beam first, so that the ground
// grows outward beam by beam. A wall, a car's side or a curb's riser is far steeper and stops it.

#include <cstdint>
#include <vector>

#include "model/assist/BeamNeighbours.h"
#include "model/core/Scan.h"

namespace lps {

struct BeamGroundGrowthOptions {
  float max_slope_degrees = 10.f;
  // The step outward must be shorter than this share of the range (beyond it, the beams passed
  // over something: a gap, not a surface).
  float max_gap = 0.1f;
  // Only points at horizontal ranges in [min_range, max_range) grow (the segmentation's extent).
  float min_range = 0.f;
  float max_range = 1e9f;
};

// Sets `is_ground` for the points the ground reaches along the beams; returns how many.
std::size_t growGroundAlongBeams(const Scan& scan, const BeamNeighbours& beams,
                                 std::vector<uint8_t>& is_ground,
                                 const BeamGroundGrowthOptions& options = {});

}  // namespace lps
