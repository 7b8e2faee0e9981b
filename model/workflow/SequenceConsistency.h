#pragma once
// Checks across the scans of one sequence, fed scan by scan in frame order so that a long
// sequence is never held in memory: instance ids whose class changes, and static points whose
// class flips between consecutive registered scans (flicker).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/core/Scan.h"
#include "model/schema/LabelSchema.h"
#include "model/workflow/ConsistencyOptions.h"
#include "model/workflow/ConsistencyProblem.h"

namespace lps {

// instance_class_change: remembers, per instance id, the class space (car and moving car are one)
// it had in the last scan that showed it, and reports the scans where it differs.
class InstanceClassTracker {
 public:
  explicit InstanceClassTracker(const LabelSchema& schema) : schema_(schema) {}
  std::vector<ConsistencyProblem> addScan(const PanopticLabels& labels,
                                          const std::string& scan_name);

 private:
  struct Seen {
    uint32_t semantic;  // majority raw class
    std::string scan;
  };
  const LabelSchema& schema_;
  std::unordered_map<uint32_t, Seen> last_;
};

// A scan's labels placed in the world: `pose` maps its LiDAR frame to the sequence's frame.
struct RegisteredLabels {
  const Scan* scan = nullptr;
  const PanopticLabels* labels = nullptr;
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
};

// class_flicker: world voxels (options.flicker_voxel) where both scans have at least
// options.flicker_min_points static labelled points, all of one class in each scan, and the two
// classes differ; the current scan's points there are reported, one problem per class pair.
// Static: a known, evaluated class that is not one of the moving classes 252-259.
std::vector<ConsistencyProblem> classFlicker(const RegisteredLabels& previous,
                                             const RegisteredLabels& current,
                                             const LabelSchema& schema,
                                             const ConsistencyOptions& options,
                                             const std::string& scan_name,
                                             const std::string& previous_name);

}  // namespace lps
