#pragma once
// A pseudo-label set written by hand in the layout of `lps pseudo generate`: three scans of 300
// points with three candidate instances each (car 80 points, person 30, car 60), road and
// unlabelled points, and a fixed confidence pattern, so that the expected labels of any
// threshold can be worked out independently.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/curation/PointConfidenceFile.h"
#include "model/io/LabelFile.h"
#include "tests/support/RequireOk.h"
#include "tests/support/ScanFiles.h"
#include "tests/support/TestData.h"

namespace lps::test {

constexpr std::size_t kHandMadePoints = 300;

struct HandMadeInstance {
  uint32_t id;
  uint32_t raw_class;
  const char* name;
  int learning_class;
  double score;
  std::size_t first, count;  // points [first, first + count)
};

inline std::vector<HandMadeInstance> handMadeInstances(int scan) {
  // Scores differ per scan so that score thresholds cut different instances.
  return {{1, 10, "car", 1, 0.9 - 0.1 * scan, 0, 80},
          {2, 30, "person", 6, 0.4 + 0.2 * scan, 80, 30},
          {3, 10, "car", 1, 0.7, 110, 60}};
}

// Network labels: the instances, then 100 road points, then 30 unlabelled.
inline PanopticLabels handMadeNetworkLabels(int scan) {
  PanopticLabels labels(kHandMadePoints, 0u);
  for (const HandMadeInstance& inst : handMadeInstances(scan)) {
    for (std::size_t i = inst.first; i < inst.first + inst.count; ++i) {
      labels.set(i, inst.raw_class, inst.id);
    }
  }
  for (std::size_t i = 170; i < 270; ++i) labels.set(i, 40u, 0u);
  return labels;
}

inline std::vector<float> handMadeConfidence(int scan) {
  std::vector<float> c(kHandMadePoints);
  for (std::size_t i = 0; i < c.size(); ++i)
    c[i] = static_cast<float>((i * 37 + scan * 11) % 100) / 100.f;
  return c;
}

// Writes the set under ROOT; `keep_network_output` false writes it as an older generator did.
inline void writeHandMadeSet(const std::string& root, bool keep_network_output = true) {
  namespace fs = std::filesystem;
  const fs::path seq = fs::path(root) / "sequences" / "08";
  for (const char* sub : {"velodyne", "labels", "network_labels", "confidence"}) {
    fs::create_directories(seq / sub);
  }
  const fs::path source = fs::path(root) / "source";
  fs::create_directories(source);
  std::ofstream(source / "poses.txt") << "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1 0\n"
                                      << "1 0 0 0 0 1 0 0 0 0 1 0\n";
  fs::create_symlink(fs::absolute(source / "poses.txt"), seq / "poses.txt");
  std::ofstream table(seq / "candidates.csv");
  table << "scan,instance_id,class,raw_class,learning_class,score,points,mean_confidence,row_min,"
           "col_min,row_max,col_max,x_min,y_min,z_min,x_max,y_max,z_max,status\n";
  for (int scan = 0; scan < 3; ++scan) {
    const std::string frame = "00000" + std::to_string(scan);
    std::vector<LidarPoint> points(kHandMadePoints);
    for (std::size_t i = 0; i < points.size(); ++i) {
      // A ring around the sensor, so that the scan projects like a real one.
      const float a = static_cast<float>(i) * 6.2831853f / kHandMadePoints;
      points[i] = LidarPoint{(8.f + scan) * std::cos(a), (8.f + scan) * std::sin(a), -1.f, 0.5f};
    }
    const fs::path bin = source / (frame + ".bin");
    writeKittiBin(bin.string(), points);
    fs::create_symlink(fs::absolute(bin), seq / "velodyne" / (frame + ".bin"));
    const PanopticLabels network = handMadeNetworkLabels(scan);
    // What the generator wrote: nothing below its softmax threshold 0 and P_limit 50, so the
    // person (30 points) is gone.
    PanopticLabels written = network;
    for (std::size_t i = 80; i < 110; ++i) written.set(i, 0u);
    requireOk(writeLabelFile((seq / "labels" / (frame + ".label")).string(), written));
    if (keep_network_output) {
      requireOk(writeLabelFile((seq / "network_labels" / (frame + ".label")).string(), network));
      requireOk(writePointConfidenceFile((seq / "confidence" / (frame + ".conf")).string(),
                                         handMadeConfidence(scan)));
    }
    for (const HandMadeInstance& inst : handMadeInstances(scan)) {
      table << frame << "," << inst.id << "," << inst.name << "," << inst.raw_class << ","
            << inst.learning_class << "," << inst.score << "," << inst.count << ",0.5,"
            << "0,0,1,1,0,0,0,1,1,1," << (inst.count < 50 ? "below_p_limit" : "kept") << "\n";
    }
  }
  std::ofstream(fs::path(root) / "manifest.json")
      << R"({"generator": "lps pseudo generate", "model": "m.h5", "model_sha256": "abc",)"
      << R"( "p_limit": 50, "params": {"softmax_threshold": 0.0}, "source_dataset": "src"})";
}

}  // namespace lps::test
