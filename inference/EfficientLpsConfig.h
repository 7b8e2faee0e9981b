#pragma once
// Architecture of one EfficientLPS network: every width, switch and size a trainer and a
// predictor must agree on. Plain C++ (no torch) so the facade, the CLI and the weights file can
// carry it. Defaults are the paper's values (REFERENCE.md section 4); presets b5 and lite.

#include <string>
#include <vector>

#include "model/core/ChainedSetter.h"
#include "model/core/Result.h"

namespace lps::inference {

// How the range encoder features enter the feature pyramid (paper's RFPN ablation).
enum class RangeFusionMode { kNone, kAdditive, kConcatenative, kFusion };

std::string toString(RangeFusionMode mode);
bool parseRangeFusionMode(const std::string& name, RangeFusionMode& mode);

struct EfficientLpsConfig {
  std::string preset = "b5";
  // Projection and network input. The scan is unfolded to projection_rows x projection_width
  // and bilinearly resized to input_height x input_width when they differ (paper: 64 x 2048
  // resized to 256 x 4096).
  int projection_rows = 64;
  int projection_width = 2048;
  int input_height = 256;
  int input_width = 4096;

  // Classes in learning ids; channel 0 is the ignored class.
  int num_classes = 20;
  std::vector<int> thing_classes = {1, 2, 3, 4, 5, 6, 7, 8};

  // Proximity convolution module (off = plain 3x3 conv, the ablation's M1).
  bool use_proximity_conv = true;
  int pcm_search_grid = 5;
  int pcm_kernel = 3;
  int pcm_channels = 32;

  // Main encoder (EfficientNet without SE) and Range Encoder Network.
  double encoder_width = 1.6;
  double encoder_depth = 2.2;
  bool use_range_encoder = true;  // off = range channel downsampled to each scale
  double ren_width = 0.1;
  double ren_depth = 0.1;

  int fpn_channels = 256;
  RangeFusionMode range_fusion = RangeFusionMode::kFusion;

  // Semantic head.
  bool range_guided_heads = true;  // off = plain DPC / LSFE
  int dpc_channels = 256;
  int dpc_range_channels = 128;
  int lsfe_channels = 256;
  int lsfe_out_channels = 128;
  double rlsfe_max_dilation = 3.0;
  double rdpc_max_dilation = 24.0;

  // Instance head (Mask R-CNN). Anchor sizes are anchor_scale * stride.
  double anchor_scale = 8.0;
  std::vector<double> anchor_ratios = {0.5, 1.0, 2.0};
  std::vector<int> anchor_strides = {4, 8, 16, 32};
  int box_head_channels = 1024;
  int mask_head_channels = 256;
  int mask_head_convs = 4;
  int box_roi_size = 7;
  int mask_roi_size = 14;
  int roi_sampling_ratio = 2;
  double roi_canonical_size = 56.0;  // FPN level = floor(log2(sqrt(wh) / 56)), clamped

  LPS_SETTER(setPreset, preset)
  EfficientLpsConfig& setInputSize(int h, int w) {
    input_height = h;
    input_width = w;
    return *this;
  }
  EfficientLpsConfig& setProjection(int rows, int width) {
    projection_rows = rows;
    projection_width = width;
    return *this;
  }
  LPS_SETTER(setNumClasses, num_classes)
  LPS_SETTER(setThingClasses, thing_classes)
  LPS_SETTER(useProximityConv, use_proximity_conv)
  EfficientLpsConfig& setPcmGrid(int search, int kernel) {
    pcm_search_grid = search;
    pcm_kernel = kernel;
    return *this;
  }
  LPS_SETTER(useRangeEncoder, use_range_encoder)
  LPS_SETTER(setRangeFusion, range_fusion)
  LPS_SETTER(useRangeGuidedHeads, range_guided_heads)

  int numThingClasses() const { return static_cast<int>(thing_classes.size()); }
  // Learning ids that are neither things nor the ignored class 0.
  std::vector<int> stuffClasses() const;

  // The paper's model: EfficientNet-B5 scaling, 256 FPN channels, 4096 x 256 input.
  static EfficientLpsConfig b5();
  // The embedded CPU model: every module present, small widths, 64 x 1024 input.
  static EfficientLpsConfig lite();
  static Result<EfficientLpsConfig> fromPreset(const std::string& name);

  std::string toJson() const;
  static Result<EfficientLpsConfig> fromJson(const std::string& json);
  // Empty when consistent, else what is wrong.
  std::string validate() const;
};

}  // namespace lps::inference
