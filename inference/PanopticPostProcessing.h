#pragma once
// Everything after the network, shared by prediction and the pseudo-label generator: panoptic
// fusion at the range image's size (so every pixel maps to its points), pixel labels in the
// schema's raw ids, kNN back-projection of the panoptic ids to every point, per-point
// confidence and the instance list. Identical to the post-processing of Predictor::predict.

#include <torch/types.h>

#include "inference/Predictor.h"
#include "inference/detection/InstanceHead.h"
#include "inference/fusion/PanopticFusion.h"
#include "model/projection/RangeImage.h"

namespace lps::inference {

struct PostProcessingInput {
  const Scan* scan = nullptr;
  const RangeImage* image = nullptr;
  torch::Tensor logits;    // C x h x w semantic logits, already resized to the range image
  torch::Tensor occupied;  // h x w bool, pixels holding a point
  int64_t input_height = 0, input_width = 0;  // network size the detections are expressed in
};

// `detections` in network-input pixels; min_stuff_area is given in network-input pixels too
// and scaled to the range image. Fills labels, confidence, vote_share, instances, the fusion
// and back-projection timings and, when asked, the image outputs.
Prediction postProcessPanoptic(const PostProcessingInput& input, const Detections& detections,
                               const PanopticFusionClasses& classes, const LabelSchema& schema,
                               const ControlParameters& controls,
                               const KnnBackProjectionOptions& knn, bool keep_image_outputs);

// The instances of fused panoptic output among the back-projected labels: point count, 3D box
// and 2D box of the points carrying each instance id with its class (instances without points
// are left out).
std::vector<PredictedInstance> collectPredictedInstances(const Scan& scan, const RangeImage& image,
                                                         const PanopticLabels& labels,
                                                         const PanopticFusionResult& fused,
                                                         const LabelSchema& schema);

}  // namespace lps::inference
