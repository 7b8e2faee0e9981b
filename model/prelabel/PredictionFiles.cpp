#include "model/prelabel/PredictionFiles.h"

#include <filesystem>
#include <vector>

#include "model/io/LabelFile.h"
#include "model/prelabel/PredictionConfidenceFile.h"

namespace lps {

PredictionFilePaths predictionFilesFor(const ScanEntry& entry) {
  namespace fs = std::filesystem;
  const fs::path sequence = fs::path(entry.scan_path).parent_path().parent_path();
  return {(sequence / "predictions" / (entry.frame + ".label")).string(),
          (sequence / "confidence" / (entry.frame + ".bin")).string()};
}

Status writePredictionFiles(const ScanEntry& entry, const ScanPrediction& prediction) {
  namespace fs = std::filesystem;
  if (!prediction.isComplete()) {
    return badInput("prediction of " + entry.scan_path + " has " +
                    std::to_string(prediction.confidence.size()) + " confidences for " +
                    std::to_string(prediction.size()) + " points");
  }
  const PredictionFilePaths paths = predictionFilesFor(entry);
  for (const std::string& file : {paths.labels, paths.confidence}) {
    std::error_code ec;
    fs::create_directories(fs::path(file).parent_path(), ec);
    if (ec) return badInput("cannot create the folder of " + file + ": " + ec.message());
  }
  if (Status s = writePredictionConfidenceFile(paths.confidence, prediction.confidence,
                                               prediction.vote_share);
      !s) {
    return s;
  }
  return writeLabelFile(paths.labels, prediction.labels);
}

}  // namespace lps
