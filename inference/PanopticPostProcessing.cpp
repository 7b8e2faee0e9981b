#include "inference/PanopticPostProcessing.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "inference/StageClock.h"

namespace lps::inference {

std::vector<PredictedInstance> collectPredictedInstances(const Scan& scan, const RangeImage& image,
                                                         const PanopticLabels& labels,
                                                         const PanopticFusionResult& fused,
                                                         const LabelSchema& schema) {
  std::vector<PredictedInstance> out;
  const int w = image.width();
  std::vector<int> index_of_id(fused.instances.size() + 1, -1);
  for (const FusedInstance& f : fused.instances) {
    PredictedInstance p;
    p.id = static_cast<uint32_t>(f.instance_id);
    p.learning_class = f.learning_class;
    p.raw_class = schema.toRaw(f.learning_class);
    p.score = f.score;
    p.box_2d = {std::numeric_limits<int>::max(), std::numeric_limits<int>::max(), -1, -1};
    p.box_min.fill(std::numeric_limits<float>::max());
    p.box_max.fill(std::numeric_limits<float>::lowest());
    if (f.instance_id >= static_cast<int>(index_of_id.size())) {
      index_of_id.resize(static_cast<std::size_t>(f.instance_id) + 1, -1);
    }
    index_of_id[f.instance_id] = static_cast<int>(out.size());
    out.push_back(p);
  }
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const uint32_t id = labels.instance(i);
    if (id == 0 || id >= index_of_id.size() || index_of_id[id] < 0) continue;
    PredictedInstance& p = out[index_of_id[id]];
    if (labels.semantic(i) != p.raw_class) continue;
    ++p.point_count;
    const LidarPoint& q = scan.points[i];
    const float xyz[3] = {q.x, q.y, q.z};
    for (int a = 0; a < 3; ++a) {
      p.box_min[a] = std::min(p.box_min[a], xyz[a]);
      p.box_max[a] = std::max(p.box_max[a], xyz[a]);
    }
    const int32_t pixel = image.pixelOfPoint(i);
    if (pixel < 0) continue;
    const int row = pixel / w, col = pixel % w;
    p.box_2d = {std::min(p.box_2d[0], row), std::min(p.box_2d[1], col), std::max(p.box_2d[2], row),
                std::max(p.box_2d[3], col)};
  }
  out.erase(std::remove_if(out.begin(), out.end(),
                           [](const PredictedInstance& p) { return p.point_count == 0; }),
            out.end());
  return out;
}

Prediction postProcessPanoptic(const PostProcessingInput& input, const Detections& detections,
                               const PanopticFusionClasses& classes, const LabelSchema& schema,
                               const ControlParameters& controls,
                               const KnnBackProjectionOptions& knn, bool keep_image_outputs) {
  const Scan& scan = *input.scan;
  const RangeImage& image = *input.image;
  const int64_t h = image.height(), w = image.width();
  Prediction result;
  auto clock = StageClock::now();

  // Boxes and the stuff area scale from the network size to the range image.
  Detections scaled = detections;
  const double sx = static_cast<double>(w) / input.input_width;
  const double sy = static_cast<double>(h) / input.input_height;
  if (sx != 1.0 || sy != 1.0) {
    scaled.boxes = detections.boxes * torch::tensor({sx, sy, sx, sy}, torch::kFloat);
  }
  ControlParameters fusion_controls = controls;
  fusion_controls.min_stuff_area = static_cast<int>(std::lround(controls.min_stuff_area * sx * sy));
  const PanopticFusionResult fused =
      fusePanoptic(input.logits, scaled, classes, fusion_controls, input.occupied);
  const torch::Tensor sem = fused.semantic.contiguous(), inst = fused.instance.contiguous();
  const int64_t* sp = sem.data_ptr<int64_t>();
  const int64_t* ip = inst.data_ptr<int64_t>();
  std::vector<uint32_t> pixel_labels(static_cast<std::size_t>(h * w));
  for (int64_t p = 0; p < h * w; ++p) {
    const uint32_t raw_class = sp[p] == 0 ? 0u : schema.toRaw(static_cast<int>(sp[p]));
    pixel_labels[p] = PanopticLabels::compose(raw_class, static_cast<uint32_t>(ip[p]));
  }
  result.timings.fusion_ms = msSince(clock);

  const KnnBackProjector projector(knn);
  BackProjectedLabels back = projector.project(image, pixel_labels);
  result.labels = PanopticLabels(std::move(back.labels));
  result.vote_share = std::move(back.vote_share);
  const torch::Tensor confidence = fused.confidence.contiguous();
  const float* cp = confidence.data_ptr<float>();
  result.confidence.assign(scan.size(), 0.f);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const int32_t pixel = image.pixelOfPoint(i);
    if (pixel >= 0) result.confidence[i] = cp[pixel];
  }
  result.instances = collectPredictedInstances(scan, image, result.labels, fused, schema);
  result.timings.backprojection_ms = msSince(clock);

  if (keep_image_outputs) {
    PredictionImage img;
    img.height = static_cast<int>(h);
    img.width = static_cast<int>(w);
    img.classes = static_cast<int>(input.logits.size(0));
    const torch::Tensor l = input.logits.contiguous();
    img.semantic_logits.assign(l.data_ptr<float>(), l.data_ptr<float>() + l.numel());
    img.confidence.assign(cp, cp + h * w);
    img.panoptic = std::move(pixel_labels);
    result.image = std::move(img);
  }
  return result;
}

}  // namespace lps::inference
