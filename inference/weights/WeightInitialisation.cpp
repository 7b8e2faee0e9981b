#include "inference/weights/WeightInitialisation.h"

#include <torch/torch.h>

namespace lps::inference {

void initialiseXavier(torch::nn::Module& module, uint64_t seed) {
  torch::manual_seed(seed);
  torch::NoGradGuard no_grad;
  for (const auto& m : module.modules(/*include_self=*/true)) {
    const bool batch_norm =
        m->as<torch::nn::BatchNorm2d>() != nullptr || m->as<torch::nn::BatchNorm1d>() != nullptr;
    for (auto& p : m->named_parameters(/*recurse=*/false)) {
      torch::Tensor t = p.value();
      if (batch_norm) {
        t.fill_(p.key() == "weight" ? 1.0 : 0.0);
      } else if (t.dim() >= 2) {
        torch::nn::init::xavier_uniform_(t);
      } else {
        t.zero_();
      }
    }
    if (batch_norm) {
      for (auto& b : m->named_buffers(/*recurse=*/false)) {
        if (b.key() == "running_var") {
          b.value().fill_(1.0);
        } else {
          b.value().zero_();
        }
      }
    }
  }
}

}  // namespace lps::inference
