#include "model/prelabel/PredictionFiles.h"

#include <filesystem>
#include <vector>

#include "model/io/AtomicFile.h"
#include "model/io/LabelFile.h"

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
  const bool have_votes = prediction.vote_share.size() == prediction.size();
  std::vector<float> values;
  values.reserve(2 * prediction.size());
  for (std::size_t i = 0; i < prediction.size(); ++i) {
    values.push_back(prediction.confidence[i]);
    values.push_back(have_votes ? prediction.vote_share[i] : 1.f);
  }
  if (Status s =
          writeFileAtomically(paths.confidence, values.data(), values.size() * sizeof(float));
      !s) {
    return s;
  }
  return writeLabelFile(paths.labels, prediction.labels);
}

}  // namespace lps
