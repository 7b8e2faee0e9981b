#pragma once
// Which point lies on the next beam up or down at the same bearing: the scan's beam image (rows
// from the laser index where the file has one, else from KITTI's file order, one laser's turn
// after the other), its rows ordered by elevation so that "up" does not depend on how the file or
// the sensor numbers its lasers. Shared by the ground's steps that look along the beams.

#include <cstdint>
#include <vector>

#include "model/core/Scan.h"

namespace lps {

struct BeamNeighboursOptions {
  int image_width = 2048;  // columns (KITTI's HDL-64 fires about 2,000 times per turn)
  int expected_rows = 64;  // rows of an unfolded scan without laser indices
  int min_rows = 16;       // fewer beams found (or more than expected_rows): no beams
};

class BeamNeighbours {
 public:
  explicit BeamNeighbours(const Scan& scan, const BeamNeighboursOptions& options = {});

  // False where the file order holds no beams; then every look-up finds nothing.
  bool valid() const { return !order_.empty(); }
  // Image rows with points, highest beam first.
  const std::vector<int>& rowsTopDown() const { return order_; }
  // Points of an image row, in file order.
  const std::vector<int32_t>& pointsInRow(int row) const { return points_in_row_[row]; }
  // The point of the beam `step` rows up (-1) or down (+1) from point i, `column_offset` columns
  // to the side; -1 when there is none.
  int32_t neighbour(int32_t i, int step, int column_offset) const;

 private:
  int width_ = 0;
  std::vector<int32_t> row_, column_;     // per point, -1 without a pixel
  std::vector<int32_t> pixel_;            // rows x width, the (last) point there or -1
  std::vector<int> order_, rank_of_row_;  // rank_of_row_: index in order_, -1 for empty rows
  std::vector<std::vector<int32_t>> points_in_row_;
};

float horizontalRange(const LidarPoint& p);

}  // namespace lps
