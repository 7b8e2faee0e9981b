#pragma once
// Links the instances of neighbouring scans of an aggregate into tracks, so that one object gets
// one instance id through the window. Instances are compared by their axis-aligned 3D boxes in
// the window frame: a track's last box (moved on by the track's last motion per scan, so that
// driving cars stay matched) against each instance box of the next scans, greedily by IoU;
// pairs without overlap come after them, nearest centres first, within a distance gate.

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "model/aggregation/SequenceAggregate.h"
#include "model/core/ChainedSetter.h"
#include "model/core/PanopticLabels.h"
#include "model/schema/LabelSchema.h"

namespace lps {

struct InstanceLinkingOptions {
  float box_margin = 0.25f;  // metres added on every side: sparse far objects still overlap
  float min_iou = 0.05f;     // of the grown boxes
  // Boxes that do not overlap still match when their centres are this close per scan of gap:
  // a fast far object (a few returns, a small box) moves more than its box size in 0.1 s.
  float max_centre_step = 1.5f;
  int max_gap = 2;              // scans an object may be unseen (occluded) and still keep its track
  bool same_class_only = true;  // car and moving car count as one class (one id space)

  LPS_SETTER(boxMargin, box_margin)
  LPS_SETTER(minIou, min_iou)
  LPS_SETTER(maxCentreStep, max_centre_step)
  LPS_SETTER(maxGap, max_gap)
  LPS_SETTER(sameClassOnly, same_class_only)
};

// An instance of one scan: its id space (static thing class) and the scan's own id.
using ScanInstanceKey = std::pair<uint32_t, uint32_t>;

struct InstanceLinks {
  // Per scan of the window: scan instance -> the sequence id of its track.
  std::vector<std::map<ScanInstanceKey, uint32_t>> sequence_id;
  std::size_t track_count = 0;
};

// `labels[s]` are the labels of the aggregate's scan s. Track ids keep the id most of a track's
// instances already have when no earlier track took it, otherwise they get fresh ids; ids are
// unique over all classes, so an id names one object over the window whatever its class.
InstanceLinks linkInstances(const SequenceAggregate& aggregate,
                            const std::vector<const PanopticLabels*>& labels,
                            const LabelSchema& schema, const InstanceLinkingOptions& options = {});

}  // namespace lps
