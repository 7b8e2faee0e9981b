#include "model/assist/ScanPointGraph.h"

#include "model/assist/ClickGroundPrior.h"
#include "model/assist/GroundSegmentation.h"
#include "model/assist/ScanIcp.h"

namespace lps {

PointGraph scanPointGraph(const Scan& scan, const std::vector<uint32_t>& classes,
                          const PointGraphOptions& options) {
  ClickGroundPrior prior = clickGroundPrior(segmentGround(scan));
  if (classes.size() == prior.region.size()) {
    for (std::size_t i = 0; i < classes.size(); ++i) {
      prior.region[i] += ClickGroundPrior::kRegions * classes[i];
    }
  }
  return PointGraph::build(scanPositions(scan), prior.region, options, prior.uncertain);
}

}  // namespace lps
