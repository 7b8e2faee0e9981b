// KITTI odometry calib.txt: named 3x4 matrices; the reader takes `Tr:` (LiDAR -> camera).

#include "model/io/SensorPoses.h"
#include "tests/fuzz/FuzzTarget.h"

namespace lps::fuzz {
namespace {

ParseOutcome parse(const std::string& bytes) {
  return outcomeOf(readVeloToCamera(writeScratchFile("seq/calib.txt", bytes)));
}

std::vector<Seed> seeds() {
  MutationOptions o;
  o.text = true;
  o.tokens = {"Tr:", "P0:", "Tr"};
  const std::string calib =
      "P0: 7.188560e+02 0 6.071928e+02 0 0 7.188560e+02 1.852157e+02 0 0 0 1 0\n"
      "P1: 7.188560e+02 0 6.071928e+02 -3.861448e+02 0 7.188560e+02 1.852157e+02 0 0 0 1 0\n"
      "Tr: 4.276802e-04 -9.999672e-01 -8.084491e-03 -1.198459e-02 -7.210626e-03 "
      "8.081198e-03 -9.999413e-01 -5.403984e-02 9.999738e-01 4.859485e-04 -7.206933e-03 "
      "-2.921968e-01\n";
  return {{"kitti_calib", calib, o}};
}

}  // namespace

LPS_FUZZ_TARGET(CalibTxt, parse, seeds)

}  // namespace lps::fuzz
