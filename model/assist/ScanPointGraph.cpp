#include "model/assist/ScanPointGraph.h"

#include "model/assist/GroundSegmentation.h"
#include "model/assist/ScanIcp.h"

namespace lps {

PointGraph scanPointGraph(const Scan& scan, const std::vector<uint32_t>& classes,
                          const PointGraphOptions& options) {
  const GroundSegmentation ground = segmentGround(scan);
  const bool with_classes = classes.size() == ground.is_ground.size();
  std::vector<uint32_t> region(ground.is_ground.size());
  for (std::size_t i = 0; i < region.size(); ++i) {
    region[i] = ground.is_ground[i] + (with_classes ? 2u * classes[i] : 0u);
  }
  return PointGraph::build(scanPositions(scan), region, options);
}

}  // namespace lps
