#include "model/viewing/ColourMode.h"

#include "model/colouring/PointColouring.h"

namespace lps {

const std::vector<ColourMode>& allColourModes() {
  static const std::vector<ColourMode> modes = {ColourMode::kSemantic,   ColourMode::kInstance,
                                                ColourMode::kRange,      ColourMode::kIntensity,
                                                ColourMode::kConfidence, ColourMode::kError};
  return modes;
}

std::string colourModeName(ColourMode mode) {
  switch (mode) {
    case ColourMode::kSemantic:
      return "semantic";
    case ColourMode::kInstance:
      return "instance";
    case ColourMode::kRange:
      return "range";
    case ColourMode::kIntensity:
      return "intensity";
    case ColourMode::kConfidence:
      return "confidence";
    case ColourMode::kError:
      return "error";
  }
  return "semantic";
}

bool parseColourMode(const std::string& name, ColourMode& mode) {
  for (ColourMode m : allColourModes()) {
    if (colourModeName(m) == name) {
      mode = m;
      return true;
    }
  }
  return false;
}

bool colourModeAvailable(ColourMode mode, const ViewedScan& scan) {
  switch (mode) {
    case ColourMode::kSemantic:
    case ColourMode::kInstance:
      return scan.displayedLabels() != nullptr;
    case ColourMode::kRange:
    case ColourMode::kIntensity:
      return true;
    case ColourMode::kConfidence:
      return scan.hasConfidence();
    case ColourMode::kError:
      return scan.hasLabels() && scan.hasPrediction();
  }
  return false;
}

ColourMode preferredColourMode(const ViewedScan& scan) {
  return colourModeAvailable(ColourMode::kSemantic, scan) ? ColourMode::kSemantic
                                                          : ColourMode::kRange;
}

namespace {

// Wrong where the learning classes differ; points the ground truth ignores count as correct
// because the evaluation drops them.
std::vector<Rgb> errorColours(const ViewedScan& scan, const LabelSchema& schema,
                              const ColouringOptions& options) {
  std::vector<Rgb> out(scan.pointCount(), options.correct_colour);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const int truth = schema.toLearning(scan.labels->semantic(i));
    if (truth < 0 || schema.isIgnored(truth)) continue;
    if (schema.toLearning(scan.prediction->semantic(i)) != truth) out[i] = options.wrong_colour;
  }
  return out;
}

}  // namespace

std::vector<Rgb> colourPoints(ColourMode mode, const ViewedScan& scan, const LabelSchema& schema,
                              const ColouringOptions& options) {
  if (!colourModeAvailable(mode, scan)) {
    return std::vector<Rgb>(scan.pointCount(), options.unavailable_colour);
  }
  switch (mode) {
    case ColourMode::kSemantic:
      return semanticColors(*scan.displayedLabels(), schema);
    case ColourMode::kInstance:
      return instanceColors(*scan.displayedLabels());
    case ColourMode::kRange:
      return scalarColors(pointRanges(scan.scan), 0.f, options.max_range_m);
    case ColourMode::kIntensity:
      return scalarColors(pointIntensities(scan.scan), 0.f, 1.f);
    case ColourMode::kConfidence:
      return scalarColors(scan.confidence, 0.f, 1.f);
    case ColourMode::kError:
      return errorColours(scan, schema, options);
  }
  return {};
}

std::vector<Rgb> pixelColours(const RangeImage& image, const std::vector<Rgb>& point_colours,
                              const std::vector<uint8_t>& visible, Rgb empty, Rgb hidden) {
  std::vector<Rgb> out(image.pixelCount(), empty);
  const bool use_mask = visible.size() == point_colours.size();
  for (int p = 0; p < image.pixelCount(); ++p) {
    if (image.pointCountAt(p) == 0) continue;
    out[p] = hidden;
    for (const int32_t* i = image.pointsAtBegin(p); i != image.pointsAtEnd(p); ++i) {
      if (!use_mask || visible[*i]) {
        out[p] = point_colours[*i];
        break;
      }
    }
  }
  return out;
}

}  // namespace lps
