#include "model/metrics/BorderIoU.h"

#include <algorithm>
#include <utility>

namespace lps {
namespace {

constexpr uint64_t kEmptyPixel = ~0ull;
constexpr uint64_t kNoInstance = 0xFFFFFFFFull;  // instance ids have 16 bits, so never equal

bool isThingSegment(uint64_t key) {
  return key != kEmptyPixel && (key & kNoInstance) != kNoInstance;
}

// Max over a window of +-radius along rows (columns wrap) and then along columns (no wrap):
// together a square dilation.
std::vector<uint8_t> dilateSquare(const std::vector<uint8_t>& mask, int height, int width,
                                  int radius) {
  if (radius <= 0) return mask;
  std::vector<uint8_t> horizontal(mask.size(), 0);
  for (int r = 0; r < height; ++r) {
    const uint8_t* in = mask.data() + static_cast<std::size_t>(r) * width;
    uint8_t* out = horizontal.data() + static_cast<std::size_t>(r) * width;
    for (int c = 0; c < width; ++c) {
      if (!in[c]) continue;
      for (int d = -radius; d <= radius; ++d) out[((c + d) % width + width) % width] = 1;
    }
  }
  std::vector<uint8_t> out(mask.size(), 0);
  for (int r = 0; r < height; ++r) {
    const int r0 = std::max(0, r - radius), r1 = std::min(height - 1, r + radius);
    for (int c = 0; c < width; ++c) {
      if (!horizontal[static_cast<std::size_t>(r) * width + c]) continue;
      for (int rr = r0; rr <= r1; ++rr) out[static_cast<std::size_t>(rr) * width + c] = 1;
    }
  }
  return out;
}

// Marks thing pixels whose 4-neighbourhood shows anything else.
void markBorders(const std::vector<uint64_t>& segments, int height, int width,
                 std::vector<uint8_t>& mask) {
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      const std::size_t p = static_cast<std::size_t>(r) * width + c;
      const uint64_t s = segments[p];
      if (!isThingSegment(s)) continue;
      const std::size_t left = static_cast<std::size_t>(r) * width + (c + width - 1) % width;
      const std::size_t right = static_cast<std::size_t>(r) * width + (c + 1) % width;
      const bool border = r == 0 || r == height - 1 || segments[p - width] != s ||
                          segments[p + width] != s || segments[left] != s || segments[right] != s;
      if (border) mask[p] = 1;
    }
  }
}

}  // namespace

BorderIoUEvaluator::BorderIoUEvaluator(LabelSchema schema, BorderIoUOptions options)
    : schema_(std::move(schema)),
      options_(options),
      intersection_(schema_.numLearningClasses(), 0),
      union_(schema_.numLearningClasses(), 0) {}

int BorderIoUEvaluator::learningClass(uint32_t label) const {
  const int c = schema_.toLearning(PanopticLabels::semanticOf(label));
  return c < 0 ? 0 : c;
}

std::vector<uint64_t> BorderIoUEvaluator::pixelSegments(const RangeImage& image,
                                                        const PanopticLabels& labels) const {
  std::vector<uint64_t> out(image.pixelCount(), kEmptyPixel);
  for (int p = 0; p < image.pixelCount(); ++p) {
    const int32_t i = image.closestPoint(p);
    if (i < 0) continue;
    const uint32_t label = labels.raw(static_cast<std::size_t>(i));
    const int c = learningClass(label);
    const bool thing = schema_.isThing(c) && !schema_.isIgnored(c);
    out[p] = (static_cast<uint64_t>(c) << 32) |
             (thing ? PanopticLabels::instanceOf(label) : kNoInstance);
  }
  return out;
}

std::vector<uint8_t> BorderIoUEvaluator::borderBand(const RangeImage& image,
                                                    const PanopticLabels& gt,
                                                    const PanopticLabels& pred) const {
  std::vector<uint8_t> borders(image.pixelCount(), 0);
  markBorders(pixelSegments(image, gt), image.height(), image.width(), borders);
  markBorders(pixelSegments(image, pred), image.height(), image.width(), borders);
  return dilateSquare(borders, image.height(), image.width(), options_.border_width);
}

Status BorderIoUEvaluator::addScan(const RangeImage& image, const PanopticLabels& gt,
                                   const PanopticLabels& pred) {
  if (gt.size() != image.pointCount() || pred.size() != image.pointCount()) {
    return badInput("border IoU: the range image has " + std::to_string(image.pointCount()) +
                    " points but the ground truth has " + std::to_string(gt.size()) +
                    " labels and the prediction " + std::to_string(pred.size()));
  }
  const std::vector<uint8_t> band = borderBand(image, gt, pred);
  for (int p = 0; p < image.pixelCount(); ++p) {
    if (!band[p]) continue;
    const int32_t i = image.closestPoint(p);
    if (i < 0) continue;
    const int gc = learningClass(gt.raw(static_cast<std::size_t>(i)));
    if (schema_.isIgnored(gc)) continue;
    const int pc = learningClass(pred.raw(static_cast<std::size_t>(i)));
    ++band_pixels_;
    const bool gt_thing = schema_.isThing(gc);
    const bool pred_thing = schema_.isThing(pc) && !schema_.isIgnored(pc);
    if (gc == pc) {
      if (gt_thing) {
        ++intersection_[gc];
        ++union_[gc];
      }
      continue;
    }
    if (gt_thing) ++union_[gc];
    if (pred_thing) ++union_[pc];
  }
  return Status::ok();
}

void BorderIoUEvaluator::merge(const BorderIoUEvaluator& other) {
  for (std::size_t c = 0; c < intersection_.size() && c < other.intersection_.size(); ++c) {
    intersection_[c] += other.intersection_[c];
    union_[c] += other.union_[c];
  }
  band_pixels_ += other.band_pixels_;
}

BorderIoUScores BorderIoUEvaluator::results() const {
  BorderIoUScores out;
  out.band_pixels = band_pixels_;
  double sum = 0.0;
  int occurring = 0;
  for (int c : schema_.thingClasses()) {
    BorderClassIoU s;
    s.learning_id = c;
    s.name = schema_.learningName(c);
    s.intersection = intersection_[c];
    s.union_pixels = union_[c];
    if (s.union_pixels > 0) {
      s.iou = static_cast<double>(s.intersection) / static_cast<double>(s.union_pixels);
      sum += s.iou;
      ++occurring;
    }
    out.classes.push_back(s);
  }
  out.mean_iou = occurring > 0 ? sum / occurring : 0.0;
  return out;
}

}  // namespace lps
