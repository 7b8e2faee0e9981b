#pragma once
// Recolouring after an edit without redrawing the scan: only the changed points get new colours
// and only their range-image pixels are recomputed, which keeps a brush stroke on a 124k-point
// scan far below a frame. The result equals a full colourPoints + pixelColours pass.

#include <cstdint>
#include <vector>

#include "model/viewing/ColourMode.h"
#include "model/viewing/EditFilters.h"

namespace lps {

struct ColourPatch {
  std::vector<uint32_t> points;  // the changed points
  std::vector<Rgb> point_colours;
  std::vector<int> pixels;  // their pixels, ascending, unique
  std::vector<Rgb> pixel_colours;
  bool visibility_changed = false;  // some changed point was hidden or revealed by the filters
};

// Updates `point_colours` and `editable` (the per-point state the views were drawn with) for the
// `changed` points of `labels` and returns what the views must redraw.
ColourPatch patchColours(ColourMode mode, const ViewedScan& scan, const PanopticLabels& labels,
                         const std::vector<uint32_t>& changed, const LabelSchema& schema,
                         const ColouringOptions& options, const ClassVisibility& classes,
                         const EditFilters& filters, std::vector<Rgb>& point_colours,
                         std::vector<uint8_t>& editable, Rgb empty = Rgb{0, 0, 0},
                         Rgb hidden = Rgb{40, 40, 40});

}  // namespace lps
