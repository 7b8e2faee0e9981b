#pragma once
// Every inference-time control parameter of the instance head and the panoptic fusion in one
// place (REFERENCE.md section 7): the pseudo-label generator tunes exactly these. Plain C++ at
// the top of inference/, beside EfficientLpsConfig.h, so that the facade can expose it and both
// detection/ and fusion/ read it without including each other. Defaults are the paper's fusion
// values (c_t 0.5, o_t 0.5, min_sa 128) and Mask R-CNN's test settings.

namespace lps::inference {

struct ControlParameters {
  double confidence_threshold = 0.5;  // c_t: detections at or below it are dropped (no mask)
  double overlap_threshold = 0.5;     // o_t: a mask overlapping claimed pixels more is skipped
  int min_stuff_area = 128;           // min_sa in pixels of the network input
  double softmax_threshold = 0.0;     // pixels whose semantic softmax max is below -> void
  double rcnn_nms_iou = 0.5;
  double rcnn_score_threshold = 0.05;
  int rpn_proposals = 1000;  // per level before and after NMS, and in total
  double rpn_nms_iou = 0.7;
  int max_detections = 100;
  double mask_threshold = 0.5;  // on sigmoid(mask logit)

  ControlParameters& setConfidenceThreshold(double v) {
    confidence_threshold = v;
    return *this;
  }
  ControlParameters& setOverlapThreshold(double v) {
    overlap_threshold = v;
    return *this;
  }
  ControlParameters& setMinStuffArea(int v) {
    min_stuff_area = v;
    return *this;
  }
  ControlParameters& setSoftmaxThreshold(double v) {
    softmax_threshold = v;
    return *this;
  }
  ControlParameters& setRcnnNmsIou(double v) {
    rcnn_nms_iou = v;
    return *this;
  }
  ControlParameters& setRcnnScoreThreshold(double v) {
    rcnn_score_threshold = v;
    return *this;
  }
  ControlParameters& setRpnProposals(int v) {
    rpn_proposals = v;
    return *this;
  }
  ControlParameters& setRpnNmsIou(double v) {
    rpn_nms_iou = v;
    return *this;
  }
  ControlParameters& setMaxDetections(int v) {
    max_detections = v;
    return *this;
  }
};

}  // namespace lps::inference
