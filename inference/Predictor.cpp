#include "inference/Predictor.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <mutex>

#include "inference/NetworkInput.h"
#include "inference/PanopticPostProcessing.h"
#include "inference/StageClock.h"
#include "inference/TorchThreads.h"
#include "inference/fusion/PanopticFusion.h"
#include "inference/weights/LoadedNetwork.h"
#include "model/projection/ScanProjector.h"

namespace lps::inference {

struct Predictor::Impl {
  LoadedNetwork net;
  LabelSchema schema;
  PredictorOptions options;
  PanopticFusionClasses classes;
  std::mutex mutex;
};

Predictor::Predictor(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Predictor::Predictor(Predictor&&) noexcept = default;
Predictor& Predictor::operator=(Predictor&&) noexcept = default;
Predictor::~Predictor() = default;

Result<Predictor> Predictor::load(const std::string& weights_path, const LabelSchema& schema,
                                  const PredictorOptions& options) {
  auto net = loadNetwork(weights_path);
  if (!net) return net.error();
  if (net->config.num_classes != schema.numLearningClasses()) {
    return badInput(weights_path + ": the model has " + std::to_string(net->config.num_classes) +
                    " classes, schema " + schema.name() + " has " +
                    std::to_string(schema.numLearningClasses()));
  }
  // Same counts are not enough: a model trained on another schema with as many classes would
  // predict every class under another name.
  if (!net->metadata.schema_name.empty() && net->metadata.schema_name != schema.name()) {
    return badInput(weights_path + ": the model was made for schema '" + net->metadata.schema_name +
                    "', the schema in use is '" + schema.name() + "'");
  }
  for (int c = 0; c < schema.numLearningClasses(); ++c) {
    if (net->metadata.class_names[c] != schema.learningName(c)) {
      return badInput(weights_path + ": the model's class " + std::to_string(c) + " is '" +
                      net->metadata.class_names[c] + "', schema " + schema.name() + " has '" +
                      schema.learningName(c) + "'");
    }
  }
  if (net->config.thing_classes != schema.thingClasses()) {
    return badInput(weights_path + ": the model's thing classes differ from schema " +
                    schema.name() + "'s");
  }
  auto impl = std::make_unique<Impl>();
  impl->net = std::move(*net);
  impl->schema = schema;
  impl->options = options;
  impl->classes.things = impl->net.config.thing_classes;
  impl->classes.stuff = impl->net.config.stuffClasses();
  useIntraOpThreads(options.threads);
  return Predictor(std::move(impl));
}

const EfficientLpsConfig& Predictor::config() const { return impl_->net.config; }
const WeightsMetadata& Predictor::metadata() const { return impl_->net.metadata; }
PredictorOptions Predictor::options() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->options;
}
void Predictor::setOptions(const PredictorOptions& options) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->options = options;
  useIntraOpThreads(options.threads);
}

Result<Prediction> Predictor::predict(const Scan& scan) const {
  if (scan.size() == 0) return badInput("cannot predict an empty scan " + scan.source_path);
  const EfficientLpsConfig& cfg = impl_->net.config;
  const PredictorOptions opt = options();  // a copy: setOptions may run meanwhile
  c10::InferenceMode inference_mode;
  Prediction result;
  auto clock = StageClock::now();

  // Projection and the normalised network input.
  ProjectionConfig projection;
  projection.setRows(cfg.projection_rows)
      .setWidth(cfg.projection_width)
      .setRings(cfg.projection_rows);
  const ProjectedScan projected = projectScan(scan, projection);
  const RangeImage& image = projected.image;
  const int64_t h = image.height(), w = image.width();
  const WeightsMetadata& meta = impl_->net.metadata;
  const int64_t ih = cfg.input_height, iw = cfg.input_width;
  const NetworkInput input = makeNetworkInput(image, meta.mean, meta.std, ih, iw);
  result.timings.projection_ms = msSince(clock);

  // Network at its input size.
  NetworkOutput out = impl_->net.network->forward(input.input, input.range, opt.controls);
  result.timings.network_ms = msSince(clock);

  // Fusion, pixel labels, kNN back-projection and instances: shared with the pseudo-labeller.
  PostProcessingInput post;
  post.scan = &scan;
  post.image = &image;
  post.logits = resizeImage(out.semantic_logits, h, w, false)[0];
  post.occupied = input.occupied[0][0];
  post.input_height = ih;
  post.input_width = iw;
  Prediction processed = postProcessPanoptic(post, out.detections[0], impl_->classes, impl_->schema,
                                             opt.controls, opt.knn, opt.keep_image_outputs);
  processed.timings.projection_ms = result.timings.projection_ms;
  processed.timings.network_ms = result.timings.network_ms;
  result = std::move(processed);
  return result;
}

}  // namespace lps::inference
