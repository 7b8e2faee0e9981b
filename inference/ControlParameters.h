#pragma once
// Every inference-time control parameter of the instance head and the panoptic fusion in one
// place (REFERENCE.md section 7): the pseudo-label generator tunes exactly these. Plain C++ at
// the top of inference/, beside EfficientLpsConfig.h, so that the facade can expose it and both
// detection/ and fusion/ read it without including each other. Defaults are the paper's fusion
// values (c_t 0.5, o_t 0.5, min_sa 128) and Mask R-CNN's test settings.

#include "model/core/ChainedSetter.h"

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

  LPS_SETTER(setConfidenceThreshold, confidence_threshold)
  LPS_SETTER(setOverlapThreshold, overlap_threshold)
  LPS_SETTER(setMinStuffArea, min_stuff_area)
  LPS_SETTER(setSoftmaxThreshold, softmax_threshold)
  LPS_SETTER(setRcnnNmsIou, rcnn_nms_iou)
  LPS_SETTER(setRcnnScoreThreshold, rcnn_score_threshold)
  LPS_SETTER(setRpnProposals, rpn_proposals)
  LPS_SETTER(setRpnNmsIou, rpn_nms_iou)
  LPS_SETTER(setMaxDetections, max_detections)
};

}  // namespace lps::inference
