#pragma once
// RoIAlign (Mask R-CNN, "aligned" half-pixel convention): every output bin averages
// sampling_ratio x sampling_ratio bilinear samples; samples more than one pixel outside the map
// are zero. Built from differentiable tensor ops so a trainer can back-propagate through it.

#include <torch/types.h>

#include <vector>

#include "model/core/ChainedSetter.h"

namespace lps::inference {

struct RoiAlignOptions {
  int64_t output_size = 7;
  double spatial_scale = 1.0;  // feature pixels per input pixel (1 / stride)
  int64_t sampling_ratio = 2;
  LPS_SETTER(setOutputSize, output_size)
  LPS_SETTER(setSpatialScale, spatial_scale)
  LPS_SETTER(setSamplingRatio, sampling_ratio)
};

// features B x C x H x W; rois R x 5 (batch index, x1, y1, x2, y2 in input pixels)
// -> R x C x S x S.
torch::Tensor roiAlign(const torch::Tensor& features, const torch::Tensor& rois,
                       const RoiAlignOptions& options);

// FPN level of each RoI: floor(log2(sqrt(area) / canonical)), clamped to [0, levels - 1].
torch::Tensor roiLevels(const torch::Tensor& rois, double canonical_size, int64_t levels);

// Pools each RoI from its own level of `pyramid` (strides per level).
torch::Tensor multiLevelRoiAlign(const std::vector<torch::Tensor>& pyramid,
                                 const std::vector<int>& strides, const torch::Tensor& rois,
                                 int64_t output_size, int64_t sampling_ratio,
                                 double canonical_size);

}  // namespace lps::inference
