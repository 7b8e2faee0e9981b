#include "model/workflow/DatasetConsistency.h"

#include <filesystem>
#include <optional>

#include "model/io/LabelFile.h"
#include "model/workflow/ScanConsistency.h"
#include "model/workflow/SequenceConsistency.h"

namespace lps {
namespace {

struct LoadedScan {
  Scan scan;
  PanopticLabels labels;
  std::string name;
  std::size_t pose_index = 0;
};

// Pose line of a frame: KITTI numbers frames by their line in poses.txt.
std::optional<std::size_t> poseIndex(const std::string& frame) {
  try {
    return static_cast<std::size_t>(std::stoul(frame));
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// The labels, or none when the file's size does not match the scan (a problem already added).
Result<std::optional<PanopticLabels>> readMatchingLabels(const ScanEntry& entry, std::size_t points,
                                                         std::vector<ConsistencyProblem>& out) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(entry.label_path, ec);
  if (ec) return badInput(entry.label_path + ": cannot read its size (" + ec.message() + ")");
  if (bytes % sizeof(uint32_t) != 0 || bytes / sizeof(uint32_t) != points) {
    out.push_back(pointCountMismatch(scanName(entry), points, bytes / sizeof(uint32_t)));
    if (bytes % sizeof(uint32_t) != 0)
      out.back().detail += " and " + std::to_string(bytes % sizeof(uint32_t)) + " stray bytes";
    return std::optional<PanopticLabels>();
  }
  auto labels = readLabelFile(entry.label_path, points);
  if (!labels) return labels.error();
  return std::optional<PanopticLabels>(std::move(*labels));
}

}  // namespace

std::string scanName(const ScanEntry& entry) { return entry.sequence + "/" + entry.frame; }

Result<DatasetCheckReport> checkDataset(const SemanticKittiDataset& dataset,
                                        const LabelSchema& schema,
                                        const ConsistencyOptions& options,
                                        const std::function<void(const ScanEntry&)>& on_scan) {
  DatasetCheckReport report;
  auto append = [&](std::vector<ConsistencyProblem> found) {
    for (auto& p : found) report.problems.push_back(std::move(p));
  };
  for (const SequenceInfo& sequence : dataset.sequences()) {
    std::optional<Poses> poses;
    if (!sequence.poses_path.empty()) {
      auto read = dataset.lidarPoses(sequence.name);
      if (!read) return read.error();
      poses = std::move(*read);
    } else {
      report.sequences_without_poses.push_back(sequence.name);
    }
    InstanceClassTracker tracker(schema);
    std::optional<LoadedScan> previous;
    for (const ScanEntry& entry : sequence.scans) {
      if (!entry.has_labels) {
        ++report.scans_without_labels;
        continue;
      }
      if (on_scan) on_scan(entry);
      auto scan = SemanticKittiDataset::loadScan(entry);
      if (!scan) return scan.error();
      auto labels = readMatchingLabels(entry, scan->size(), report.problems);
      if (!labels) return labels.error();
      ++report.scans_checked;
      if (!labels->has_value()) continue;
      LoadedScan current{std::move(*scan), std::move(**labels), scanName(entry), 0};
      append(checkScanLabels(current.scan, current.labels, schema, options, current.name));
      append(tracker.addScan(current.labels, current.name));
      const auto index = poseIndex(entry.frame);
      if (poses && index && *index < poses->size()) {
        current.pose_index = *index;
        if (previous) {
          const RegisteredLabels before{&previous->scan, &previous->labels,
                                        (*poses)[previous->pose_index]};
          const RegisteredLabels now{&current.scan, &current.labels, (*poses)[*index]};
          append(classFlicker(before, now, schema, options, current.name, previous->name));
        }
        previous = std::move(current);
      } else {
        previous.reset();  // no pose: nothing to register the next scan against
      }
    }
  }
  return report;
}

Result<std::vector<ConsistencyProblem>> checkAgainstPreviousScan(
    const SemanticKittiDataset& dataset, const ScanEntry& entry, const Scan& scan,
    const PanopticLabels& labels, const LabelSchema& schema, const ConsistencyOptions& options) {
  std::vector<ConsistencyProblem> out;
  const SequenceInfo* sequence = dataset.sequence(entry.sequence);
  if (!sequence || labels.size() != scan.size()) return out;
  const ScanEntry* previous = nullptr;
  for (const ScanEntry& e : sequence->scans) {
    if (e.frame >= entry.frame) break;  // frames are zero-padded, so text order is frame order
    if (e.has_labels) previous = &e;
  }
  if (!previous) return out;
  auto previous_scan = SemanticKittiDataset::loadScan(*previous);
  if (!previous_scan) return previous_scan.error();
  std::vector<ConsistencyProblem> ignored;
  auto previous_labels = readMatchingLabels(*previous, previous_scan->size(), ignored);
  if (!previous_labels) return previous_labels.error();
  if (!previous_labels->has_value()) return out;
  InstanceClassTracker tracker(schema);
  tracker.addScan(**previous_labels, scanName(*previous));
  out = tracker.addScan(labels, scanName(entry));
  if (sequence->poses_path.empty()) return out;
  auto poses = dataset.lidarPoses(sequence->name);
  if (!poses) return poses.error();
  const auto before = poseIndex(previous->frame), now = poseIndex(entry.frame);
  if (!before || !now || *before >= poses->size() || *now >= poses->size()) return out;
  const RegisteredLabels a{&*previous_scan, &**previous_labels, (*poses)[*before]};
  const RegisteredLabels b{&scan, &labels, (*poses)[*now]};
  for (auto& p : classFlicker(a, b, schema, options, scanName(entry), scanName(*previous)))
    out.push_back(std::move(p));
  return out;
}

}  // namespace lps
