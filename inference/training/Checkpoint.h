#pragma once
// Training checkpoints in HDF5 for exact resume: the network's datasets under their usual names,
// SGD's momentum buffers as "optimizer.momentum.<parameter index>", and the step, seed and best
// validation PQ in the provenance attribute (JSON). The trainer derives every random draw from
// (seed, step), so these are all the state a resumed run needs.

#include <torch/nn/module.h>
#include <torch/optim/sgd.h>

#include <cstdint>
#include <string>

#include "inference/EfficientLps.h"
#include "inference/weights/WeightsMetadata.h"
#include "model/core/Result.h"

namespace lps::inference {

struct CheckpointState {
  int64_t step = 0;  // the next step to run
  uint64_t seed = 0;
  double best_pq = -1.0;
  std::string toJson() const;
  static Result<CheckpointState> fromJson(const std::string& json);
};

Status saveCheckpoint(const std::string& path, EfficientLps& network, torch::optim::SGD& optimizer,
                      WeightsMetadata metadata, const CheckpointState& state);

// Loads into an already built network of the checkpoint's architecture and its optimizer.
Result<CheckpointState> loadCheckpoint(const std::string& path, EfficientLps& network,
                                       torch::optim::SGD& optimizer);

}  // namespace lps::inference
