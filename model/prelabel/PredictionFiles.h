#pragma once
// Writes a scan's prediction where `lps predict` puts it, beside the scan in its sequence
// folder: SEQ/predictions/FRAME.label (raw uint32 labels) and SEQ/confidence/FRAME.bin
// (model/prelabel/PredictionConfidenceFile.h), so that `lps eval` and the review dock read what
// the GUI predicted.

#include <string>

#include "model/core/Result.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/prelabel/ScanPrediction.h"

namespace lps {

struct PredictionFilePaths {
  std::string labels;
  std::string confidence;
};

// The sequence folder is the one holding the scan's velodyne/ folder.
PredictionFilePaths predictionFilesFor(const ScanEntry& entry);

// Both files written atomically; the folders are made when missing.
Status writePredictionFiles(const ScanEntry& entry, const ScanPrediction& prediction);

}  // namespace lps
