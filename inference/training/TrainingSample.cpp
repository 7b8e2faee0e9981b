#include "inference/training/TrainingSample.h"

#include <torch/torch.h>

#include <algorithm>

#include "inference/NetworkInput.h"
#include "model/projection/ScanProjector.h"

namespace lps::inference {

TrainingSample makeTrainingSample(const Scan& scan, const PanopticLabels& labels,
                                  const LabelSchema& schema, const SampleRecipe& recipe,
                                  uint64_t seed, bool drop_remission) {
  if (drop_remission) {
    return makeTrainingSample(withoutRemission(scan), labels, schema, recipe, seed, false);
  }
  const EfficientLpsConfig& cfg = recipe.config;
  ProjectionConfig projection;
  projection.setRows(cfg.projection_rows)
      .setWidth(cfg.projection_width)
      .setRings(cfg.projection_rows);
  const PixelAssignment original = assignPixels(scan, projection);
  const auto options = recipe.augment ? recipe.augmentation : ScanAugmentationOptions::none();
  const AugmentedScan augmented = augmentScan(scan, labels, options, seed);
  const RangeImage image =
      RangeImage::build(augmented.scan, assignAugmentedPixels(original, augmented));
  const NetworkInput net =
      makeNetworkInput(image, recipe.mean, recipe.stdev, cfg.input_height, cfg.input_width);
  const auto pixel_labels = image.pixelLabels(augmented.labels.values(), 0);
  std::vector<int64_t> semantic(pixel_labels.size()), instance(pixel_labels.size());
  for (std::size_t p = 0; p < pixel_labels.size(); ++p) {
    const int learning = schema.toLearning(PanopticLabels::semanticOf(pixel_labels[p]));
    semantic[p] = learning < 0 || schema.isIgnored(learning) ? 0 : learning;
    instance[p] = schema.isThing(learning) ? PanopticLabels::instanceOf(pixel_labels[p]) : 0;
  }
  TrainingSample s;
  s.input = net.input[0];
  s.range = net.range[0];
  s.semantic =
      labelImage(semantic, image.height(), image.width(), cfg.input_height, cfg.input_width);
  s.instance =
      labelImage(instance, image.height(), image.width(), cfg.input_height, cfg.input_width);
  s.occupied = s.range[0] > 0;
  return s;
}

Scan withoutRemission(const Scan& scan) {
  Scan out = scan;
  for (LidarPoint& p : out.points) p.intensity = 0.f;
  return out;
}

bool hasRemission(const Scan& scan) {
  return std::any_of(scan.points.begin(), scan.points.end(),
                     [](const LidarPoint& p) { return p.intensity != 0.f; });
}

}  // namespace lps::inference
