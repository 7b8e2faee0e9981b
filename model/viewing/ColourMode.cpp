#include "model/viewing/ColourMode.h"

#include "model/colouring/PointColouring.h"

namespace lps {

const std::vector<ColourMode>& allColourModes() {
  static const std::vector<ColourMode> modes = {
      ColourMode::kSemantic,   ColourMode::kInstance, ColourMode::kRange, ColourMode::kIntensity,
      ColourMode::kConfidence, ColourMode::kError,    ColourMode::kReview};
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
    case ColourMode::kReview:
      return "review";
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
      return scan.hasGroundTruth() && scan.hasPrediction();
    case ColourMode::kReview:
      return scan.hasReviewErrors();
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
Rgb errorColour(const PanopticLabels& truth_labels, const ViewedScan& scan, std::size_t i,
                const LabelSchema& schema, const ColouringOptions& options) {
  const int truth = schema.toLearning(truth_labels.semantic(i));
  if (truth < 0 || schema.isIgnored(truth)) return options.correct_colour;
  return schema.toLearning(scan.prediction->semantic(i)) != truth ? options.wrong_colour
                                                                  : options.correct_colour;
}

}  // namespace

std::vector<Rgb> colourPoints(ColourMode mode, const ViewedScan& scan, const LabelSchema& schema,
                              const ColouringOptions& options) {
  return colourPoints(mode, scan, nullptr, schema, options);
}

std::vector<Rgb> colourPoints(ColourMode mode, const ViewedScan& scan, const PanopticLabels* labels,
                              const LabelSchema& schema, const ColouringOptions& options) {
  if (!colourModeAvailable(mode, scan)) {
    return std::vector<Rgb>(scan.pointCount(), options.unavailable_colour);
  }
  const PanopticLabels* shown =
      labels && labels->size() == scan.pointCount() ? labels : scan.displayedLabels();
  switch (mode) {
    case ColourMode::kSemantic:
      return semanticColours(*shown, schema);
    case ColourMode::kInstance:
      return instanceColours(*shown);
    case ColourMode::kRange:
      return scalarColours(pointRanges(scan.scan), 0.f, options.max_range_m);
    case ColourMode::kIntensity:
      return scalarColours(pointIntensities(scan.scan), 0.f, 1.f);
    case ColourMode::kConfidence:
      return scalarColours(scan.confidence, 0.f, 1.f);
    case ColourMode::kError: {
      const PanopticLabels& truth =
          labels && labels->size() == scan.pointCount() ? *labels : *scan.labels;
      std::vector<Rgb> out(scan.pointCount());
      for (std::size_t i = 0; i < out.size(); ++i) {
        out[i] = errorColour(truth, scan, i, schema, options);
      }
      return out;
    }
    case ColourMode::kReview:
      return errorMapColours(*scan.review_errors);
  }
  return {};
}

bool colourDependsOnLabels(ColourMode mode) {
  return mode == ColourMode::kSemantic || mode == ColourMode::kInstance ||
         mode == ColourMode::kError;
}

Rgb labelColour(ColourMode mode, const ViewedScan& scan, const PanopticLabels& labels,
                std::size_t i, const LabelSchema& schema, const ColouringOptions& options) {
  switch (mode) {
    case ColourMode::kSemantic:
      return schema.rawColour(labels.semantic(i));
    case ColourMode::kInstance:
      return instanceColour(labels.semantic(i), labels.instance(i));
    case ColourMode::kError:
      if (scan.hasPrediction()) return errorColour(labels, scan, i, schema, options);
      break;
    default:
      break;
  }
  return options.unavailable_colour;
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
