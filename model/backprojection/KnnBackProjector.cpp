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

  std::vector<std::pair<float, int>> candidates(cells);  // (distance, cell)
  std::vector<uint32_t> voters(k);
  for (std::size_t i = 0; i < n; ++i) {
    const int pixel = image.pixelOfPoint(i);
    if (pixel < 0) continue;
    const int row = pixel / W, col = pixel % W;
    const float own = ranges[i];
    for (int dr = -half; dr <= half; ++dr) {
      for (int dc = -half; dc <= half; ++dc) {
        const int cell = (dr + half) * win + (dc + half);
        int r = row + dr, c = col + dc;
        if (options_.wrap_columns) c = (c + W) % W;
        float d = kInf;
        if (r >= 0 && r < H && c >= 0 && c < W) {
          const int q = r * W + c;
          if (dr == 0 && dc == 0) {
            d = 0.f;  // the centre uses the point's own range
          } else if (image.closestPoint(q) >= 0) {
            d = std::abs(image.range(q) - own);
          }
          d *= weights_[cell];
        }
        candidates[cell] = {d, cell};
      }
    }
    // Ties broken by cell index, so the result does not depend on the sort's internals.
    std::partial_sort(candidates.begin(), candidates.begin() + k, candidates.end());
    int voter_count = 0;
    for (int j = 0; j < k; ++j) {
      if (!(candidates[j].first <= cutoff)) continue;
      const int cell = candidates[j].second;
      const int r = row + cell / win - half;
      int c = col + cell % win - half;
      if (options_.wrap_columns) c = (c + W) % W;
      voters[voter_count++] = pixel_labels[r * W + c];
    }
    if (voter_count == 0) continue;
    std::sort(voters.begin(), voters.begin() + voter_count);
    uint32_t best = voters[0];
    int best_votes = 0;
    for (int j = 0; j < voter_count;) {
      int e = j;
      while (e < voter_count && voters[e] == voters[j]) ++e;
      if (e - j > best_votes) {  // strict: ties go to the smaller label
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
