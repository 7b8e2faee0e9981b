#pragma once
// Small hand-made scans and helpers shared by the annotation tests.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <vector>

#include "model/annotation/AnnotationDocument.h"
#include "model/io/LabelFile.h"
#include "model/io/ResourcePaths.h"
#include "model/schema/LabelSchema.h"
#include "tests/support/KittiSchema.h"
#include "tests/support/ScanFiles.h"
#include "tests/support/TestData.h"

namespace lps::test {

constexpr uint32_t L(uint32_t semantic, uint32_t instance) {
  return PanopticLabels::compose(semantic, instance);
}

// A scan of just these points.
inline Scan scanOfPoints(std::vector<LidarPoint> points) {
  Scan scan;
  scan.points = std::move(points);
  return scan;
}

// Twenty points on the x axis, labelled as follows (raw id | instance):
//   0-4   road 40            x = 0..4
//   5-9   car 10, id 1       x = 10, 10.2, 10.4 and 20, 20.2 (two parts 9.6 m apart)
//   10-12 car 10, id 2       x = 30, 30.2, 30.4
//   13-15 person 30, id 1    x = 40, 40.1, 40.2 (same id, other id space)
//   16-17 moving car 252, id 3  x = 50, 50.2 (car id space)
//   18-19 unlabelled 0       x = 60, 61
struct TwentyPointScan {
  static std::vector<float> xs() {
    return {0,  1,     2,     3,  4,     10,    10.2f, 10.4f, 20, 20.2f,
            30, 30.2f, 30.4f, 40, 40.1f, 40.2f, 50,    50.2f, 60, 61};
  }
  static std::vector<uint32_t> labels() {
    return {L(40, 0), L(40, 0), L(40, 0),  L(40, 0),  L(40, 0), L(10, 1), L(10, 1),
            L(10, 1), L(10, 1), L(10, 1),  L(10, 2),  L(10, 2), L(10, 2), L(30, 1),
            L(30, 1), L(30, 1), L(252, 3), L(252, 3), L(0, 0),  L(0, 0)};
  }
  static std::shared_ptr<const Scan> scan() {
    auto scan = std::make_shared<Scan>();
    for (float x : xs()) scan->points.push_back(LidarPoint{x, 0.f, 0.f, 0.5f});
    scan->source_path = "twenty-points.bin";
    return scan;
  }
  // Loaded labels count as predicted, so that edits visibly turn them manual.
  static AnnotationDocument document(const std::string& label_path = "") {
    auto doc = AnnotationDocument::create(scan(), PanopticLabels(labels()), kittiSchema(),
                                          label_path, {}, Provenance::kPredicted);
    if (!doc) {
      ADD_FAILURE() << doc.message();
      std::abort();  // every test needs the document; nothing sensible to go on with
    }
    return std::move(*doc);
  }
};

// Labels with the listed points replaced.
inline std::vector<uint32_t> withChanges(std::vector<uint32_t> labels,
                                         const std::vector<std::pair<uint32_t, uint32_t>>& set) {
  for (const auto& [point, value] : set) labels[point] = value;
  return labels;
}

// The twenty-point scan and its labels as files in a temporary folder.
struct TwentyPointScanOnDisk {
  TempDir dir;
  std::string scan_path = dir.file("000000.bin");
  std::string label_folder = dir.file("labels");
  std::string label_path = dir.file("labels/000000.label");
  TwentyPointScanOnDisk() {
    writeKittiBin(scan_path, TwentyPointScan::scan()->points);
    std::filesystem::create_directories(label_folder);
    EXPECT_TRUE(writeLabelFile(label_path, PanopticLabels(TwentyPointScan::labels())));
  }
};

}  // namespace lps::test
