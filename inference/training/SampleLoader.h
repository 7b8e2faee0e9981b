#pragma once
// Batches for the trainer, prepared by a background thread. Which scans form batch `step` and
// how they are augmented depend only on (seed, step), so a resumed run sees exactly the data an
// uninterrupted one would.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "inference/training/TrainingSample.h"
#include "model/io/SemanticKittiDataset.h"

namespace lps::inference {

struct TrainingBatch {
  int64_t step = 0;
  torch::Tensor input;     // B x 5 x ih x iw
  torch::Tensor range;     // B x 1 x ih x iw
  torch::Tensor semantic;  // B x ih x iw
  torch::Tensor instance;  // B x ih x iw
  std::string error;       // a scan that could not be read: the run stops with this message
};

// Index of the scan used for slot `slot` of batch `step`: epochs are seeded permutations.
std::size_t scanIndexFor(uint64_t seed, int64_t step, int batch_size, int slot, std::size_t count);

class SampleLoader {
 public:
  SampleLoader(std::vector<ScanEntry> scans, LabelSchema schema, SampleRecipe recipe,
               int batch_size, uint64_t seed, int64_t first_step, int64_t end_step,
               int prefetch = 3);
  ~SampleLoader();
  SampleLoader(const SampleLoader&) = delete;
  SampleLoader& operator=(const SampleLoader&) = delete;

  // Blocks until the next batch is ready.
  TrainingBatch next();
  TrainingBatch make(int64_t step) const;  // the same batch, built on the calling thread

 private:
  void run();

  std::vector<ScanEntry> scans_;
  LabelSchema schema_;
  SampleRecipe recipe_;
  int batch_size_;
  uint64_t seed_;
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
