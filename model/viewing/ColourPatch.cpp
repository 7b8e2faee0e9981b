#include "model/viewing/ColourPatch.h"

#include <algorithm>

namespace lps {

ColourPatch patchColours(ColourMode mode, const ViewedScan& scan, const PanopticLabels& labels,
                         const std::vector<uint32_t>& changed, const LabelSchema& schema,
                         const ColouringOptions& options, const ClassVisibility& classes,
                         const EditFilters& filters, std::vector<Rgb>& point_colours,
                         std::vector<uint8_t>& editable, Rgb empty, Rgb hidden) {
  ColourPatch patch;
  const std::size_t n = scan.pointCount();
  if (point_colours.size() != n || editable.size() != n || labels.size() != n) return patch;
  const bool recolour = colourDependsOnLabels(mode) && colourModeAvailable(mode, scan);
  patch.points.reserve(changed.size());
  patch.point_colours.reserve(changed.size());
  patch.pixels.reserve(changed.size());
  for (uint32_t p : changed) {
    if (p >= n) continue;
    if (recolour) point_colours[p] = labelColour(mode, scan, labels, p, schema, options);
    const uint8_t now = isEditable(scan.scan.points[p], labels.raw(p), true, classes, filters);
    if (now != editable[p]) {
      editable[p] = now;
      patch.visibility_changed = true;
    }
    patch.points.push_back(p);
    patch.point_colours.push_back(point_colours[p]);
    const int32_t pixel = scan.image.pixelOfPoint(p);
    if (pixel >= 0) patch.pixels.push_back(pixel);
  }
  std::sort(patch.pixels.begin(), patch.pixels.end());
  patch.pixels.erase(std::unique(patch.pixels.begin(), patch.pixels.end()), patch.pixels.end());
  patch.pixel_colours.reserve(patch.pixels.size());
  const RangeImage& image = scan.image;
  for (int pixel : patch.pixels) {
    Rgb colour = image.pointCountAt(pixel) == 0 ? empty : hidden;
    // The closest drawn point shows, as in pixelColours.
    for (const int32_t* i = image.pointsAtBegin(pixel); i != image.pointsAtEnd(pixel); ++i) {
      if (editable[*i]) {
        colour = point_colours[*i];
        break;
      }
    }
    patch.pixel_colours.push_back(colour);
  }
  return patch;
}

}  // namespace lps
