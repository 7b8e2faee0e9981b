#pragma once
// A network small enough for CI: every EfficientLPS module present, narrow, 32 x 256 input from a
// 64 x 512 projection (so the resize between network and range image is exercised too).

#include "inference/EfficientLpsConfig.h"

namespace lps::test {

inline inference::EfficientLpsConfig tinyArchitecture() {
  inference::EfficientLpsConfig c = inference::EfficientLpsConfig::lite();
  c.setProjection(64, 512).setInputSize(32, 256);
  c.pcm_channels = 8;
  c.encoder_width = 0.25;
  c.encoder_depth = 0.25;
  c.fpn_channels = 32;
  c.dpc_channels = 32;
  c.dpc_range_channels = 16;
  c.lsfe_channels = 32;
  c.lsfe_out_channels = 16;
  c.box_head_channels = 64;
  c.mask_head_channels = 16;
  c.mask_head_convs = 1;
  return c;
}

}  // namespace lps::test
