#include "inference/training/Checkpoint.h"

#include <torch/torch.h>

#include <nlohmann/json.hpp>

#include "inference/weights/ModuleWeightsHdf5.h"

namespace lps::inference {
namespace {

// The network's children registered under their own names beside the optimizer's buffers.
struct CheckpointModule : torch::nn::Module {
  CheckpointModule(EfficientLps& network, const std::vector<torch::Tensor>& momentum) {
    for (const auto& child : network->named_children()) register_module(child.key(), child.value());
    auto optimizer = std::make_shared<torch::nn::Module>();
    auto buffers = std::make_shared<torch::nn::Module>();
    for (std::size_t i = 0; i < momentum.size(); ++i) {
      buffers->register_buffer(std::to_string(i), momentum[i]);
    }
    optimizer->register_module("momentum", buffers);
    register_module("optimizer", optimizer);
  }
};

torch::optim::SGDParamState& stateOf(torch::optim::SGD& optimizer, const torch::Tensor& p) {
  auto& states = optimizer.state();
  const std::string key = c10::guts::to_string(p.unsafeGetTensorImpl());
  auto it = states.find(key);
  if (it == states.end()) {
    auto fresh = std::make_unique<torch::optim::SGDParamState>();
    fresh->momentum_buffer(torch::zeros_like(p));
    it = states.emplace(key, std::move(fresh)).first;
  }
  auto& s = static_cast<torch::optim::SGDParamState&>(*it->second);
  if (!s.momentum_buffer().defined()) s.momentum_buffer(torch::zeros_like(p));
  return s;
}

std::vector<torch::Tensor> momentumBuffers(torch::optim::SGD& optimizer) {
  std::vector<torch::Tensor> out;
  for (auto& group : optimizer.param_groups()) {
    for (auto& p : group.params()) out.push_back(stateOf(optimizer, p).momentum_buffer());
  }
  return out;
}

}  // namespace

std::string CheckpointState::toJson() const {
  nlohmann::json j;
  j["kind"] = "training-checkpoint";
  j["step"] = step;
  j["seed"] = seed;
  j["best_pq"] = best_pq;
  return j.dump();
}

Result<CheckpointState> CheckpointState::fromJson(const std::string& json) {
  try {
    const auto j = nlohmann::json::parse(json);
    if (j.value("kind", "") != "training-checkpoint") {
      return badInput("not a training checkpoint (its provenance says: " + json + ")");
    }
    CheckpointState s;
    s.step = j.at("step").get<int64_t>();
    s.seed = j.at("seed").get<uint64_t>();
    s.best_pq = j.at("best_pq").get<double>();
    return s;
  } catch (const std::exception& e) {
    return badInput(std::string("checkpoint provenance is not valid JSON: ") + e.what());
  }
}

Status saveCheckpoint(const std::string& path, EfficientLps& network, torch::optim::SGD& optimizer,
                      WeightsMetadata metadata, const CheckpointState& state) {
  CheckpointModule module(network, momentumBuffers(optimizer));
  metadata.provenance = state.toJson();
  return saveWeights(path, module, metadata);
}

Result<CheckpointState> loadCheckpoint(const std::string& path, EfficientLps& network,
                                       torch::optim::SGD& optimizer) {
  auto metadata = readWeightsMetadata(path);
  if (!metadata) return metadata.error();
  auto state = CheckpointState::fromJson(metadata->provenance);
  if (!state) return badInput(path + ": " + state.message());
  CheckpointModule module(network, momentumBuffers(optimizer));
  Status loaded = loadWeights(path, module);
  if (!loaded) return loaded.error();
  return state;
}

}  // namespace lps::inference
