#pragma once
// The facade through which `lps train` (and later the GUI) trains EfficientLPS; no torch include.
// SGD with momentum 0.9 and weight decay 1e-4, linear warm-up then x0.1 steps, gradient
// clipping, Xavier initialisation; L = L_semantic + L_instance + L_refine with each term
// switchable; checkpoints for exact resume; the best model by validation PQ is kept.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "model/core/Result.h"
#include "model/schema/LabelSchema.h"

namespace lps::inference {

struct TrainingOptions {
  std::string preset = "lite";
  std::string architecture_json;  // EfficientLpsConfig::toJson(); overrides `preset` when set
  std::string dataset;
  std::vector<std::string> train_sequences;  // empty: the schema's train split
  std::vector<std::string> val_sequences;    // empty: no validation
  int64_t iterations = 1000;
  std::string out;     // best model by validation PQ (the last one without validation)
  std::string init;    // start from these weights instead of Xavier
  std::string resume;  // checkpoint to resume from
  // Real scans with pseudo labels (`lps pseudo generate`); their unlabelled points are ignored
  // by every loss. The first `pseudo_iterations` steps train on them only (the paper's
  // schedule); after that `pseudo_ratio` of each batch's scans come from them (0: none).
  std::string pseudo_dataset;
  int64_t pseudo_iterations = 0;
  double pseudo_ratio = 0.0;
  // "lasermix": swap inclination bands between the two domains; "things": paste simulated
  // things into the real scans (CoSMix-style)
  std::string mix = "none";
  int mix_bands = 4;
  double mix_probability = 0.5;
  double remission_dropout = 0.0;  // probability a scan's remission is set to 0
  // Validation scans (all of this SemanticKITTI-layout set): training refuses any scan with the
  // same points, in the labelled or the pseudo-labelled set.
  std::string held_out;
  int threads = 2;
  uint64_t seed = 1;
  int batch_size = 2;
  double learning_rate = 0.07;                 // paper
  std::vector<double> lr_drops = {0.75, 0.9};  // fractions of the run at which lr *= 0.1
  int64_t warmup_iterations = 200;
  double momentum = 0.9;
  double weight_decay = 1e-4;
  double clip_norm = 10.0;
  double ohem_fraction = 1.0;  // 0.25 as the official code
  bool semantic_loss = true, instance_loss = true, refine_loss = true;
  bool augment = true;
  int64_t log_every = 10;
  int64_t validate_every = 500;
  int64_t checkpoint_every = 100;
  int max_validation_scans = 50;
  int min_instance_pixels = 10;  // smaller GT instances give no box target
};

struct TrainingProgress {
  int64_t step = 0, iterations = 0;
  double learning_rate = 0, total_loss = 0, iterations_per_second = 0, eta_seconds = 0;
  std::vector<std::pair<std::string, double>> losses;
  double validation_pq = -1, validation_miou = -1;
};

struct TrainingReport {
  int64_t steps_run = 0;
  double seconds = 0;
  double best_pq = -1;
  double final_loss = 0;
  double first_loss = 0;
  std::string checkpoint_path;
  std::string log_path;
  std::string plot_path;
};

using TrainingCallback = std::function<void(const TrainingProgress&)>;

Result<TrainingReport> train(const TrainingOptions& options, const LabelSchema& schema,
                             const TrainingCallback& on_progress = {});

// Where `train` keeps its files beside `out`: <out>.ckpt.h5, <out>.log.csv, <out>.loss.png.
std::string checkpointPathFor(const std::string& out);

}  // namespace lps::inference
