#include "model/augmentation/ScanAugmentation.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace lps {

ScanAugmentationOptions ScanAugmentationOptions::none() {
  return ScanAugmentationOptions()
      .maxRotationDegrees(0)
      .flipYProbability(0)
      .scaleRange(1, 1)
      .jitter(0, 0)
      .dropoutMaxFraction(0);
}

AugmentedScan augmentScan(const Scan& scan, const PanopticLabels& labels,
                          const ScanAugmentationOptions& o, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double angle = (2 * unit(rng) - 1) * o.max_rotation_degrees * M_PI / 180.0;
  const bool flip = unit(rng) < o.flip_y_probability;
  const double scale = o.min_scale + (o.max_scale - o.min_scale) * unit(rng);
  const double drop = o.dropout_max_fraction * unit(rng);
  std::normal_distribution<double> noise(0.0, o.jitter_sigma > 0 ? o.jitter_sigma : 1.0);
  const double c = std::cos(angle), s = std::sin(angle);
  auto jitter = [&] {
    if (o.jitter_sigma <= 0) return 0.0;
    return std::clamp(noise(rng), -o.jitter_clip, o.jitter_clip);
  };
  AugmentedScan out;
  out.scan.source_path = scan.source_path;
  out.scan.sensor = scan.sensor;
  out.scan.points.reserve(scan.size());
  const bool with_labels = labels.size() == scan.size();
  const bool with_rings = scan.hasRings();
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (drop > 0 && unit(rng) < drop) continue;
    const LidarPoint& p = scan.points[i];
    const double y = flip ? -p.y : p.y;
    LidarPoint q = p;
    q.x = static_cast<float>(scale * (c * p.x - s * y) + jitter());
    q.y = static_cast<float>(scale * (s * p.x + c * y) + jitter());
    q.z = static_cast<float>(scale * p.z + jitter());
    out.scan.points.push_back(q);
    if (with_rings) out.scan.rings.push_back(scan.rings[i]);
    if (with_labels) out.labels.values().push_back(labels.raw(i));
    out.source_index.push_back(static_cast<uint32_t>(i));
  }
  return out;
}

PixelAssignment assignAugmentedPixels(const PixelAssignment& original,
                                      const AugmentedScan& augmented) {
  PixelAssignment a;
  a.height = original.height;
  a.width = original.width;
  a.rows_found = original.rows_found;
  a.warnings = original.warnings;
  const std::size_t n = augmented.scan.size();
  a.row.assign(n, -1);
  a.column.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const int row = original.row[augmented.source_index[i]];
    const LidarPoint& p = augmented.scan.points[i];
    if (row < 0 || !p.isFinite()) continue;
    a.row[i] = row;
    a.column[i] =
        columnOfYaw(std::atan2(static_cast<double>(p.y), static_cast<double>(p.x)), a.width);
  }
  return a;
}

}  // namespace lps
