#pragma once
// What `lps stats` measures in a labelled dataset, real or simulated, with one set of
// definitions for both, so that the two can be compared figure by figure:
// - per learning class (the schema's learning_map, so moving-car counts as car; raw ids the map
//   does not know count as class 0): share of all points, and range sqrt(x^2+y^2+z^2), remission
//   and height (z in the scan frame, i.e. above the sensor) of its finite points;
// - per thing class: instances per scan (distinct instance ids > 0 of the class in a scan, every
//   scan counted, also those without one) and points per instance;
// - per row of the range image the network sees (64 x 2048 scan unfolding for KITTI scans): the
//   return rate, the share of the row's pixels that hold at least one point;
// - scans, points per scan and the share of points whose remission is exactly 0.
// Point figures stream through QuantileHistograms (bins below); per-scan and per-instance figures
// are exact.

#include <cstdint>
#include <string>
#include <vector>

#include "model/core/ChainedSetter.h"
#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"
#include "model/core/Scan.h"
#include "model/projection/ScanProjector.h"
#include "model/schema/LabelSchema.h"
#include "model/statistics/Distribution.h"
#include "model/statistics/QuantileHistogram.h"

namespace lps {

// Histogram extents and bin widths of the point figures; quantile error is half a bin.
struct StatisticsOptions {
  double range_max = 250.0;  // m; KITTI's HDL-64E reaches about 120 m
  double range_bin = 0.01;
  double height_min = -30.0;  // m
  double height_max = 30.0;
  double height_bin = 0.01;
  double remission_min = 0.0;  // KITTI remission is 0..1
  double remission_max = 1.0;
  double remission_bin = 0.001;
  ProjectionConfig projection;  // the network's default: unfolding 64 x 2048 for KITTI scans
  LPS_SETTER(rangeBin, range_bin)
  LPS_SETTER(heightBin, height_bin)
  LPS_SETTER(remissionBin, remission_bin)
  LPS_SETTER(setProjection, projection)
};

struct ClassStatistics {
  int learning_id = 0;
  std::string name;
  bool thing = false;
  std::uint64_t points = 0;
  double share = 0.0;  // of all points of the dataset
  Distribution range;
  Distribution remission;
  Distribution height;
  // Thing classes only (count 0 otherwise).
  std::uint64_t instances = 0;
  Distribution instances_per_scan;
  Distribution points_per_instance;
};

struct DatasetStatistics {
  std::string dataset;  // where it was read from (a label, not parsed)
  std::vector<std::string> sequences;
  std::uint64_t scans = 0;
  std::uint64_t points = 0;
  Distribution points_per_scan;
  double zero_remission_share = 0.0;
  std::uint64_t non_finite_points = 0;     // counted in shares, left out of point figures
  std::uint64_t unknown_label_points = 0;  // raw ids outside the learning_map (counted as 0)
  std::uint64_t clamped_values = 0;        // point figures outside the histogram extents
  int rows = 0;
  int columns = 0;
  std::vector<double> row_return_rate;   // one per row, top row first
  std::vector<ClassStatistics> classes;  // index = learning id
  StatisticsOptions measured_with;       // histogram bins behind the quantiles
};

// Adds scans one at a time; memory does not grow with the number of points.
class DatasetStatisticsAccumulator {
 public:
  explicit DatasetStatisticsAccumulator(const LabelSchema& schema,
                                        const StatisticsOptions& options = {});

  // Bad input when the labels do not have one value per point.
  Status addScan(const Scan& scan, const PanopticLabels& labels);
  DatasetStatistics finish() const;

 private:
  struct ClassAccumulator {
    explicit ClassAccumulator(const StatisticsOptions& o);
    QuantileHistogram range, remission, height;
    std::uint64_t points = 0;
    std::vector<double> instances_per_scan;
    std::vector<double> points_per_instance;
  };
  void addRowReturns(const Scan& scan);
  void addInstances(const PanopticLabels& labels);

  const LabelSchema& schema_;
  StatisticsOptions options_;
  std::vector<ClassAccumulator> classes_;
  std::vector<std::uint64_t> points_per_scan_;
  std::uint64_t points_ = 0;
  std::uint64_t zero_remission_ = 0;
  std::uint64_t non_finite_ = 0;
  std::uint64_t unknown_labels_ = 0;
  int columns_ = 0;
  std::vector<std::uint64_t> row_pixels_;  // occupied pixels per row, summed over scans
  std::vector<char> occupied_;             // scratch: one scan's pixels
};

}  // namespace lps
