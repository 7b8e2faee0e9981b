#pragma once
// Cross-domain mixing after CoSMix (Saltori et al., ECCV 2022), in the range image: the labelled
// simulated things of `source` are pasted into a real scan at their own pixels, so each keeps
// the direction and distance it had from the sensor (the two scans share the sensor's mount, so
// a car on the simulated road lands at road height). A pasted pixel replaces the target's only
// where the target is empty or farther: the thing occludes what lies behind it, as it would in
// a real scan, and never floats behind a real wall.

#include <vector>

#include "inference/training/TrainingSample.h"

namespace lps::inference {

// Pixels of `source` whose learning class is a thing and whose instance id is set, moved into
// `target` with every channel, range, occupancy and labels; source instance ids are offset by
// kPartnerInstanceOffset (LaserMix.h).
TrainingSample pasteThings(const TrainingSample& target, const TrainingSample& source,
                           const std::vector<int>& thing_classes);

}  // namespace lps::inference
