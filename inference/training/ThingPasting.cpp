#include "inference/training/ThingPasting.h"

#include <torch/torch.h>

#include <stdexcept>

#include "inference/training/LaserMix.h"

namespace lps::inference {

TrainingSample pasteThings(const TrainingSample& target, const TrainingSample& source,
                           const std::vector<int>& thing_classes) {
  if (!source.semantic.sizes().equals(target.semantic.sizes()) ||
      !source.input.sizes().equals(target.input.sizes())) {
    throw std::invalid_argument("pasteThings: the two samples differ in size");
  }
  auto thing = torch::zeros_like(source.semantic, torch::kBool);
  for (int c : thing_classes) thing = thing | source.semantic.eq(c);
  const auto source_range = source.range[0], target_range = target.range[0];
  const auto nearer = target.occupied.logical_not() | source_range.lt(target_range);
  const auto paste = thing & source.instance.gt(0) & source.occupied & nearer;  // H x W
  TrainingSample out;
  out.input = torch::where(paste, source.input, target.input);  // broadcasts over channels
  out.range = torch::where(paste, source.range, target.range);
  out.occupied = target.occupied | paste;
  out.semantic = torch::where(paste, source.semantic, target.semantic);
  out.instance = torch::where(paste, source.instance + kPartnerInstanceOffset, target.instance);
  return out;
}

}  // namespace lps::inference
