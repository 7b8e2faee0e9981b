#pragma once
// The facade through which the app and the widgets run EfficientLPS (no torch include): load a
// weights file, then predict(scan) -> per-point panoptic labels in the schema's raw ids, per-point
// confidence, and the instance list. One Predictor may be shared by threads: predict() calls
// run concurrently (the network is only read), which is how batch prediction keeps two scans in
// flight. Run it off the UI thread.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "inference/ControlParameters.h"
#include "inference/EfficientLpsConfig.h"
#include "inference/weights/WeightsMetadata.h"
#include "model/backprojection/KnnBackProjector.h"
#include "model/core/ChainedSetter.h"
#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"
#include "model/core/Scan.h"
#include "model/schema/LabelSchema.h"

namespace lps::inference {

struct PredictorOptions {
  int threads = 1;  // LibTorch intra-op threads, a process-wide setting applied by load/setOptions
  bool keep_image_outputs = false;  // fill Prediction::image for the GUI
  ControlParameters controls;
  KnnBackProjectionOptions knn;
  LPS_SETTER(setThreads, threads)
  LPS_SETTER(keepImageOutputs, keep_image_outputs)
  LPS_SETTER(setControls, controls)
  LPS_SETTER(setKnn, knn)
};

struct PredictedInstance {
  uint32_t id = 0;  // instance id in the labels (high 16 bits)
  int learning_class = 0;
  uint32_t raw_class = 0;
  float score = 0.f;
  std::size_t point_count = 0;
  std::array<int, 4> box_2d{};     // row_min, col_min, row_max, col_max in range-image pixels
  std::array<float, 3> box_min{};  // axis-aligned 3D box of its points, metres
  std::array<float, 3> box_max{};
};

struct StageTimings {
  double projection_ms = 0, network_ms = 0, fusion_ms = 0, backprojection_ms = 0;
  double total() const { return projection_ms + network_ms + fusion_ms + backprojection_ms; }
};

// Range-image outputs at the projection size (rows x width).
struct PredictionImage {
  int height = 0, width = 0, classes = 0;
  std::vector<float> semantic_logits;  // classes x height x width
  std::vector<float> confidence;       // softmax max per pixel
  std::vector<uint32_t> panoptic;      // raw semantic | instance << 16 per pixel
};

struct Prediction {
  PanopticLabels labels;          // one per point, raw ids
  std::vector<float> confidence;  // semantic softmax max at the point's pixel
  std::vector<float> vote_share;  // share of the kNN votes the label won
  std::vector<PredictedInstance> instances;
  StageTimings timings;
  std::optional<PredictionImage> image;
};

class Predictor {
 public:
  static Result<Predictor> load(const std::string& weights_path, const LabelSchema& schema,
                                const PredictorOptions& options = {});
  Predictor(Predictor&&) noexcept;
  Predictor& operator=(Predictor&&) noexcept;
  ~Predictor();

  Result<Prediction> predict(const Scan& scan) const;

  const EfficientLpsConfig& config() const;
  const WeightsMetadata& metadata() const;
  PredictorOptions options() const;
  void setOptions(const PredictorOptions& options);

 private:
  struct Impl;
  explicit Predictor(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace lps::inference
