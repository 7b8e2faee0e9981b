#pragma once
// Labels of one scan carried to the next: with the source mapped into the target's frame (poses
// or ScanIcp), a target point whose nearest source point is closer than a distance threshold
// takes the label that wins a vote of its k nearest source points, each weighted by the inverse
// of its squared distance with height differences stretched (surfaces of different classes meet
// at height steps: curbs, the foot of a wall; the gaps between one scan's rings are horizontal),
// and stays unlabelled otherwise. With k = 1 and no stretch this is the plain nearest neighbour.
// Moving objects are not carried: neither the moving-* classes nor instances whose points find no
// target points after registration (they moved). A target point whose nearest source point is such
// a point stays unlabelled rather than taking the label of whatever lies behind it.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/core/ChainedSetter.h"
#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"
#include "model/core/Scan.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/io/SensorPoses.h"

namespace lps {

struct CarryOverOptions {
  float max_distance = 1.0f;  // metres, near the sensor
  // The threshold grows with the target point's range (metres per metre), as the beams spread.
  float range_slope = 0.02f;
  // An instance is carried when at least `instance_match_share` of its points have a target
  // point within `instance_match_distance` after registration.
  float instance_match_distance = 0.3f;
  float instance_match_share = 0.5f;
  bool skip_moving = true;  // false: every label is carried
  // The vote: source points asked (1: the nearest decides), and how much a metre of height
  // difference counts against a metre across.
  int vote_neighbours = 15;
  float height_scale = 3.0f;
  LPS_SETTER(voteNeighbours, vote_neighbours)
  LPS_SETTER(heightScale, height_scale)
  // The baseline: every label, from the nearest point, no stretch.
  CarryOverOptions& plain() {
    skip_moving = false;
    vote_neighbours = 1;
    height_scale = 1.0f;
    return *this;
  }
  LPS_SETTER(maxDistance, max_distance)
  LPS_SETTER(rangeSlope, range_slope)
  LPS_SETTER(skipMoving, skip_moving)
};

struct CarriedLabels {
  PanopticLabels labels;           // per target point; 0 where nothing was carried
  std::size_t carried_points = 0;  // target points that got a label other than 0
  std::size_t moving_points = 0;   // source points of moving-* classes
  // Source instances left out because their points do not match the target (raw label of the
  // instance's first point: semantic and id).
  std::vector<uint32_t> moved_instances;
};

// `source_to_target` maps source LiDAR coordinates into the target's.
CarriedLabels carryLabels(const Scan& source, const PanopticLabels& source_labels,
                          const Scan& target, const Eigen::Matrix4d& source_to_target,
                          const CarryOverOptions& options = {});

// The source -> target transform of two scans of one sequence from its LiDAR poses
// (SemanticKittiDataset::lidarPoses), checked as the aggregation window checks them.
Result<Eigen::Matrix4d> sourceToTargetFromPoses(const Poses& lidar_poses, std::size_t source,
                                                std::size_t target);
// The same for scans `source` and `target` (indices within `sequence`) of a dataset: nullopt
// when the sequence has no poses.txt (register by ICP then), an error when it cannot be read.
Result<std::optional<Eigen::Matrix4d>> sourceToTargetInSequence(const SemanticKittiDataset& dataset,
                                                                const std::string& sequence,
                                                                std::size_t source,
                                                                std::size_t target);

}  // namespace lps
