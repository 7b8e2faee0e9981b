#pragma once
// What the legend shows for a colour mode and scan: the classes present (most points first),
// the largest instances, or the value ramp.

#include "model/schema/LabelSchema.h"
#include "model/viewing/ColourMode.h"
#include "widgets/rangeview/ColourLegend.h"

namespace lps {

void fillLegend(ColourLegend& legend, ColourMode mode, const ViewedScan& scan,
                const LabelSchema& schema, const ColouringOptions& options);

}  // namespace lps
