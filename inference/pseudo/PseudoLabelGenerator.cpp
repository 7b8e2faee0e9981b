#include "inference/pseudo/PseudoLabelGenerator.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <tuple>

#include "inference/NetworkInput.h"
#include "inference/PanopticPostProcessing.h"
#include "inference/TorchThreads.h"
#include "inference/weights/LoadedNetwork.h"
#include "model/projection/ScanProjector.h"

namespace lps::inference {

InstanceHeadKey InstanceHeadKey::of(const ControlParameters& c) {
  InstanceHeadKey k;
  k.rpn_proposals = c.rpn_proposals;
  k.rpn_nms_iou = c.rpn_nms_iou;
  k.rcnn_nms_iou = c.rcnn_nms_iou;
  k.score_threshold = std::max(c.rcnn_score_threshold, c.confidence_threshold);
  k.max_detections = c.max_detections;
  return k;
}

bool InstanceHeadKey::operator<(const InstanceHeadKey& o) const {
  return std::tie(rpn_proposals, rpn_nms_iou, rcnn_nms_iou, score_threshold, max_detections) <
         std::tie(o.rpn_proposals, o.rpn_nms_iou, o.rcnn_nms_iou, o.score_threshold,
                  o.max_detections);
}

struct PseudoLabelGeneratorState {
  LoadedNetwork net;
  LabelSchema schema;
  PanopticFusionClasses classes;
  KnnBackProjectionOptions knn;
  int threads = 1;
};

struct CachedScanInference::Impl {
  std::shared_ptr<PseudoLabelGeneratorState> generator;
  Scan scan;
  ProjectedScan projected;
  BackboneFeatures features;
  torch::Tensor logits;    // C x h x w
  torch::Tensor occupied;  // h x w
  std::map<InstanceHeadKey, Detections> detections;
  int detection_runs = 0;
  double network_seconds = 0;
};

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

CachedScanInference::CachedScanInference(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
CachedScanInference::CachedScanInference(CachedScanInference&&) noexcept = default;
CachedScanInference& CachedScanInference::operator=(CachedScanInference&&) noexcept = default;
CachedScanInference::~CachedScanInference() = default;

const Scan& CachedScanInference::scan() const { return impl_->scan; }
const std::vector<int32_t>& CachedScanInference::pixelOfPoint() const {
  return impl_->projected.image.pixelOfPoint();
}
int CachedScanInference::imageWidth() const { return impl_->projected.image.width(); }
int CachedScanInference::detectionRuns() const { return impl_->detection_runs; }
double CachedScanInference::networkSeconds() const { return impl_->network_seconds; }

Prediction CachedScanInference::predict(const ControlParameters& controls,
                                        bool keep_image_outputs) {
  Impl& s = *impl_;
  PseudoLabelGeneratorState& g = *s.generator;
  useIntraOpThreads(g.threads);
  c10::InferenceMode inference_mode;
  const EfficientLpsConfig& cfg = g.net.config;
  const InstanceHeadKey key = InstanceHeadKey::of(controls);
  auto found = s.detections.find(key);
  if (found == s.detections.end()) {
    const auto start = std::chrono::steady_clock::now();
    Detections d = g.net.network->instance_head->detect(s.features.pyramid, cfg.input_height,
                                                        cfg.input_width, controls)[0];
    s.network_seconds += secondsSince(start);
    ++s.detection_runs;
    found = s.detections.emplace(key, std::move(d)).first;
  }
  PostProcessingInput input;
  input.scan = &s.scan;
  input.image = &s.projected.image;
  input.logits = s.logits;
  input.occupied = s.occupied;
  input.input_height = cfg.input_height;
  input.input_width = cfg.input_width;
  return postProcessPanoptic(input, found->second, g.classes, g.schema, controls, g.knn,
                             keep_image_outputs);
}

PseudoLabelGenerator::PseudoLabelGenerator(std::shared_ptr<PseudoLabelGeneratorState> state)
    : state_(std::move(state)) {}
PseudoLabelGenerator::PseudoLabelGenerator(PseudoLabelGenerator&&) noexcept = default;
PseudoLabelGenerator& PseudoLabelGenerator::operator=(PseudoLabelGenerator&&) noexcept = default;
PseudoLabelGenerator::~PseudoLabelGenerator() = default;

const EfficientLpsConfig& PseudoLabelGenerator::config() const { return state_->net.config; }

Result<PseudoLabelGenerator> PseudoLabelGenerator::load(const std::string& model_path,
                                                        const LabelSchema& schema, int threads,
                                                        const KnnBackProjectionOptions& knn) {
  auto net = loadNetwork(model_path);
  if (!net) return net.error();
  if (net->config.num_classes != schema.numLearningClasses()) {
    return badInput(model_path + ": the model has " + std::to_string(net->config.num_classes) +
                    " classes, schema " + schema.name() + " has " +
                    std::to_string(schema.numLearningClasses()));
  }
  if (net->config.thing_classes != schema.thingClasses()) {
    return badInput(model_path + ": the model's thing classes differ from schema " + schema.name() +
                    "'s");
  }
  auto impl = std::make_shared<PseudoLabelGeneratorState>();
  impl->net = std::move(*net);
  impl->schema = schema;
  impl->classes.things = impl->net.config.thing_classes;
  impl->classes.stuff = impl->net.config.stuffClasses();
  impl->knn = knn;
  impl->threads = threads;
  return PseudoLabelGenerator(std::move(impl));
}

Result<CachedScanInference> PseudoLabelGenerator::prepare(const Scan& scan) const {
  if (scan.size() == 0) return badInput("cannot label an empty scan " + scan.source_path);
  PseudoLabelGeneratorState& g = *state_;
  const EfficientLpsConfig& cfg = g.net.config;
  useIntraOpThreads(g.threads);
  c10::InferenceMode inference_mode;
  const auto start = std::chrono::steady_clock::now();
  auto s = std::make_unique<CachedScanInference::Impl>();
  s->generator = state_;
  s->scan = scan;
  ProjectionConfig projection;
  projection.setRows(cfg.projection_rows)
      .setWidth(cfg.projection_width)
      .setRings(cfg.projection_rows);
  s->projected = projectScan(s->scan, projection);
  const RangeImage& image = s->projected.image;
  const NetworkInput in = makeNetworkInput(image, g.net.metadata.mean, g.net.metadata.std,
                                           cfg.input_height, cfg.input_width);
  s->features = g.net.network->backbone(in.input, in.range);
  const torch::Tensor logits =
      g.net.network->semanticLogits(s->features, cfg.input_height, cfg.input_width);
  s->logits = resizeImage(logits, image.height(), image.width(), false)[0];
  s->occupied = in.occupied[0][0];
  s->network_seconds = secondsSince(start);
  return CachedScanInference(std::move(s));
}

}  // namespace lps::inference
