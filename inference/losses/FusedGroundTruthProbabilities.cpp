#include "inference/losses/FusedGroundTruthProbabilities.h"

#include <torch/torch.h>

#include "inference/detection/RoiAlign.h"
#include "inference/fusion/PanopticFusion.h"

namespace lps::inference {

torch::Tensor fusedGroundTruthProbabilities(InstanceHeadImpl& head,
                                            const std::vector<torch::Tensor>& pyramid,
                                            const torch::Tensor& semantic_logits,
                                            const GroundTruthInstances& gt,
                                            const std::vector<int>& thing_classes,
                                            const std::vector<int>& stuff_classes) {
  const int64_t H = semantic_logits.size(1), W = semantic_logits.size(2);
  const int64_t G = gt.size();
  if (G == 0) return torch::zeros({0, H, W}, semantic_logits.options());
  const auto boxes = gt.boxes.to(semantic_logits.options());
  const auto rois = torch::cat({torch::zeros({G, 1}, boxes.options()), boxes}, 1);
  const auto features = multiLevelRoiAlign(
      pyramid, head.options.anchors().strides, rois, head.options.mask_roi_size(),
      head.options.sampling_ratio(), head.options.canonical_size());
  const auto mask_logits = head.mask_head->forward(features);  // G x T x 28 x 28
  std::vector<torch::Tensor> fused;
  for (int64_t i = 0; i < G; ++i) {
    const int64_t thing = gt.things[i].item<int64_t>();
    const auto b = boxes[i];
    const std::array<float, 4> box = {b[0].item<float>(), b[1].item<float>(), b[2].item<float>(),
                                      b[3].item<float>()};
    const auto ml_a = pasteMask(mask_logits[i][thing], box, H, W, 0.f);
    const auto inside = pasteMask(torch::ones({1, 1}, semantic_logits.options()), box, H, W, 0.f);
    const auto ml_b = semantic_logits[thing_classes[thing]] * inside;
    fused.push_back((torch::sigmoid(ml_a) + torch::sigmoid(ml_b)) * (ml_a + ml_b));
  }
  std::vector<int64_t> stuff(stuff_classes.begin(), stuff_classes.end());
  const auto stuff_logits = semantic_logits.index_select(
      0, torch::tensor(stuff, torch::kLong).to(semantic_logits.device()));
  const auto all = torch::cat({stuff_logits, torch::stack(fused)}, 0);
  return torch::softmax(all, 0).slice(0, stuff_logits.size(0));
}

}  // namespace lps::inference
