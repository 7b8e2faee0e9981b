#include "model/backprojection/KnnBackProjector.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lps {

KnnBackProjector::KnnBackProjector(KnnBackProjectionOptions options) : options_(options) {
  const int w = options_.window;
  const double mean = (w - 1) / 2.0;
  const double var = options_.sigma * options_.sigma;
  std::vector<double> g(w * w);
  double sum = 0.0;
  for (int r = 0; r < w; ++r) {
    for (int c = 0; c < w; ++c) {
      g[r * w + c] = std::exp(-((r - mean) * (r - mean) + (c - mean) * (c - mean)) / (2.0 * var));
      sum += g[r * w + c];
    }
  }
  weights_.resize(w * w);
  for (int i = 0; i < w * w; ++i) weights_[i] = static_cast<float>(1.0 - g[i] / sum);
}

BackProjectedLabels KnnBackProjector::project(const RangeImage& image,
                                              const std::vector<uint32_t>& pixel_labels) const {
  const int H = image.height(), W = image.width();
  const int win = options_.window, half = win / 2, cells = win * win;
  const int k = std::min(options_.k, cells);
  const float cutoff = static_cast<float>(options_.cutoff);
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const std::size_t n = image.pointCount();
  BackProjectedLabels out;
  out.labels.assign(n, 0);
  out.vote_share.assign(n, 0.f);
  const auto& ranges = image.pointRanges();

  // Range per pixel with +inf where empty, so the inner loop needs no occupancy test.
  std::vector<float> pixel_range(image.pixelCount());
  for (int p = 0; p < image.pixelCount(); ++p) {
    pixel_range[p] = image.closestPoint(p) >= 0 ? image.range(p) : kInf;
  }
  std::vector<int> column_of(win);
  std::vector<float> best_d(k + 1);
  std::vector<int> best_pixel(k + 1);
  std::vector<uint32_t> voters(k);
  for (std::size_t i = 0; i < n; ++i) {
    const int pixel = image.pixelOfPoint(i);
    if (pixel < 0) continue;
    const int row = pixel / W, col = pixel % W;
    const float own = ranges[i];
    for (int dc = 0; dc < win; ++dc) {
      int c = col + dc - half;
      if (options_.wrap_columns) c = (c + W) % W;
      column_of[dc] = (c >= 0 && c < W) ? c : -1;
    }
    // Keep the k smallest (distance, cell) in a sorted array; cells arrive in index order,
    // so inserting only when strictly smaller keeps ties in cell order.
    int kept = 0;
    for (int dr = 0; dr < win; ++dr) {
      const int r = row + dr - half;
      if (r < 0 || r >= H) continue;
      for (int dc = 0; dc < win; ++dc) {
        const int c = column_of[dc];
        if (c < 0) continue;
        const int q = r * W + c;
        const float d = (dr == half && dc == half) ? 0.f
                                                   : std::abs(pixel_range[q] - own) *
                                                         weights_[dr * win + dc];
        if (!(d <= cutoff)) continue;  // cannot vote: skip early (also empty pixels)
        if (kept == k && !(d < best_d[k - 1])) continue;
        int j = kept < k ? kept++ : k - 1;
        while (j > 0 && d < best_d[j - 1]) {
          best_d[j] = best_d[j - 1];
          best_pixel[j] = best_pixel[j - 1];
          --j;
        }
        best_d[j] = d;
        best_pixel[j] = q;
      }
    }
    if (kept == 0) continue;
    // Majority vote, ties to the smaller label.
    for (int j = 0; j < kept; ++j) voters[j] = pixel_labels[best_pixel[j]];
    std::sort(voters.begin(), voters.begin() + kept);
    uint32_t best = voters[0];
    int best_votes = 0;
    for (int j = 0; j < kept;) {
      int e = j;
      while (e < kept && voters[e] == voters[j]) ++e;
      if (e - j > best_votes) {
        best_votes = e - j;
        best = voters[j];
      }
      j = e;
    }
    out.labels[i] = best;
    out.vote_share[i] = static_cast<float>(best_votes) / static_cast<float>(k);
  }
  return out;
}

}  // namespace lps
