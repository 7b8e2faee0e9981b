#pragma once
// The plane an instance is cut along: the instance panel's "split by plane" cuts through the
// centroid, across the longer horizontal extent, so that a car parked against another (one
// instance by mistake) parts where the two meet.

#include <cstdint>
#include <optional>
#include <vector>

#include "model/annotation/AnnotationDocument.h"  // SplitPlane
#include "model/core/Scan.h"

namespace lps {

// The vertical plane through the centroid of the finite `points` of `scan` whose normal is the
// x axis when their x extent is at least their y extent, else the y axis. None when no point is
// finite (indices past the scan are skipped).
std::optional<SplitPlane> crossSplitPlane(const Scan& scan, const std::vector<uint32_t>& points);

}  // namespace lps
