#pragma once
// `lps pseudo generate`: pseudo labels for unlabelled scans with a chosen setting. Writes, under
// OUT, a SemanticKITTI layout (sequences/NN/velodyne links to the source scans,
// sequences/NN/labels/*.label written atomically) that `lps train --pseudo OUT` reads, a
// candidate table per sequence (sequences/NN/candidates.csv) and OUT/manifest.json (model
// SHA-256, params, P_limit, counts kept and dropped by reason). For curation it also keeps the
// network's labels before the per-point regularisation (sequences/NN/network_labels/*.label; the
// fusion has applied the softmax threshold to pixels already) and the per-point confidence
// (sequences/NN/confidence/*.conf, model/curation/PointConfidenceFile.h).
//
// Batch use: `shard` picks part of the sorted scan list (sequence, then frame). Each scan also
// gets sequences/NN/scan_candidates/FRAME.csv, written atomically after its other files: its
// candidate rows and counts, tagged with the settings that made them. A scan whose files are all
// there, the right sizes and with the same settings is complete and is skipped (unless `force`).
// When every scan of the list is complete, candidates.csv and manifest.json are assembled from
// the per-scan files, so the set is byte for byte the same however it was split or resumed.

#include <functional>
#include <string>
#include <vector>

#include "inference/ControlParameters.h"
#include "inference/pseudo/PseudoLabelRegularisation.h"
#include "model/backprojection/KnnBackProjector.h"
#include "model/core/Result.h"
#include "model/jobs/ShardSpec.h"
#include "model/schema/LabelSchema.h"

namespace lps::inference {

struct PseudoGenerateOptions {
  std::string model;
  std::string params_path;  // recorded in the manifest (empty: defaults or given controls)
  ControlParameters controls;
  std::string dataset;
  std::vector<std::string> sequences;  // empty = all
  std::string out;
  std::size_t p_limit = 50;
  int threads = 1;
  KnnBackProjectionOptions knn;
  ShardSpec shard;     // the scans this process labels
  bool force = false;  // redo complete scans too
  bool label = true;   // false: only assemble tables and manifest (no network)
  bool merge = true;   // assemble them when every scan of the list is complete
  // Drop labels that disagree with the scan's ground segmentation (ground classes off the
  // ground, other classes on it; model/assist/GroundConsistency.h).
  bool ground_consistent = false;
};

struct SequencePseudoLabels {
  std::string name;
  std::string candidates_path;
  PseudoLabelCounts counts;
};

struct PseudoGenerateReport {
  std::vector<SequencePseudoLabels> sequences;
  PseudoLabelCounts counts;  // all sequences
  std::string model_sha256;
  std::string manifest_path;  // empty while scans of the list are not complete
  double seconds = 0;
  std::size_t scans_in_list = 0;   // every scan of the chosen sequences
  std::size_t scans_labelled = 0;  // by this process
  std::size_t scans_skipped = 0;   // of this shard, complete already
  std::size_t scans_missing = 0;   // of the list, not complete when assembling was tried
  bool merged() const { return !manifest_path.empty(); }
};

using GenerateProgress = std::function<void(std::size_t done, std::size_t total)>;

Result<PseudoGenerateReport> generatePseudoLabels(const PseudoGenerateOptions& options,
                                                  const LabelSchema& schema,
                                                  const GenerateProgress& progress = {});

// The key the per-scan files carry: model, params, P_limit, kNN and schema, hashed. Scans made
// with other settings are not complete for these.
std::string pseudoSettingsKey(const PseudoGenerateOptions& options, const std::string& model_sha256,
                              const LabelSchema& schema);

// Column names of the candidate table, in order.
const std::vector<std::string>& candidateTableColumns();

}  // namespace lps::inference
