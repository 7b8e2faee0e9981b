#include "model/assist/DrawnPointsGraph.h"

#include "model/assist/ClickGroundPrior.h"
#include "model/assist/GroundSegmentation.h"

namespace lps {

std::function<PointGraph()> drawnPointsGraphBuilder(const SequenceAggregate& aggregate,
                                                    const VoxelDisplaySubset& subset,
                                                    const PointGraphOptions& options) {
  const std::vector<uint32_t>& drawn = subset.displayPoints();
  std::vector<Eigen::Vector3f> positions(drawn.size());
  std::vector<ScanPointRef> refs(drawn.size());
  for (std::size_t v = 0; v < drawn.size(); ++v) {
    positions[v] = aggregate.positions()[drawn[v]];
    refs[v] = aggregate.locate(drawn[v]);
  }
  std::vector<std::shared_ptr<const Scan>> scans;
  for (std::size_t s = 0; s < aggregate.scanCount(); ++s) scans.push_back(aggregate.sharedScan(s));
  return [positions = std::move(positions), refs = std::move(refs), scans = std::move(scans),
          options]() {
    std::vector<ClickGroundPrior> priors;
    for (const auto& scan : scans) priors.push_back(clickGroundPrior(segmentGround(*scan)));
    std::vector<uint32_t> region(refs.size());
    std::vector<uint8_t> uncertain(refs.size());
    for (std::size_t v = 0; v < refs.size(); ++v) {
      const ClickGroundPrior& prior = priors[refs[v].scan];
      region[v] = prior.region[refs[v].point];
      uncertain[v] = prior.uncertain[refs[v].point];
    }
    return PointGraph::build(positions, region, options, uncertain);
  };
}

}  // namespace lps
