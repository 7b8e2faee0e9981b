#include "app/lps/AssistInput.h"

#include <CLI/CLI.hpp>
#include <filesystem>

namespace lps::cli {
namespace fs = std::filesystem;

Result<std::vector<ScanEntry>> listAssistScans(const std::string& input,
                                               const std::string& sequences) {
  std::error_code ec;
  if (fs::is_regular_file(input, ec)) {
    const fs::path scan(input);
    ScanEntry e;
    e.scan_path = input;
    const std::string name = scan.filename().string();
    e.frame = name.substr(0, name.find('.'));
    // .../sequences/NN/velodyne/F.bin names its sequence; a loose file is sequence 00.
    const fs::path folder = scan.parent_path();
    const fs::path sequence = folder.parent_path();
    const bool in_layout = folder.filename() == "velodyne" && !sequence.empty();
    e.sequence = in_layout ? sequence.filename().string() : "00";
    if (in_layout) {
      e.label_path = (sequence / "labels" / (e.frame + ".label")).string();
      e.has_labels = fs::exists(e.label_path, ec);
    }
    return std::vector<ScanEntry>{e};
  }
  auto dataset = SemanticKittiDataset::open(input, parseSequenceList(sequences));
  if (!dataset) return dataset.error();
  return dataset->allScans();
}

std::string assistOutputPath(const std::string& out, const std::string& kind,
                             const ScanEntry& entry) {
  return (fs::path(out) / "sequences" / entry.sequence / kind / (entry.frame + ".label")).string();
}

void addAssistInputOptions(CLI::App* cmd, std::string& input, std::string& sequences,
                           std::string& out, const std::string& out_help) {
  cmd->add_option("input", input,
                  "SCAN (.bin/.pcd) or DATASET with sequences/NN/velodyne/ (or one sequence "
                  "folder)")
      ->required();
  cmd->add_option("--sequences", sequences,
                  "Comma-separated sequences of DATASET, e.g. 00,01 (default: all)");
  cmd->add_option("--out", out, out_help);
}

}  // namespace lps::cli
