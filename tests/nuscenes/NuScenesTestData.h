#pragma once
// The nuScenes files of ../shared/data used by these tests.

#include <string>

#include "tests/support/TestData.h"

namespace lps::test {

// A full 32-beam keyframe (scene-0523), unlabelled.
inline std::string nuScenesKeyframe() {
  return sharedData(
      "nuscenes/samples/LIDAR_TOP/"
      "n008-2018-08-30-10-33-52-0400__LIDAR_TOP__1535639716699138.pcd.bin");
}
// A 40-point subsample with lidarseg labels.
inline std::string nuScenesLabelledSample() {
  return sharedData(
      "nuscenes/samples/LIDAR_TOP/"
      "n015-2018-08-02-17-16-37+0800__LIDAR_TOP__1533201470948018.pcd.bin");
}
inline std::string nuScenesLabelledSampleLidarseg() {
  return sharedData(
      "nuscenes/lidarseg/v1.0-trainval/5f6c1e0a0c3b444b97e78d2aa3fa34d2_lidarseg.bin");
}

}  // namespace lps::test
