#include "widgets/prelabel/PredictionRun.h"

#include <QMetaType>
#include <QThread>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <chrono>

#include "inference/TorchThreads.h"
#include "model/jobs/OrderedPipeline.h"
#include "model/prelabel/PredictionFiles.h"

namespace lps {

PredictionRun::PredictionRun(LabelSchema schema, QObject* parent)
    : QObject(parent), schema_(std::move(schema)) {
  qRegisterMetaType<lps::ScanPredictionPtr>("lps::ScanPredictionPtr");
  // Half the cores: the UI and the scan loader keep the rest.
  options_.setThreads(std::max(1, QThread::idealThreadCount() / 2));
}

PredictionRun::~PredictionRun() {
  cancel();
  waitForFinished();
}

void PredictionRun::setPredictorOptions(const inference::PredictorOptions& options) {
  std::lock_guard<std::mutex> lock(predictor_mutex_);
  options_ = options;
  predictor_.reset();  // the next run loads the model with the new options
}

bool PredictionRun::isRunning() const { return future_.isRunning(); }

void PredictionRun::cancel() { cancel_ = true; }

void PredictionRun::waitForFinished() { future_.waitForFinished(); }

bool PredictionRun::start(const QString& model_path, std::vector<PredictionJob> jobs) {
  if (isRunning() || jobs.empty()) return false;
  cancel_ = false;
  future_ =
      QtConcurrent::run([this, path = model_path.toStdString(), jobs = std::move(jobs)]() mutable {
        work(std::move(path), std::move(jobs));
      });
  return true;
}

Result<std::shared_ptr<const inference::Predictor>> PredictionRun::predictorFor(
    const std::string& path) {
  std::lock_guard<std::mutex> lock(predictor_mutex_);
  if (predictor_ && predictor_path_ == path) return predictor_;
  Result<inference::Predictor> loaded = inference::Predictor::load(path, schema_, options_);
  if (!loaded) return loaded.error();
  predictor_ = std::make_shared<const inference::Predictor>(std::move(loaded.value()));
  predictor_path_ = path;
  return predictor_;
}

void PredictionRun::work(std::string model_path, std::vector<PredictionJob> jobs) {
  using Clock = std::chrono::steady_clock;
  const int total = static_cast<int>(jobs.size());
  emit progress(0, total, -1.0);
  auto predictor = predictorFor(model_path);
  if (!predictor) {
    emit finished(false, QString::fromStdString(predictor.message()));
    return;
  }
  // A sequence keeps one scan in flight per thread; the files and signals still come in job
  // order (runOrderedPipeline), so what the UI sees is as with one scan at a time.
  const inference::PredictionThreads split =
      inference::splitPredictionThreads(options_.threads, jobs.size());
  inference::useIntraOpThreads(split.intra_op);
  const Clock::time_point begin = Clock::now();
  const auto produce = [&](std::size_t i) -> Result<std::shared_ptr<ScanPrediction>> {
    const PredictionJob& job = jobs[i];
    std::shared_ptr<const Scan> scan = job.scan;
    if (!scan) {
      Result<Scan> read = SemanticKittiDataset::loadScan(job.entry);
      if (!read) return read.error();
      scan = std::make_shared<const Scan>(std::move(read.value()));
    }
    Result<inference::Prediction> predicted = predictor.value()->predict(*scan);
    if (!predicted) return badInput(job.entry.scan_path + ": " + predicted.message());
    auto result = std::make_shared<ScanPrediction>();
    result->labels = std::move(predicted->labels);
    result->confidence = std::move(predicted->confidence);
    result->vote_share = std::move(predicted->vote_share);
    return result;
  };
  const auto consume = [&](std::size_t i, std::shared_ptr<ScanPrediction>&& result) -> Status {
    const PredictionJob& job = jobs[i];
    if (write_files_) {
      if (Status written = writePredictionFiles(job.entry, *result); !written) return written;
    }
    emit scanPredicted(job.index, std::move(result));
    const int done = static_cast<int>(i) + 1;
    const double elapsed = std::chrono::duration<double>(Clock::now() - begin).count();
    emit progress(done, total, elapsed / done * (total - done));
    if (scan_done_hook_) scan_done_hook_(done);
    return Status::ok();
  };
  auto end = runOrderedPipeline<std::shared_ptr<ScanPrediction>>(
      jobs.size(), produce, consume,
      OrderedPipelineOptions().setWorkers(split.scans_in_flight).setCancelled([this] {
        return cancel_.load();
      }));
  if (!end) {
    emit finished(false, QString::fromStdString(end.message()));
    return;
  }
  emit finished(end->cancelled, QString());
}

}  // namespace lps
