#include "model/colouring/PointColouring.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace lps {

Rgb instanceColour(uint32_t semantic, uint32_t instance) {
  if (instance == 0) return Rgb{128, 128, 128};
  // Golden-ratio hue steps give neighbouring ids well separated hues.
  uint32_t key = instance * 2654435761u ^ (semantic * 40503u);
  const double hue = std::fmod(key * 0.618033988749895, 1.0) * 6.0;
  const double s = 0.65 + 0.35 * ((key >> 8) % 2), v = 0.85 + 0.15 * ((key >> 9) % 2);
  const int sector = static_cast<int>(hue) % 6;
  const double f = hue - std::floor(hue);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (sector) {
    case 1:
      r = q;
      g = v;
      b = p;
      break;
    case 2:
      r = p;
      g = v;
      b = t;
      break;
    case 3:
      r = p;
      g = q;
      b = v;
      break;
    case 4:
      r = t;
      g = p;
      b = v;
      break;
    case 5:
      r = v;
      g = p;
      b = q;
      break;
    default:
      break;
  }
  return Rgb{static_cast<uint8_t>(r * 255), static_cast<uint8_t>(g * 255),
             static_cast<uint8_t>(b * 255)};
}

Rgb rampColour(float t) {
  // Control points of a viridis-like ramp.
  static const std::array<std::array<float, 3>, 5> stops = {
      {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
  if (!std::isfinite(t)) t = 0.f;
  t = std::clamp(t, 0.f, 1.f) * (stops.size() - 1);
  const int i = std::min(static_cast<int>(t), static_cast<int>(stops.size()) - 2);
  const float f = t - static_cast<float>(i);
  Rgb c;
  c.r = static_cast<uint8_t>(stops[i][0] + f * (stops[i + 1][0] - stops[i][0]));
  c.g = static_cast<uint8_t>(stops[i][1] + f * (stops[i + 1][1] - stops[i][1]));
  c.b = static_cast<uint8_t>(stops[i][2] + f * (stops[i + 1][2] - stops[i][2]));
  return c;
}

std::vector<Rgb> semanticColours(const PanopticLabels& labels, const LabelSchema& schema) {
  std::vector<Rgb> out(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) out[i] = schema.rawColour(labels.semantic(i));
  return out;
}

std::vector<Rgb> instanceColours(const PanopticLabels& labels) {
  std::vector<Rgb> out(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    out[i] = instanceColour(labels.semantic(i), labels.instance(i));
  }
  return out;
}

std::vector<Rgb> scalarColours(const std::vector<float>& values, float lo, float hi) {
  std::vector<Rgb> out(values.size());
  const float span = hi > lo ? hi - lo : 1.f;
  for (std::size_t i = 0; i < values.size(); ++i) out[i] = rampColour((values[i] - lo) / span);
  return out;
}

std::vector<float> pointRanges(const Scan& scan) {
  std::vector<float> out(scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i) out[i] = scan.points[i].range();
  return out;
}

std::vector<float> pointIntensities(const Scan& scan) {
  std::vector<float> out(scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i) out[i] = scan.points[i].intensity;
  return out;
}

std::vector<Rgb> rangeImageColours(const RangeImage& image, const std::vector<Rgb>& point_colours,
                                   Rgb empty) {
  std::vector<Rgb> out(image.pixelCount(), empty);
  for (int p = 0; p < image.pixelCount(); ++p) {
    const int32_t i = image.closestPoint(p);
    if (i >= 0) out[p] = point_colours[i];
  }
  return out;
}

}  // namespace lps
