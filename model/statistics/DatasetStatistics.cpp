#include "model/statistics/DatasetStatistics.h"

#include <algorithm>

#include "model/core/Ratio.h"

namespace lps {

DatasetStatisticsAccumulator::ClassAccumulator::ClassAccumulator(const StatisticsOptions& o)
    : range(0.0, o.range_max, o.range_bin),
      remission(o.remission_min, o.remission_max, o.remission_bin),
      height(o.height_min, o.height_max, o.height_bin) {}

DatasetStatisticsAccumulator::DatasetStatisticsAccumulator(const LabelSchema& schema,
                                                           const StatisticsOptions& options)
    : schema_(schema),
      options_(options),
      classes_(static_cast<std::size_t>(std::max(1, schema.numLearningClasses())),
               ClassAccumulator(options)) {}

Status DatasetStatisticsAccumulator::addScan(const Scan& scan, const PanopticLabels& labels) {
  if (labels.size() != scan.size()) {
    return badInput(scan.source_path + ": " + std::to_string(scan.size()) + " points but " +
                    std::to_string(labels.size()) + " labels");
  }
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const LidarPoint& p = scan.points[i];
    int c = schema_.toLearning(labels.semantic(i));
    if (c < 0 || c >= static_cast<int>(classes_.size())) {
      ++unknown_labels_;
      c = 0;
    }
    ClassAccumulator& acc = classes_[c];
    ++acc.points;
    if (p.intensity == 0.0f) ++zero_remission_;
    if (!p.isFinite()) {
      ++non_finite_;
      continue;
    }
    acc.range.add(p.range());
    acc.remission.add(p.intensity);
    acc.height.add(p.z);
  }
  points_ += scan.size();
  points_per_scan_.push_back(scan.size());
  addInstances(labels);
  addRowReturns(scan);
  return Status::ok();
}

void DatasetStatisticsAccumulator::addInstances(const PanopticLabels& labels) {
  // (learning class, instance id) of every thing point with an instance, sorted to count runs.
  std::vector<std::uint64_t> keys;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const int c = schema_.toLearning(labels.semantic(i));
    if (labels.instance(i) == 0 || !schema_.isThing(c)) continue;
    keys.push_back((static_cast<std::uint64_t>(c) << 32) | labels.instance(i));
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::uint64_t> in_scan(classes_.size(), 0);
  for (std::size_t begin = 0; begin < keys.size();) {
    std::size_t end = begin;
    while (end < keys.size() && keys[end] == keys[begin]) ++end;
    const auto c = static_cast<std::size_t>(keys[begin] >> 32);
    classes_[c].points_per_instance.push_back(static_cast<double>(end - begin));
    ++in_scan[c];
    begin = end;
  }
  for (std::size_t c = 0; c < classes_.size(); ++c) {
    if (schema_.isThing(static_cast<int>(c))) {
      classes_[c].instances_per_scan.push_back(static_cast<double>(in_scan[c]));
    }
  }
}

void DatasetStatisticsAccumulator::addRowReturns(const Scan& scan) {
  const PixelAssignment a = assignPixels(scan, options_.projection);
  columns_ = a.width;
  if (static_cast<int>(row_pixels_.size()) < a.height) row_pixels_.resize(a.height, 0);
  occupied_.assign(static_cast<std::size_t>(a.height) * a.width, 0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a.hasPixel(i)) continue;
    char& pixel = occupied_[static_cast<std::size_t>(a.row[i]) * a.width + a.column[i]];
    if (!pixel) ++row_pixels_[a.row[i]];
    pixel = 1;
  }
}

DatasetStatistics DatasetStatisticsAccumulator::finish() const {
  DatasetStatistics s;
  s.scans = points_per_scan_.size();
  s.points = points_;
  s.points_per_scan =
      describeValues(std::vector<double>(points_per_scan_.begin(), points_per_scan_.end()));
  s.zero_remission_share = ratioOrZero(zero_remission_, points_);
  s.non_finite_points = non_finite_;
  s.unknown_label_points = unknown_labels_;
  s.rows = static_cast<int>(row_pixels_.size());
  s.columns = columns_;
  s.measured_with = options_;
  const double possible = static_cast<double>(s.scans) * columns_;  // pixels of one row
  for (std::uint64_t pixels : row_pixels_)
    s.row_return_rate.push_back(ratioOrZero(pixels, possible));
  for (std::size_t c = 0; c < classes_.size(); ++c) {
    const ClassAccumulator& acc = classes_[c];
    ClassStatistics cs;
    cs.learning_id = static_cast<int>(c);
    cs.name = schema_.learningName(cs.learning_id);
    cs.thing = schema_.isThing(cs.learning_id);
    cs.points = acc.points;
    cs.share = ratioOrZero(acc.points, points_);
    cs.range = acc.range.describe();
    cs.remission = acc.remission.describe();
    cs.height = acc.height.describe();
    s.clamped_values += acc.range.clamped() + acc.remission.clamped() + acc.height.clamped();
    if (cs.thing) {
      cs.instances = acc.points_per_instance.size();
      cs.instances_per_scan = describeValues(acc.instances_per_scan);
      cs.points_per_instance = describeValues(acc.points_per_instance);
    }
    s.classes.push_back(std::move(cs));
  }
  return s;
}

}  // namespace lps
