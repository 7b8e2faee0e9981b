#pragma once
// The pseudo-label generator (PLG): a trained model whose control parameters are tuned. Running
// the network once per scan and re-running only what a parameter touches is what makes the grid
// search affordable: `prepare` projects the scan and runs backbone + semantic head once; each
// `predict` re-runs the instance head only for a new set of instance-head parameters (cached by
// that set) and otherwise only fusion, the softmax threshold and kNN back-projection.
// Torch-free facade; results equal Predictor::predict with the same controls.

#include <memory>
#include <string>
#include <vector>

#include "inference/ControlParameters.h"
#include "inference/EfficientLpsConfig.h"
#include "inference/Predictor.h"
#include "model/core/Result.h"
#include "model/core/Scan.h"
#include "model/schema/LabelSchema.h"

namespace lps::inference {

struct PseudoLabelGeneratorState;  // network, schema and options shared by cached scans

// The parameters a cached detection set depends on. The instance head skips detections the
// fusion would drop, so its score threshold is max(rcnn_score_threshold, confidence_threshold).
struct InstanceHeadKey {
  int rpn_proposals = 0;
  double rpn_nms_iou = 0, rcnn_nms_iou = 0, score_threshold = 0;
  int max_detections = 0;
  static InstanceHeadKey of(const ControlParameters& c);
  bool operator<(const InstanceHeadKey& o) const;
};

// One scan's network outputs, kept for many control settings. Not thread-safe.
class CachedScanInference {
 public:
  CachedScanInference(CachedScanInference&&) noexcept;
  CachedScanInference& operator=(CachedScanInference&&) noexcept;
  ~CachedScanInference();

  Prediction predict(const ControlParameters& controls, bool keep_image_outputs = false);
  const Scan& scan() const;
  // Pixel of every point in the projection (-1 when not projected) and the image width.
  const std::vector<int32_t>& pixelOfPoint() const;
  int imageWidth() const;
  int detectionRuns() const;      // instance-head passes so far
  double networkSeconds() const;  // backbone + semantic head + every detection pass

 private:
  friend class PseudoLabelGenerator;
  struct Impl;
  explicit CachedScanInference(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

class PseudoLabelGenerator {
 public:
  static Result<PseudoLabelGenerator> load(const std::string& model_path, const LabelSchema& schema,
                                           int threads = 1,
                                           const KnnBackProjectionOptions& knn = {});
  PseudoLabelGenerator(PseudoLabelGenerator&&) noexcept;
  PseudoLabelGenerator& operator=(PseudoLabelGenerator&&) noexcept;
  ~PseudoLabelGenerator();

  // Projection, backbone and semantic logits of `scan` (it is copied into the cache).
  Result<CachedScanInference> prepare(const Scan& scan) const;
  const EfficientLpsConfig& config() const;

 private:
  explicit PseudoLabelGenerator(std::shared_ptr<PseudoLabelGeneratorState> state);
  std::shared_ptr<PseudoLabelGeneratorState> state_;
};

}  // namespace lps::inference
