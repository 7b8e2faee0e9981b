#include "model/statistics/DatasetMeasurement.h"

#include "model/io/SemanticKittiDataset.h"

namespace lps {

std::vector<std::size_t> evenlySpacedScans(std::size_t available, std::size_t wanted) {
  if (wanted == 0 || wanted > available) wanted = available;
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < wanted; ++k) out.push_back(k * available / wanted);
  return out;
}

Result<DatasetMeasurement> measureDataset(const std::string& root, const LabelSchema& schema,
                                          const DatasetMeasurementOptions& options) {
  auto dataset = SemanticKittiDataset::open(root, options.sequences);
  if (!dataset) return dataset.error();
  DatasetMeasurement m;
  std::vector<ScanEntry> labelled;
  for (ScanEntry& entry : dataset->allScans()) {
    if (entry.has_labels) {
      labelled.push_back(std::move(entry));
    } else {
      ++m.scans_without_labels;
    }
  }
  if (labelled.empty()) {
    return badInput(root + ": none of the " + std::to_string(m.scans_without_labels) +
                    " scans has a labels/NNNNNN.label file");
  }
  const std::vector<std::size_t> chosen = evenlySpacedScans(labelled.size(), options.max_scans);
  DatasetStatisticsAccumulator accumulator(schema, options.statistics);
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    const ScanEntry& entry = labelled[chosen[k]];
    auto scan = SemanticKittiDataset::loadScan(entry);
    if (!scan) return scan.error();
    // Checks the count and names the label file when it differs.
    auto labels = SemanticKittiDataset::loadLabels(entry, scan->size());
    if (!labels) return labels.error();
    const Status added = accumulator.addScan(*scan, *labels);
    if (!added) return added.error();
    if (options.progress) options.progress(k + 1, chosen.size());
  }
  m.statistics = accumulator.finish();
  m.statistics.dataset = root;
  for (const SequenceInfo& seq : dataset->sequences()) m.statistics.sequences.push_back(seq.name);
  return m;
}

}  // namespace lps
