#pragma once
// Measures the labelled scans of a dataset in SemanticKITTI layout (DATASET/sequences/NN/
// velodyne/*.bin or the other formats SemanticKittiDataset lists, labels/*.label).

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "model/core/ChainedSetter.h"
#include "model/core/Result.h"
#include "model/schema/LabelSchema.h"
#include "model/statistics/DatasetStatistics.h"

namespace lps {

struct DatasetMeasurementOptions {
  std::vector<std::string> sequences;  // empty: all
  std::size_t max_scans = 0;           // 0: every labelled scan; else that many, evenly spaced
  StatisticsOptions statistics;
  // Called after each scan with (scans done, scans to do).
  std::function<void(std::size_t, std::size_t)> progress;
  LPS_SETTER(setSequences, sequences)
  LPS_SETTER(maxScans, max_scans)
};

struct DatasetMeasurement {
  DatasetStatistics statistics;
  std::size_t scans_without_labels = 0;  // listed in velodyne/ but skipped
};

// Bad input: no such folder, no labelled scan, an unreadable file, or a label file whose count
// differs from its scan's points (the message names the label file).
Result<DatasetMeasurement> measureDataset(const std::string& root, const LabelSchema& schema,
                                          const DatasetMeasurementOptions& options = {});

// Positions of `wanted` scans spread evenly over `available` (all when wanted is 0 or larger).
std::vector<std::size_t> evenlySpacedScans(std::size_t available, std::size_t wanted);

}  // namespace lps
