#include "model/aggregation/AggregateDisplay.h"

#include "model/colouring/PointColouring.h"

namespace lps {

Scan displayScan(const SequenceAggregate& aggregate, const VoxelDisplaySubset& subset) {
  Scan scan;
  scan.points.reserve(subset.voxelCount());
  for (uint32_t index : subset.displayPoints()) {
    const Eigen::Vector3f& p = aggregate.positions()[index];
    const ScanPointRef ref = aggregate.locate(index);
    scan.points.push_back(
        {p.x(), p.y(), p.z(), aggregate.scan(ref.scan).points[ref.point].intensity});
  }
  scan.source_path = aggregate.entry(0).scan_path;
  return scan;
}

std::vector<Rgb> displayColours(const AggregateAnnotation& annotation,
                                const VoxelDisplaySubset& subset, AggregateColouring colouring) {
  const SequenceAggregate& aggregate = annotation.aggregate();
  std::vector<Rgb> colours;
  colours.reserve(subset.voxelCount());
  for (uint32_t index : subset.displayPoints()) {
    const ScanPointRef ref = aggregate.locate(index);
    if (colouring == AggregateColouring::kScan) {
      colours.push_back(scanColour(ref.scan));
      continue;
    }
    const uint32_t label = annotation.document(ref.scan).labels().raw(ref.point);
    const uint32_t semantic = PanopticLabels::semanticOf(label);
    colours.push_back(colouring == AggregateColouring::kClass
                          ? annotation.schema().rawColour(semantic)
                          : instanceColour(semantic, PanopticLabels::instanceOf(label)));
  }
  return colours;
}

}  // namespace lps
