#pragma once
// The region prior the click-to-segment graphs take from a scan's ground (ScanPointGraph.h,
// DrawnPointsGraph.h): ground, not ground, and a third region for the points the ground's
// upright step took out (GroundSegmentation::upright_cleared), marked uncertain so that crossing
// to them costs PointGraphOptions::uncertain_penalty, not the full region penalty. Why: those
// points are either the foot of an object (the band took it in) or the road right in front of
// an object's side, and the beams cannot tell which. As plain "not ground" the road in front of
// a car joined the car: the first click selected it, and a negative click there, at the car's
// very bottom, took most of the car back (real scans, IoU after 5 clicks 0.881 -> 0.848 when the
// upright step came). As ground, the objects' feet were cut off and a click on them spilled
// into the road (simulated scans, IoU after 5 clicks 0.837 -> 0.810 without the upright step).

#include <cstdint>
#include <vector>

#include "model/assist/GroundSegmentation.h"

namespace lps {

struct ClickGroundPrior {
  std::vector<uint32_t> region;    // per point: 0 not ground, 1 ground, 2 taken out as upright
  std::vector<uint8_t> uncertain;  // per point: 1 where region is 2
  static constexpr uint32_t kRegions = 3;
};

ClickGroundPrior clickGroundPrior(const GroundSegmentation& ground);

}  // namespace lps
