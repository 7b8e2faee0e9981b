#pragma once
// IoU near instance borders (the paper's periphery-loss table): semantic IoU per thing class,
// counted only on range-image pixels within `border_width` pixels of a GT or predicted instance
// border. Definitions used here:
// - a pixel shows the label of its closest point (RangeImage::pixelLabels); pixels without a
//   point are empty and never counted;
// - a pixel is on an instance border when it shows a thing instance (thing class + instance id)
//   and one of its 4 neighbours shows anything else: another instance, a stuff or ignored class,
//   or no point (also above the top and below the bottom row). Columns wrap around, because the
//   image covers 360 degrees;
// - the band is every pixel within Chebyshev distance `border_width` (a (2w+1) x (2w+1) square)
//   of a border pixel of the GT or of the prediction;
// - as for mIoU, band pixels whose GT class is ignored are left out, and raw ids unknown to the
//   schema count as class 0.

#include <cstdint>
#include <string>
#include <vector>

#include "model/core/ChainedSetter.h"
#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"
#include "model/projection/RangeImage.h"
#include "model/schema/LabelSchema.h"

namespace lps {

struct BorderIoUOptions {
  int border_width = 2;  // pixels, the paper's value
  LPS_SETTER(borderWidth, border_width)
};

struct BorderClassIoU {
  int learning_id = 0;
  std::string name;
  int64_t intersection = 0;
  int64_t union_pixels = 0;
  double iou = 0.0;  // 0 when the class never occurs in the band
};

struct BorderIoUScores {
  std::vector<BorderClassIoU> classes;  // thing classes, ascending learning id
  double mean_iou = 0.0;                // over thing classes that occur in the band (union > 0)
  int64_t band_pixels = 0;
};

class BorderIoUEvaluator {
 public:
  explicit BorderIoUEvaluator(LabelSchema schema, BorderIoUOptions options = {});

  // `gt` and `pred` are per point, in the order of the scan the image was built from.
  Status addScan(const RangeImage& image, const PanopticLabels& gt, const PanopticLabels& pred);
  void merge(const BorderIoUEvaluator& other);

  // 1 for pixels in the border band, row-major H x W.
  std::vector<uint8_t> borderBand(const RangeImage& image, const PanopticLabels& gt,
                                  const PanopticLabels& pred) const;
  BorderIoUScores results() const;

 private:
  // Per pixel: thing segment key, or a key that is only equal for the same non-thing class.
  std::vector<uint64_t> pixelSegments(const RangeImage& image, const PanopticLabels& labels) const;
  int learningClass(uint32_t label) const;

  LabelSchema schema_;
  BorderIoUOptions options_;
  std::vector<int64_t> intersection_;  // per learning id
  std::vector<int64_t> union_;
  int64_t band_pixels_ = 0;
};

}  // namespace lps
