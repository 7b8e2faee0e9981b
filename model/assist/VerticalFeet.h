#pragma once
// Ground points that are really the bottom of an upright surface (a wall, a fence, a car's
// side), found along the beams: a laser's next beam up at the same bearing hits the same thing
// right above the point when the point lies on something upright, at about the same horizontal
// range, while on open ground it lands much further out. So a ground point whose upper beam
// neighbour is not ground, higher, and at nearly the same horizontal range is on an upright
// surface, and so are the ground points straight below it found the same way; unless the
// surface ends in ground before it is `min_height` tall (a curb's riser, the sidewalk's edge).
// Works at any range (the beams' spacing, not a fixed cell, sets the neighbourhood), so it also
// reaches the feet of far buildings that a plane band takes in.

#include <cstdint>
#include <vector>

#include "model/assist/BeamNeighbours.h"
#include "model/core/ChainedSetter.h"
#include "model/core/Scan.h"

namespace lps {

struct VerticalFeetOptions {
  // A step from a point to its upper neighbour counts as upright when it leans at most this
  // far from the vertical (degrees) and rises at least `min_rise` metres (sensor noise).
  float max_lean_degrees = 20.f;
  float min_rise = 0.02f;
  // The upright surface must reach this high above the point, climbed beam by beam: a curb's
  // riser (part of the sidewalk) stops lower.
  float min_height = 0.25f;

  LPS_SETTER(maxLeanDegrees, max_lean_degrees)
  LPS_SETTER(minHeight, min_height)
};

// Clears `is_ground` for the points on upright surfaces; returns how many it cleared. Nothing
// changes where `beams` found no beams in the scan.
std::size_t clearVerticalFeet(const Scan& scan, const BeamNeighbours& beams,
                              std::vector<uint8_t>& is_ground,
                              const VerticalFeetOptions& options = {});

}  // namespace lps
