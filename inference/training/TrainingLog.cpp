#include "inference/training/TrainingLog.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "model/io/AtomicFile.h"

namespace lps::inference {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  return out;
}

const std::vector<std::string> kFixed = {"step", "learning_rate", "seconds", "validation_pq",
                                         "validation_miou"};

}  // namespace

TrainingLog::TrainingLog(std::string csv_path, std::string png_path)
    : csv_path_(std::move(csv_path)), png_path_(std::move(png_path)) {}

Status TrainingLog::loadExisting() {
  std::ifstream in(csv_path_);
  if (!in) return Status::ok();
  std::string line;
  if (!std::getline(in, line)) return Status::ok();
  const auto header = splitCsv(line);
  if (header.size() < kFixed.size()) return badInput(csv_path_ + ": not a training log");
  loss_names_.assign(header.begin() + kFixed.size(), header.end());
  while (std::getline(in, line)) {
    const auto cells = splitCsv(line);
    if (cells.size() != header.size()) continue;
    TrainingLogRow row;
    row.step = std::stoll(cells[0]);
    row.learning_rate = std::stod(cells[1]);
    row.seconds = std::stod(cells[2]);
    row.validation_pq = std::stod(cells[3]);
    row.validation_miou = std::stod(cells[4]);
    for (std::size_t i = 0; i < loss_names_.size(); ++i) {
      row.losses[loss_names_[i]] = std::stod(cells[kFixed.size() + i]);
    }
    rows_.push_back(row);
  }
  return Status::ok();
}

Status TrainingLog::append(const TrainingLogRow& row) {
  // Rows from a resumed run replace what an interrupted run logged at the same steps.
  while (!rows_.empty() && rows_.back().step >= row.step) rows_.pop_back();
  for (const auto& [name, value] : row.losses) {
    if (std::find(loss_names_.begin(), loss_names_.end(), name) == loss_names_.end()) {
      loss_names_.push_back(name);
    }
  }
  rows_.push_back(row);
  Status csv = writeCsv();
  if (!csv) return csv;
  return writePlot();
}

Status TrainingLog::writeCsv() const {
  std::ostringstream out;
  out.precision(8);
  for (std::size_t i = 0; i < kFixed.size(); ++i) out << (i ? "," : "") << kFixed[i];
  for (const auto& n : loss_names_) out << "," << n;
  out << "\n";
  for (const auto& r : rows_) {
    out << r.step << "," << r.learning_rate << "," << r.seconds << "," << r.validation_pq << ","
        << r.validation_miou;
    for (const auto& n : loss_names_) {
      auto it = r.losses.find(n);
      out << "," << (it == r.losses.end() ? 0.0 : it->second);
    }
    out << "\n";
  }
  const std::string text = out.str();
  return writeFileAtomically(csv_path_, text.data(), text.size());
}

Status TrainingLog::writePlot() const {
  if (png_path_.empty() || rows_.empty()) return Status::ok();
  const int W = 900, H = 600, margin = 50, panel = (H - 3 * margin) / 2;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  const double max_step = std::max<double>(1.0, rows_.back().step);
  auto x_of = [&](double step) {
    return margin + static_cast<int>((W - 2 * margin) * step / max_step);
  };
  // Top panel: total loss (log scale).
  double lo = 1e30, hi = -1e30;
  for (const auto& r : rows_) {
    auto it = r.losses.find("total");
    if (it == r.losses.end() || !(it->second > 0)) continue;
    lo = std::min(lo, std::log10(it->second));
    hi = std::max(hi, std::log10(it->second));
  }
  if (hi < lo) lo = hi = 0;
  if (hi - lo < 1e-6) hi = lo + 1;
  cv::rectangle(img, {margin, margin}, {W - margin, margin + panel}, cv::Scalar(0, 0, 0));
  cv::putText(img, "total loss (log10)", {margin + 5, margin + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(0, 0, 0));
  cv::Point previous(-1, -1);
  for (const auto& r : rows_) {
    auto it = r.losses.find("total");
    if (it == r.losses.end() || !(it->second > 0)) continue;
    const int y =
        margin + panel - static_cast<int>(panel * (std::log10(it->second) - lo) / (hi - lo));
    const cv::Point p(x_of(r.step), y);
    if (previous.x >= 0) cv::line(img, previous, p, cv::Scalar(200, 80, 0), 1, cv::LINE_AA);
    previous = p;
  }
  // Bottom panel: validation PQ (red) and mIoU (green), 0..1.
  const int top = 2 * margin + panel;
  cv::rectangle(img, {margin, top}, {W - margin, top + panel}, cv::Scalar(0, 0, 0));
  cv::putText(img, "validation PQ (red), mIoU (green)", {margin + 5, top + 18},
              cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0));
  cv::Point last_pq(-1, -1), last_miou(-1, -1);
  for (const auto& r : rows_) {
    if (r.validation_pq < 0) continue;
    const cv::Point pq(x_of(r.step), top + panel - static_cast<int>(panel * r.validation_pq));
    const cv::Point miou(x_of(r.step), top + panel - static_cast<int>(panel * r.validation_miou));
    if (last_pq.x >= 0) {
      cv::line(img, last_pq, pq, cv::Scalar(0, 0, 220), 2, cv::LINE_AA);
      cv::line(img, last_miou, miou, cv::Scalar(0, 160, 0), 2, cv::LINE_AA);
    }
    cv::circle(img, pq, 3, cv::Scalar(0, 0, 220), cv::FILLED);
    cv::circle(img, miou, 3, cv::Scalar(0, 160, 0), cv::FILLED);
    last_pq = pq;
    last_miou = miou;
  }
  cv::putText(img, "step " + std::to_string(rows_.back().step), {W - margin - 120, H - 15},
              cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0));
  std::vector<uchar> png;
  if (!cv::imencode(".png", img, png))
    return internalError("PNG encoding of the training plot failed");
  return writeFileAtomically(png_path_, png.data(), png.size());
}

}  // namespace lps::inference
