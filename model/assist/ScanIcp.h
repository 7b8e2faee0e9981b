#pragma once
// Rigid registration of one scan onto another without poses: point-to-plane ICP with a robust
// (Geman-McClure) kernel, coarse to fine. Both scans are thinned on a voxel grid; the target's
// normals come from the PCA of its neighbours. Each stage pairs every source point with its
// nearest target point within the stage's distance and solves the linearised point-to-plane
// problem, re-weighted by the kernel, until the update is negligible.

#include <Eigen/Core>
#include <vector>

#include "model/core/Scan.h"

namespace lps {

struct IcpStage {
  float max_pair_distance;  // metres
  float kernel_scale;       // metres: residuals well above it hardly count
};

struct IcpOptions {
  float voxel = 0.4f;          // thinning of both scans, metres
  float normal_radius = 1.0f;  // neighbourhood of a target normal, metres
  int max_iterations = 30;     // per stage
  std::vector<IcpStage> stages = {{2.0f, 0.5f}, {1.0f, 0.2f}, {0.5f, 0.1f}, {0.3f, 0.05f}};
};

struct IcpResult {
  Eigen::Matrix4d source_to_target = Eigen::Matrix4d::Identity();
  int iterations = 0;
  std::size_t pairs = 0;    // pairs of the last iteration
  double rms_residual = 0;  // point-to-plane, metres, over those pairs
};

// `initial` maps the source into the target frame to start from (identity: the scans were
// taken close together).
IcpResult registerScans(const Scan& source, const Scan& target,
                        const Eigen::Matrix4d& initial = Eigen::Matrix4d::Identity(),
                        const IcpOptions& options = {});

// Positions of a scan's points (non-finite ones stay non-finite).
std::vector<Eigen::Vector3f> scanPositions(const Scan& scan);
// The same, mapped by a rigid transform.
std::vector<Eigen::Vector3f> transformedPositions(const Scan& scan, const Eigen::Matrix4d& m);

}  // namespace lps
