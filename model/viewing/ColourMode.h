#pragma once
// The ways the range image and the 3D view colour points. The list is open: a mode that needs
// data the scan does not have (confidence, a prediction to compare) is reported unavailable.

#include <string>
#include <vector>

#include "model/core/ChainedSetter.h"
#include "model/schema/LabelSchema.h"
#include "model/viewing/ViewedScan.h"

namespace lps {

// kReview: the failure review's error map (wrong, fixed over the baseline, correct, ignored).
enum class ColourMode { kSemantic, kInstance, kRange, kIntensity, kConfidence, kError, kReview };

// Every mode, in menu order.
const std::vector<ColourMode>& allColourModes();
std::string colourModeName(ColourMode mode);  // "semantic", "instance", ...
bool parseColourMode(const std::string& name, ColourMode& mode);

bool colourModeAvailable(ColourMode mode, const ViewedScan& scan);
// The first available mode of semantic, range: what a freshly opened scan is shown in.
ColourMode preferredColourMode(const ViewedScan& scan);

struct ColouringOptions {
  float max_range_m = 50.f;  // ranges beyond this share the top colour of the ramp
  Rgb correct_colour{90, 200, 90};
  Rgb wrong_colour{230, 40, 40};
  Rgb unavailable_colour{110, 110, 110};
  LPS_SETTER(maxRange, max_range_m)
};

// One colour per point. An unavailable mode gives every point `unavailable_colour`.
std::vector<Rgb> colourPoints(ColourMode mode, const ViewedScan& scan, const LabelSchema& schema,
                              const ColouringOptions& options = ColouringOptions());

// Same, with `labels` in place of the scan's displayed labels (the labels being edited); null
// falls back to the scan's own.
std::vector<Rgb> colourPoints(ColourMode mode, const ViewedScan& scan, const PanopticLabels* labels,
                              const LabelSchema& schema,
                              const ColouringOptions& options = ColouringOptions());
// Whether an edit of the labels changes the colours of `mode`.
bool colourDependsOnLabels(ColourMode mode);
// Colour of one point under a label-dependent mode, for updating only the edited points.
Rgb labelColour(ColourMode mode, const ViewedScan& scan, const PanopticLabels& labels,
                std::size_t point, const LabelSchema& schema,
                const ColouringOptions& options = ColouringOptions());

// Range-image pixel colours: the colour of each pixel's closest visible point (`visible` empty =
// all visible), `hidden` where all its points are hidden, `empty` where the pixel has none.
std::vector<Rgb> pixelColours(const RangeImage& image, const std::vector<Rgb>& point_colours,
                              const std::vector<uint8_t>& visible, Rgb empty = Rgb{0, 0, 0},
                              Rgb hidden = Rgb{40, 40, 40});

}  // namespace lps
