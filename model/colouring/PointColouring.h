#pragma once
// Colours for points and range-image pixels, shared by the CLI's PNG output and the GUI views.

#include <cstdint>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/core/Scan.h"
#include "model/projection/RangeImage.h"
#include "model/schema/LabelSchema.h"

namespace lps {

// Distinct, stable colour for an instance id (0 = grey, "no instance").
Rgb instanceColour(uint32_t semantic, uint32_t instance);
// Perceptual ramp (dark blue -> yellow) for a value in [0, 1].
Rgb rampColour(float t);

std::vector<Rgb> semanticColours(const PanopticLabels& labels, const LabelSchema& schema);
std::vector<Rgb> instanceColours(const PanopticLabels& labels);
// Range mapped over [0, max_range] metres; intensity over [0, 1]; per-point scalar over [lo, hi].
std::vector<Rgb> scalarColours(const std::vector<float>& values, float lo, float hi);
std::vector<float> pointRanges(const Scan& scan);
std::vector<float> pointIntensities(const Scan& scan);

// Image of H x W pixels, each the colour of its closest point; `empty` where there is none.
std::vector<Rgb> rangeImageColours(const RangeImage& image, const std::vector<Rgb>& point_colours,
                                   Rgb empty = Rgb{0, 0, 0});

}  // namespace lps
