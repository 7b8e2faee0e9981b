#pragma once
// Cross-domain mixing in the range image, after LaserMix (Kong et al., CVPR 2023): the rows of a
// scan-unfolded range image are its beams, ordered by inclination, so a band of rows is an
// inclination band. The mixed sample keeps `base` in some bands and takes every pixel of the
// others from `partner`: input channels, range, occupancy and labels move together.
// LaserMix splits the inclination range into equal angles; here the bands hold equal numbers of
// rows, which for the HDL-64E (beams within 0.45 degrees of an even spacing) is nearly the same.

#include <cstdint>
#include <vector>

#include "inference/training/TrainingSample.h"

namespace lps::inference {

// Added to the partner's instance ids so that an instance of each input never merges with one
// of the other that happens to share its id (labels carry at most 16-bit instance ids).
constexpr int64_t kPartnerInstanceOffset = int64_t{1} << 16;

// Band index of each of `height` rows: band k holds rows [k * height / bands, (k+1) * height /
// bands) (integer division), so the bands cover every row once and differ in size by at most 1.
std::vector<int> rowBands(int64_t height, int bands);

// `base` with the rows of every band k with k % 2 == partner_parity taken from `partner`.
// Both samples must have the same size; bands must be in [1, height].
TrainingSample laserMix(const TrainingSample& base, const TrainingSample& partner, int bands,
                        int partner_parity);

}  // namespace lps::inference
