#pragma once
// Training-time augmentation in 3D, before projection (EfficientLPS trains this way): rotation
// about z, mirror of y, global scale, per-point jitter and point dropout. Labels travel with
// their points. Deterministic for a given seed.

#include <cstdint>
#include <vector>

#include "model/core/ChainedSetter.h"
#include "model/core/PanopticLabels.h"
#include "model/core/Scan.h"
#include "model/projection/PixelAssignment.h"

namespace lps {

struct ScanAugmentationOptions {
  double max_rotation_degrees = 180.0;  // uniform in [-max, max] about z
  double flip_y_probability = 0.5;
  double min_scale = 0.95, max_scale = 1.05;
  double jitter_sigma = 0.01;         // metres, Gaussian per coordinate
  double jitter_clip = 0.05;          // metres
  double dropout_max_fraction = 0.1;  // drop a uniform [0, max] share of the points
  LPS_SETTER(maxRotationDegrees, max_rotation_degrees)
  LPS_SETTER(flipYProbability, flip_y_probability)
  ScanAugmentationOptions& scaleRange(double lo, double hi) {
    min_scale = lo;
    max_scale = hi;
    return *this;
  }
  ScanAugmentationOptions& jitter(double sigma, double clip) {
    jitter_sigma = sigma;
    jitter_clip = clip;
    return *this;
  }
  LPS_SETTER(dropoutMaxFraction, dropout_max_fraction)
  static ScanAugmentationOptions none();
};

struct AugmentedScan {
  Scan scan;
  PanopticLabels labels;               // same order as scan.points (empty if the input had none)
  std::vector<uint32_t> source_index;  // original index of every kept point
};

AugmentedScan augmentScan(const Scan& scan, const PanopticLabels& labels,
                          const ScanAugmentationOptions& options, uint64_t seed);

// Rotation and mirroring move the yaw seam that scan unfolding relies on, so an augmented scan
// keeps the rows its original unfolded to; columns come from the augmented yaw (a rotation is
// a circular shift of the range image, a mirror flips it).
PixelAssignment assignAugmentedPixels(const PixelAssignment& original,
                                      const AugmentedScan& augmented);

}  // namespace lps
