#include "model/metrics/BenchmarkLayout.h"

#include <algorithm>
#include <filesystem>

namespace lps {
namespace fs = std::filesystem;
namespace {

// Sorted file names ending in .label.
std::vector<std::string> labelFilesIn(const fs::path& folder) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".label") {
      names.push_back(entry.path().filename().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> sequencesWithLabels(const fs::path& sequences_folder) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(sequences_folder, ec)) {
    if (entry.is_directory() && fs::is_directory(entry.path() / "labels")) {
      names.push_back(entry.path().filename().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

Result<std::vector<EvaluationPair>> pairBenchmarkFiles(const std::string& dataset,
                                                       const std::string& predictions,
                                                       const std::vector<std::string>& sequences) {
  const fs::path gt_root = fs::path(dataset) / "sequences";
  const fs::path pred_root = fs::path(predictions) / "sequences";
  if (!fs::is_directory(gt_root)) {
    return badInput(dataset + ": no sequences/ folder (expected DATASET/sequences/NN/labels/)");
  }
  if (!fs::is_directory(pred_root)) {
    return badInput(predictions +
                    ": no sequences/ folder (expected PREDICTIONS/sequences/NN/predictions/)");
  }
  const std::vector<std::string> wanted =
      sequences.empty() ? sequencesWithLabels(gt_root) : sequences;
  if (wanted.empty()) return badInput(gt_root.string() + ": no sequence has a labels/ folder");

  std::vector<EvaluationPair> pairs;
  for (const std::string& seq : wanted) {
    const fs::path gt_folder = gt_root / seq / "labels";
    const fs::path pred_folder = pred_root / seq / "predictions";
    if (!fs::is_directory(gt_folder)) return badInput(gt_folder.string() + ": no such folder");
    if (!fs::is_directory(pred_folder)) {
      return badInput(pred_folder.string() + ": no such folder (predictions for sequence " + seq +
                      " are missing; choose sequences with --sequences)");
    }
    const std::vector<std::string> gt_files = labelFilesIn(gt_folder);
    const std::vector<std::string> pred_files = labelFilesIn(pred_folder);
    if (gt_files.empty()) return badInput(gt_folder.string() + ": no .label files");
    for (const std::string& name : gt_files) {
      if (!std::binary_search(pred_files.begin(), pred_files.end(), name)) {
        return badInput((pred_folder / name).string() + ": missing prediction for " +
                        (gt_folder / name).string());
      }
    }
    if (pred_files.size() != gt_files.size()) {
      for (const std::string& name : pred_files) {
        if (!std::binary_search(gt_files.begin(), gt_files.end(), name)) {
          return badInput(pred_folder.string() + ": " + std::to_string(pred_files.size()) +
                          " prediction files for " + std::to_string(gt_files.size()) +
                          " ground-truth label files; " + name + " has no ground truth in " +
                          gt_folder.string());
        }
      }
    }
    for (const std::string& name : gt_files) {
      EvaluationPair p;
      p.sequence = seq;
      p.frame = name.substr(0, name.find('.'));
      p.gt_path = (gt_folder / name).string();
      p.pred_path = (pred_folder / name).string();
      pairs.push_back(std::move(p));
    }
  }
  return pairs;
}

}  // namespace lps
