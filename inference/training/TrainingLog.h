#pragma once
// The trainer's record: one CSV row per logged step and a PNG plot of the loss curves and the
// validation PQ / mIoU, both rewritten atomically so a crash never leaves a torn file.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "model/core/Result.h"

namespace lps::inference {

struct TrainingLogRow {
  int64_t step = 0;
  double learning_rate = 0;
  double seconds = 0;
  std::map<std::string, double> losses;  // name -> value ("total" among them)
  double validation_pq = -1;             // < 0: not validated at this step
  double validation_miou = -1;
};

class TrainingLog {
 public:
  explicit TrainingLog(std::string csv_path, std::string png_path);
  // Rows of an earlier run (resume): read back so the file keeps the whole history.
  Status loadExisting();
  Status append(const TrainingLogRow& row);
  const std::vector<TrainingLogRow>& rows() const { return rows_; }

 private:
  Status writeCsv() const;
  Status writePlot() const;

  std::string csv_path_;
  std::string png_path_;
  std::vector<std::string> loss_names_;
  std::vector<TrainingLogRow> rows_;
};

}  // namespace lps::inference
