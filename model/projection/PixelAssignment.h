#pragma once
// Where each point of a scan falls in a range image: row and column, or none.

#include <cstdint>
#include <string>
#include <vector>

namespace lps {

struct PixelAssignment {
  int height = 0;
  int width = 0;
  std::vector<int32_t> row;     // -1: no pixel (non-finite point, or outside the image)
  std::vector<int32_t> column;  // -1 together with row
  int rows_found = 0;           // rows the method found in the data (unfolding, rings)
  std::vector<std::string> warnings;

  std::size_t size() const { return row.size(); }
  bool hasPixel(std::size_t i) const { return row[i] >= 0; }
};

// Column of the REFERENCE.md formula: u = floor(0.5 * (1 - phi / pi) * W), clamped to [0, W-1].
int columnOfYaw(double phi, int width);

}  // namespace lps
