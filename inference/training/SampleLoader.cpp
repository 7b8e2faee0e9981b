#include "inference/training/SampleLoader.h"

#include <torch/torch.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace lps::inference {

std::size_t scanIndexFor(uint64_t seed, int64_t step, int batch_size, int slot, std::size_t count) {
  const uint64_t k = static_cast<uint64_t>(step) * batch_size + slot;
  const uint64_t epoch = k / count;
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(seed * 1000003ull + epoch);
  std::shuffle(order.begin(), order.end(), rng);
  return order[k % count];
}

SampleLoader::SampleLoader(std::vector<ScanEntry> scans, LabelSchema schema, SampleRecipe recipe,
                           int batch_size, uint64_t seed, int64_t first_step, int64_t end_step,
                           int prefetch)
    : scans_(std::move(scans)),
      schema_(std::move(schema)),
      recipe_(std::move(recipe)),
      batch_size_(batch_size),
      seed_(seed),
      next_step_(first_step),
      end_step_(end_step),
      prefetch_(prefetch),
      worker_([this] { run(); }) {}

SampleLoader::~SampleLoader() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

TrainingBatch SampleLoader::make(int64_t step) const {
  TrainingBatch batch;
  batch.step = step;
  std::vector<torch::Tensor> input, range, semantic, instance;
  for (int slot = 0; slot < batch_size_; ++slot) {
    const ScanEntry& entry = scans_[scanIndexFor(seed_, step, batch_size_, slot, scans_.size())];
    auto scan = SemanticKittiDataset::loadScan(entry);
    if (!scan) {
      batch.error = scan.message();
      return batch;
    }
    auto labels = SemanticKittiDataset::loadLabels(entry, scan->size());
    if (!labels) {
      batch.error = labels.message();
      return batch;
    }
    const uint64_t augmentation_seed = seed_ ^ (static_cast<uint64_t>(step) * 7919ull + slot) * 0x9E3779B97F4A7C15ull;
    const TrainingSample s = makeTrainingSample(*scan, *labels, schema_, recipe_, augmentation_seed);
    input.push_back(s.input);
    range.push_back(s.range);
    semantic.push_back(s.semantic);
    instance.push_back(s.instance);
  }
  batch.input = torch::stack(input);
  batch.range = torch::stack(range);
  batch.semantic = torch::stack(semantic);
  batch.instance = torch::stack(instance);
  return batch;
}

void SampleLoader::run() {
  while (true) {
    int64_t step;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [&] {
        return stop_ || (static_cast<int>(ready_.size()) < prefetch_ && next_step_ < end_step_);
      });
      if (stop_) return;
      step = next_step_++;
    }
    TrainingBatch batch = make(step);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ready_.push_back(std::move(batch));
    }
    changed_.notify_all();
  }
}

TrainingBatch SampleLoader::next() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return !ready_.empty(); });
  TrainingBatch batch = std::move(ready_.front());
  ready_.pop_front();
  changed_.notify_all();
  return batch;
}

}  // namespace lps::inference
