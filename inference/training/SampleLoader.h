#pragma once
// Batches for the trainer, prepared by a background thread. Which scans form batch `step` and
// how they are augmented, mixed or stripped of remission depend only on (seed, step)
// (BatchComposition.h), so a resumed run sees exactly the data an uninterrupted one would.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "inference/training/BatchComposition.h"
#include "inference/training/TrainingSample.h"
#include "model/io/SemanticKittiDataset.h"

namespace lps::inference {

struct TrainingBatch {
  int64_t step = 0;
  torch::Tensor input;     // B x 5 x ih x iw
  torch::Tensor range;     // B x 1 x ih x iw
  torch::Tensor semantic;  // B x ih x iw
  torch::Tensor instance;  // B x ih x iw
  torch::Tensor occupied;  // B x ih x iw bool
  std::string error;       // a scan that could not be read: the run stops with this message
};

// Index of the scan used for slot `slot` of batch `step`: epochs are seeded permutations.
std::size_t scanIndexFor(uint64_t seed, int64_t step, int batch_size, int slot, std::size_t count);

// The labelled (simulated) scans and the real pseudo-labelled ones (may be empty).
struct TrainingScans {
  std::vector<ScanEntry> labelled;
  std::vector<ScanEntry> pseudo;
};

class SampleLoader {
 public:
  // `composition`'s scan counts and batch size are taken from `scans` and `batch_size`.
  SampleLoader(TrainingScans scans, LabelSchema schema, SampleRecipe recipe, int batch_size,
               BatchCompositionOptions composition, int64_t first_step, int64_t end_step,
               int prefetch = 3);
  ~SampleLoader();
  SampleLoader(const SampleLoader&) = delete;
  SampleLoader& operator=(const SampleLoader&) = delete;

  // Blocks until the next batch is ready.
  TrainingBatch next();
  TrainingBatch make(int64_t step) const;  // the same batch, built on the calling thread

 private:
  void run();
  struct LoadedScan {
    Scan scan;
    PanopticLabels labels;
  };
  Status load(SampleDomain domain, std::size_t scan, LoadedScan& out) const;

  TrainingScans scans_;
  LabelSchema schema_;
  SampleRecipe recipe_;
  int batch_size_;
  BatchCompositionOptions composition_;
  int64_t next_step_;
  int64_t end_step_;
  int prefetch_;
  std::deque<TrainingBatch> ready_;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool stop_ = false;
  std::thread worker_;
};

}  // namespace lps::inference
