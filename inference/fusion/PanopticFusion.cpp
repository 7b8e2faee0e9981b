#include "inference/fusion/PanopticFusion.h"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>

namespace lps::inference {

namespace F = torch::nn::functional;

namespace {

constexpr float kOutsideLogit = -1e4f;

struct PixelBox {
  int64_t x0, y0, x1, y1;  // half-open
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};

PixelBox pixelBox(const std::array<float, 4>& box, int64_t height, int64_t width) {
  auto clampTo = [](double v, int64_t hi) {
    return std::clamp<int64_t>(static_cast<int64_t>(v), 0, hi);
  };
  return {clampTo(std::floor(box[0]), width), clampTo(std::floor(box[1]), height),
          clampTo(std::ceil(box[2]), width), clampTo(std::ceil(box[3]), height)};
}

}  // namespace

torch::Tensor pasteMask(const torch::Tensor& mask_logits, const std::array<float, 4>& box,
                        int64_t height, int64_t width, float outside) {
  torch::Tensor full = torch::full({height, width}, outside, mask_logits.options());
  const PixelBox p = pixelBox(box, height, width);
  if (p.empty()) return full;
  torch::Tensor resized =
      F::interpolate(mask_logits.view({1, 1, mask_logits.size(0), mask_logits.size(1)}),
                     F::InterpolateFuncOptions()
                         .size(std::vector<int64_t>{p.y1 - p.y0, p.x1 - p.x0})
                         .mode(torch::kBilinear)
                         .align_corners(false))
          .view({p.y1 - p.y0, p.x1 - p.x0});
  full.slice(0, p.y0, p.y1).slice(1, p.x0, p.x1).copy_(resized);
  return full;
}

PanopticFusionResult fusePanoptic(const torch::Tensor& logits, const Detections& detections,
                                  const PanopticFusionClasses& classes,
                                  const ControlParameters& controls,
                                  const torch::Tensor& occupied_in) {
  const int64_t c = logits.size(0), h = logits.size(1), w = logits.size(2);
  torch::Tensor occupied =
      occupied_in.defined() ? occupied_in.to(torch::kBool) : torch::ones({h, w}, torch::kBool);
  // Class 0 is the ignored class: it never wins.
  torch::Tensor evaluated = logits.slice(0, 1, c);
  auto [semantic_max, semantic_arg] = torch::softmax(evaluated, 0).max(0);
  torch::Tensor semantic = semantic_arg + 1;

  // 1-2: sorted, thresholded, overlap-filtered instances.
  std::vector<int64_t> order(detections.scores.numel());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int64_t>(i);
  auto scores = detections.scores.to(torch::kFloat).contiguous();
  const float* s = scores.data_ptr<float>();
  std::stable_sort(order.begin(), order.end(), [&](int64_t a, int64_t b) { return s[a] > s[b]; });
  torch::Tensor claimed = torch::zeros({h, w}, torch::kBool);
  std::vector<torch::Tensor> fused;
  std::vector<FusedInstance> kept;
  for (int64_t i : order) {
    if (s[i] <= controls.confidence_threshold) continue;
    torch::Tensor b = detections.boxes[i].to(torch::kFloat).contiguous();
    const float* bp = b.data_ptr<float>();
    const std::array<float, 4> box{bp[0], bp[1], bp[2], bp[3]};
    torch::Tensor ml_a = pasteMask(detections.masks[i], box, h, w, kOutsideLogit);
    torch::Tensor mask = torch::sigmoid(ml_a) > controls.mask_threshold;
    const int64_t area = mask.sum().item<int64_t>();
    if (area == 0) continue;
    const double overlap = (mask & claimed).sum().item<int64_t>() / static_cast<double>(area);
    if (overlap > controls.overlap_threshold) continue;
    claimed |= mask;
    const int64_t thing = detections.things[i].item<int64_t>();
    const int learning = classes.things.at(thing);
    const PixelBox p = pixelBox(box, h, w);
    torch::Tensor ml_b = torch::zeros({h, w}, logits.options());
    ml_b.slice(0, p.y0, p.y1)
        .slice(1, p.x0, p.x1)
        .copy_(logits[learning].slice(0, p.y0, p.y1).slice(1, p.x0, p.x1));
    fused.push_back((torch::sigmoid(ml_a) + torch::sigmoid(ml_b)) * (ml_a + ml_b));
    FusedInstance inst;
    inst.learning_class = learning;
    inst.score = s[i];
    inst.box = box;
    kept.push_back(inst);
  }

  // 3-4: stuff logits against fused instance logits.
  std::vector<int64_t> stuff_ids(classes.stuff.begin(), classes.stuff.end());
  torch::Tensor stuff_logits = logits.index_select(0, torch::tensor(stuff_ids, torch::kLong));
  torch::Tensor instance_logits =
      fused.empty() ? torch::empty({0, h, w}, logits.options()) : torch::stack(fused, 0);
  torch::Tensor all = torch::cat({stuff_logits, instance_logits}, 0);
  torch::Tensor winner = all.argmax(0);
  const int64_t n_stuff = static_cast<int64_t>(stuff_ids.size());
  torch::Tensor is_instance = winner >= n_stuff;

  torch::Tensor is_stuff_class = torch::zeros({c}, torch::kBool);
  for (int id : classes.stuff) is_stuff_class[id] = true;
  torch::Tensor semantic_is_stuff = is_stuff_class.index({semantic});

  torch::Tensor out_sem = torch::where(semantic_is_stuff, semantic, torch::zeros_like(semantic));
  torch::Tensor out_inst = torch::zeros({h, w}, torch::kLong);
  std::vector<int64_t> instance_class(kept.size());
  for (size_t k = 0; k < kept.size(); ++k) instance_class[k] = kept[k].learning_class;
  if (!kept.empty()) {
    torch::Tensor k_index = (winner - n_stuff).clamp_min(0);
    torch::Tensor cls = torch::tensor(instance_class, torch::kLong).index({k_index});
    out_sem = torch::where(is_instance, cls, out_sem);
    out_inst = torch::where(is_instance, k_index + 1, out_inst);
  }

  // Pixels below the softmax threshold are left unlabelled.
  if (controls.softmax_threshold > 0) {
    torch::Tensor low = semantic_max < controls.softmax_threshold;
    out_sem.masked_fill_(low, 0);
    out_inst.masked_fill_(low, 0);
  }
  // Small stuff segments become void.
  for (int id : classes.stuff) {
    torch::Tensor region = (out_sem == id) & (out_inst == 0);
    if ((region & occupied).sum().item<int64_t>() < controls.min_stuff_area) {
      out_sem.masked_fill_(region, 0);
    }
  }

  // Instances that won no pixel vanish; the others are renumbered 1..n.
  PanopticFusionResult result;
  torch::Tensor renumber = torch::zeros({static_cast<int64_t>(kept.size()) + 1}, torch::kLong);
  int next = 1;
  for (size_t k = 0; k < kept.size(); ++k) {
    const int64_t pixels =
        ((out_inst == static_cast<int64_t>(k + 1)) & occupied).sum().item<int64_t>();
    if (pixels == 0) continue;
    renumber[k + 1] = next;
    kept[k].instance_id = next++;
    kept[k].pixels = pixels;
    result.instances.push_back(kept[k]);
  }
  out_inst = renumber.index({out_inst});
  out_sem = torch::where((out_inst == 0) & is_instance, torch::zeros_like(out_sem), out_sem);
  result.semantic = out_sem;
  result.instance = out_inst;
  result.confidence = semantic_max;
  return result;
}

}  // namespace lps::inference
