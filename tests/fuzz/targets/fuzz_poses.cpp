// KITTI odometry poses.txt: 12 numbers (a 3x4 row-major pose) per line.

#include "model/io/SensorPoses.h"
#include "tests/fuzz/FuzzTarget.h"

namespace lps::fuzz {
namespace {

ParseOutcome parse(const std::string& bytes) {
  return outcomeOf(readPoses(writeScratchFile("seq/poses.txt", bytes)));
}

std::vector<Seed> seeds() {
  MutationOptions o;
  o.text = true;
  const std::string poses =
      "1.000000e+00 9.043680e-12 2.326809e-11 5.551115e-17 9.043683e-12 1.000000e+00 "
      "2.392370e-10 3.330669e-16 2.326810e-11 2.392370e-10 9.999999e-01 -4.440892e-16\n"
      "9.999978e-01 5.272628e-04 -2.066935e-03 -4.690294e-02 -5.296506e-04 9.999992e-01 "
      "-1.154865e-03 -2.839928e-02 2.066324e-03 1.155958e-03 9.999971e-01 8.586941e-01\n"
      "\n"
      "1 0 0 0.5 0 1 0 0 0 0 1 1.5\n";
  return {{"three_poses", poses, o}};
}

}  // namespace

LPS_FUZZ_TARGET(PosesTxt, parse, seeds)

}  // namespace lps::fuzz
