#pragma once
// Everything the viewers show for one scan: the points, the labels read from disk, the range
// image with its pixel <-> point maps, and (filled by the model workflows later) a prediction
// with per-point confidence.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"
#include "model/core/Scan.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/projection/RangeImage.h"
#include "model/projection/ScanProjector.h"
#include "model/review/PointErrorMap.h"

namespace lps {

struct ViewedScan {
  ScanEntry entry;
  Scan scan;
  RangeImage image;
  std::optional<PanopticLabels> labels;  // on-disk labels (ground truth or saved edits)
  // `labels` are the all-unlabelled start of a scan without a label file (the editor's), not
  // labels anyone made: nothing to compare a prediction with.
  bool labels_blank = false;
  std::optional<PanopticLabels> prediction;  // network output, when a model has run
  std::vector<float> confidence;             // per point in [0, 1]; empty when unknown
  std::vector<std::string> warnings;         // problems that did not stop the scan loading
  // The failure review's error map of this scan, while a review covering it is open.
  std::shared_ptr<const PointErrorMap> review_errors;

  std::size_t pointCount() const { return scan.size(); }
  bool hasLabels() const { return labels.has_value() && labels->size() == scan.size(); }
  // Labels read from (or saved to) its label file: what the error mode compares with.
  bool hasGroundTruth() const { return hasLabels() && !labels_blank; }
  bool hasPrediction() const { return prediction.has_value() && prediction->size() == scan.size(); }
  bool hasConfidence() const { return confidence.size() == scan.size() && !confidence.empty(); }
  bool hasReviewErrors() const {
    return review_errors && review_errors->points.size() == scan.size() && !scan.points.empty();
  }
  // The labels the views colour by: the prediction when there is one and no labels, else labels.
  const PanopticLabels* displayedLabels() const;
};

using ViewedScanPtr = std::shared_ptr<const ViewedScan>;

// Projects `scan` and attaches `labels` (which must match its point count).
ViewedScan makeViewedScan(ScanEntry entry, Scan scan, std::optional<PanopticLabels> labels,
                          const ProjectionConfig& projection = ProjectionConfig());

// Reads the scan file (an error names the file and the problem) and its label file when there
// is one. A broken label file does not stop the scan: it becomes a warning.
Result<ViewedScanPtr> loadViewedScan(const ScanEntry& entry,
                                     const ProjectionConfig& projection = ProjectionConfig());

}  // namespace lps
