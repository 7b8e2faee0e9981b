#pragma once
// A simulated labelled dataset with two prediction folders derived from its ground truth by
// different, deterministic damage (wrong classes on a stride of points, split instances), so that
// the figures are neither perfect nor zero and the two models differ.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "model/io/LabelFile.h"
#include "tests/support/RunCommand.h"
#include "tests/support/TestData.h"

namespace lps::test {

struct ReviewData {
  std::string dataset, predictions, baseline;
};

// Copies every GT label file into ROOT/sequences/NN/predictions/ with `damage` applied.
template <class Damage>
inline void writeDamagedPredictions(const std::string& dataset, const std::string& root,
                                    Damage damage) {
  namespace fs = std::filesystem;
  for (const auto& seq : fs::directory_iterator(fs::path(dataset) / "sequences")) {
    const fs::path out = fs::path(root) / "sequences" / seq.path().filename() / "predictions";
    fs::create_directories(out);
    for (const auto& file : fs::directory_iterator(seq.path() / "labels")) {
      auto labels = readLabelFile(file.path().string());
      ASSERT_TRUE(labels) << labels.message();
      damage(*labels);
      ASSERT_TRUE(writeLabelFile((out / file.path().filename()).string(), *labels));
    }
  }
}

inline ReviewData makeReviewData(const TempDir& dir, int scans = 3) {
  ReviewData d;
  d.dataset = dir.file("sim");
  const CommandResult r =
      runCommand(lpsBinary() + " simulate --out " + d.dataset + " --sequences 08 --scans " +
                 std::to_string(scans) + " --seed 11");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  d.predictions = dir.file("pred");
  d.baseline = dir.file("base");
  // Prediction: every 9th point becomes road (raw 40), instances of cars are split by index.
  writeDamagedPredictions(d.dataset, d.predictions, [](PanopticLabels& l) {
    for (std::size_t i = 0; i < l.size(); ++i) {
      if (i % 9 == 0) l.set(i, 40u, 0u);
      if (l.semantic(i) == 10 && i % 2 == 0) l.set(i, 10u, l.instance(i) + 100);
    }
  });
  // Baseline: every 4th point becomes vegetation (raw 70).
  writeDamagedPredictions(d.dataset, d.baseline, [](PanopticLabels& l) {
    for (std::size_t i = 0; i < l.size(); ++i) {
      if (i % 4 == 1) l.set(i, 70u, 0u);
    }
  });
  return d;
}

}  // namespace lps::test
