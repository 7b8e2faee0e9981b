#pragma once
// The click-to-segment graph of one scan: its points, with the scan's ground (segmentGround, as
// ClickGroundPrior.h turns it into regions) as the region prior and, where a network predicted
// the scan, its classes too (a region is a pair of ground region and class), so that a
// selection stops where either changes. Shared by
// `lps interactive-eval` and the window's click tool.

#include <cstdint>
#include <vector>

#include "model/assist/PointGraph.h"
#include "model/core/Scan.h"

namespace lps {

// `classes` per point (any ids, e.g. predicted learning classes); empty = the ground alone.
PointGraph scanPointGraph(const Scan& scan, const std::vector<uint32_t>& classes = {},
                          const PointGraphOptions& options = {});

}  // namespace lps
