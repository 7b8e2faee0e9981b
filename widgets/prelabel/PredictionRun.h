#pragma once
// Runs the network over a list of scans off the UI thread: loads the model file once (kept for
// the next run while the path stays the same), predicts the scans (a sequence with one scan in
// flight per predictor thread, as `lps predict` does), reports progress with an ETA and each
// scan's result in job order, and stops between two scans when cancelled (a lite-model scan
// takes about 0.6 s, so a cancel is honoured well within a second).

#include <QFuture>
#include <QObject>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "inference/Predictor.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/prelabel/PredictionLayer.h"
#include "model/schema/LabelSchema.h"

namespace lps {

struct PredictionJob {
  int index = -1;  // catalogue index, handed back with the result
  ScanEntry entry;
  std::shared_ptr<const Scan> scan;  // the scan in memory; null = read entry.scan_path
};

class PredictionRun : public QObject {
  Q_OBJECT
 public:
  explicit PredictionRun(LabelSchema schema, QObject* parent = nullptr);
  ~PredictionRun() override;  // cancels and waits for the worker

  // Not while a run is going on.
  void setPredictorOptions(const inference::PredictorOptions& options);
  const inference::PredictorOptions& predictorOptions() const { return options_; }
  // Each prediction also goes to SEQ/predictions and SEQ/confidence (as `lps predict` writes).
  void setWriteFiles(bool on) { write_files_ = on; }
  bool writeFiles() const { return write_files_; }

  // False when a run is going on or there is nothing to do.
  bool start(const QString& model_path, std::vector<PredictionJob> jobs);
  void cancel();
  bool isRunning() const;
  void waitForFinished();
  // For tests: runs on the worker after each scan's result is sent and before the cancel check
  // for the next scan, so a test can cancel at an exact point of the run. Not while running.
  void setScanDoneHook(std::function<void(int done)> hook) { scan_done_hook_ = std::move(hook); }

 signals:
  void progress(int done, int total, double eta_seconds);  // eta < 0: not known yet
  void scanPredicted(int index, lps::ScanPredictionPtr prediction);
  // error empty: every scan predicted (or the run was cancelled).
  void finished(bool cancelled, QString error);

 private:
  // Worker side: the predictor for `path`, loaded when it is not the one kept.
  Result<std::shared_ptr<const inference::Predictor>> predictorFor(const std::string& path);
  void work(std::string model_path, std::vector<PredictionJob> jobs);

  LabelSchema schema_;
  inference::PredictorOptions options_;
  bool write_files_ = false;
  std::atomic<bool> cancel_{false};
  std::function<void(int)> scan_done_hook_;
  QFuture<void> future_;
  std::mutex predictor_mutex_;
  std::shared_ptr<const inference::Predictor> predictor_;
  std::string predictor_path_;
};

}  // namespace lps
