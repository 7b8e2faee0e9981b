#include "inference/training/SampleLoader.h"

#include <torch/torch.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "inference/training/LaserMix.h"
#include "inference/training/ThingPasting.h"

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

SampleLoader::SampleLoader(TrainingScans scans, LabelSchema schema, SampleRecipe recipe,
                           int batch_size, BatchCompositionOptions composition, int64_t first_step,
                           int64_t end_step, int prefetch)
    : scans_(std::move(scans)),
      schema_(std::move(schema)),
      recipe_(std::move(recipe)),
      batch_size_(batch_size),
      composition_(composition),
      next_step_(first_step),
      end_step_(end_step),
      prefetch_(prefetch),
      worker_() {
  composition_.batch_size = batch_size_;
  composition_.labelled_scans = scans_.labelled.size();
  composition_.pseudo_scans = scans_.pseudo.size();
  worker_ = std::thread([this] { run(); });
}

SampleLoader::~SampleLoader() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

Status SampleLoader::load(SampleDomain domain, std::size_t index, LoadedScan& out) const {
  const ScanEntry& entry =
      (domain == SampleDomain::kPseudo ? scans_.pseudo : scans_.labelled)[index];
  auto scan = SemanticKittiDataset::loadScan(entry);
  if (!scan) return scan.error();
  auto labels = SemanticKittiDataset::loadLabels(entry, scan->size());
  if (!labels) return labels.error();
  out.scan = std::move(*scan);
  out.labels = std::move(*labels);
  return Status::ok();
}

TrainingBatch SampleLoader::make(int64_t step) const {
  TrainingBatch batch;
  batch.step = step;
  std::vector<torch::Tensor> input, range, semantic, instance, occupied;
  for (int slot = 0; slot < batch_size_; ++slot) {
    const SlotPlan plan = planSlot(composition_, step, slot);
    LoadedScan base, partner;
    Status loaded = load(plan.domain, plan.scan, base);
    const SampleDomain other =
        plan.domain == SampleDomain::kPseudo ? SampleDomain::kLabelled : SampleDomain::kPseudo;
    if (loaded && plan.mixed) loaded = load(other, plan.partner, partner);
    if (!loaded) {
      batch.error = loaded.message();
      return batch;
    }
    // A mix of a scan without remission (an x y z PCD) and one with it would tell the network
    // which pixels are real: then neither keeps its remission.
    const bool drop = plan.drop_remission ||
                      (plan.mixed && (!hasRemission(base.scan) || !hasRemission(partner.scan)));
    TrainingSample s =
        makeTrainingSample(base.scan, base.labels, schema_, recipe_, plan.augmentation_seed, drop);
    if (plan.mixed) {
      const TrainingSample p = makeTrainingSample(partner.scan, partner.labels, schema_, recipe_,
                                                  plan.partner_augmentation_seed, drop);
      s = composition_.mixing.mode == MixMode::kThings
              ? pasteThings(s, p, recipe_.config.thing_classes)
              : laserMix(s, p, composition_.mixing.bands, plan.partner_parity);
    }
    input.push_back(s.input);
    range.push_back(s.range);
    semantic.push_back(s.semantic);
    instance.push_back(s.instance);
    occupied.push_back(s.occupied);
  }
  batch.input = torch::stack(input);
  batch.range = torch::stack(range);
  batch.semantic = torch::stack(semantic);
  batch.instance = torch::stack(instance);
  batch.occupied = torch::stack(occupied);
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
