#pragma once
// Thresholds of the consistency checks, with chained setters. The defaults are chosen for
// SemanticKITTI HDL-64 scans (README "Consistency checks" says why each value).

#include <cstdint>

#include "model/core/ChainedSetter.h"

namespace lps {

struct ConsistencyOptions {
  // instance_split: pieces of one instance are separate when no point of one lies within this
  // many metres of the other (an occluding pole leaves gaps well below it).
  float split_distance = 1.5f;
  // small_instance: instances with fewer points are reported.
  uint32_t min_instance_points = 10;
  // isolated_points: a labelled point whose neighbours within this radius (metres) all carry
  // another label, when it has at least `isolation_min_neighbours` of them (sparse far points
  // with one or two neighbours say too little).
  float isolation_radius = 0.5f;
  uint32_t isolation_min_neighbours = 3;
  // unlabelled_share: reported when more than this share of a scan's points is unlabelled (0).
  double max_unlabelled_share = 0.10;
  // class_flicker: world-frame voxel edge (metres), and how many static points each of two
  // consecutive scans needs in a voxel, all of one class, for a class flip to count.
  float flicker_voxel = 0.2f;
  uint32_t flicker_min_points = 2;

  LPS_SETTER(splitDistance, split_distance)
  LPS_SETTER(minInstancePoints, min_instance_points)
  LPS_SETTER(isolationRadius, isolation_radius)
  LPS_SETTER(isolationMinNeighbours, isolation_min_neighbours)
  LPS_SETTER(maxUnlabelledShare, max_unlabelled_share)
  LPS_SETTER(flickerVoxel, flicker_voxel)
  LPS_SETTER(flickerMinPoints, flicker_min_points)
};

}  // namespace lps
