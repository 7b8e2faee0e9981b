#pragma once
// How often each street kind appears: KITTI's odometry drives 00-10 weighted by their scans, and
// a dataset of several sequences that holds the kinds in those proportions.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "model/simulation/StreetSceneGenerator.h"

namespace lps {

// About 67% of the scans of KITTI's drives 00-10 are residential streets (00, 05, 07, 08, half
// of 02 and 09), 23% roads out of town (03, 04, 10, the other halves) and 10% wide roads (01,
// 06): the kind of one street when nothing fixes it.
StreetKind streetKindAtQuantile(double u);  // u in [0, 1)
double streetKindShare(StreetKind kind);

// Kinds for `count` sequences by systematic sampling of the mix (one random offset, then steps
// of 1/count), shuffled by the seed: each kind appears floor or ceil of count x share times, so
// a dataset of ten streets is not all country roads by chance. One sequence is a plain draw.
std::vector<StreetKind> stratifiedStreetKinds(std::size_t count, uint64_t seed);

}  // namespace lps
