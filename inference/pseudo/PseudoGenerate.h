#pragma once
// `lps pseudo generate`: pseudo labels for unlabelled scans with a chosen setting. Writes, under
// OUT, a SemanticKITTI layout (sequences/NN/velodyne links to the source scans,
// sequences/NN/labels/*.label written atomically) that `lps train --pseudo OUT` reads, a
// candidate table per sequence (sequences/NN/candidates.csv) and OUT/manifest.json (model
// SHA-256, params, P_limit, counts kept and dropped by reason).

#include <functional>
#include <string>
#include <vector>

#include "inference/fusion/ControlParameters.h"
#include "inference/pseudo/PseudoLabelRegularisation.h"
#include "model/backprojection/KnnBackProjector.h"
#include "model/core/Result.h"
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
  std::string manifest_path;
  double seconds = 0;
};

using GenerateProgress = std::function<void(std::size_t done, std::size_t total)>;

Result<PseudoGenerateReport> generatePseudoLabels(const PseudoGenerateOptions& options,
                                                  const LabelSchema& schema,
                                                  const GenerateProgress& progress = {});

// Column names of the candidate table, in order.
const std::vector<std::string>& candidateTableColumns();

}  // namespace lps::inference
