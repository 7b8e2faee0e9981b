#pragma once
// Runs the consistency checks over a SemanticKITTI-layout dataset, scan by scan in sequence and
// frame order: the checks of each labelled scan, then the sequence checks (instance class
// changes always, flicker where the sequence has poses).

#include <functional>
#include <string>
#include <vector>

#include "model/core/Result.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/schema/LabelSchema.h"
#include "model/workflow/ConsistencyOptions.h"
#include "model/workflow/ConsistencyProblem.h"

namespace lps {

struct DatasetCheckReport {
  std::vector<ConsistencyProblem> problems;
  std::size_t scans_checked = 0;
  std::size_t scans_without_labels = 0;
  std::vector<std::string> sequences_without_poses;  // flicker was not checked there
};

// "00/000042" for a scan of sequence 00.
std::string scanName(const ScanEntry& entry);

// Bad input (an unreadable scan or label file, malformed poses) fails the whole run: it is a
// problem of the run, not of the labels. A label file whose size is not a whole number of labels
// or whose count differs from the scan is a point_count_mismatch.
Result<DatasetCheckReport> checkDataset(const SemanticKittiDataset& dataset,
                                        const LabelSchema& schema,
                                        const ConsistencyOptions& options = {},
                                        const std::function<void(const ScanEntry&)>& on_scan = {});

// The sequence checks of one scan, with `labels` as they are now (edited, perhaps), against the
// labelled scan before it in its sequence: instance_class_change against that scan, and
// class_flicker when the sequence has poses. Empty when there is no such scan or it does not
// fit (its own point_count_mismatch is for checkDataset to report).
Result<std::vector<ConsistencyProblem>> checkAgainstPreviousScan(
    const SemanticKittiDataset& dataset, const ScanEntry& entry, const Scan& scan,
    const PanopticLabels& labels, const LabelSchema& schema,
    const ConsistencyOptions& options = {});

}  // namespace lps
