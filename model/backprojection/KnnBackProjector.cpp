#include "model/backprojection/KnnBackProjector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

#include "model/core/VectorClones.h"

namespace lps {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// Pixel ranges (+inf where empty or outside) and labels with a border of window cells on every
// side, so that each window is `window` runs of contiguous cells and no loop tests bounds.
// Border columns hold the wrapped columns when the image wraps.
struct PaddedImage {
  int stride = 0;  // padded width
  int before = 0;  // border rows / columns before the image
  std::vector<float> range;
  std::vector<uint32_t> label;

  PaddedImage(const RangeImage& image, const std::vector<uint32_t>& pixel_labels, int window,
              bool wrap) {
    const int H = image.height(), W = image.width();
    before = window / 2;
    const int after = window - 1 - before;
    stride = W + before + after;
    const int rows = H + before + after;
    range.assign(static_cast<std::size_t>(rows) * stride, kInf);
    label.assign(range.size(), 0);
    for (int r = 0; r < H; ++r) {
      float* range_row = range.data() + static_cast<std::size_t>(r + before) * stride;
      uint32_t* label_row = label.data() + static_cast<std::size_t>(r + before) * stride;
      for (int pc = 0; pc < stride; ++pc) {
        int c = pc - before;
        if (wrap) c = (c + W) % W;
        if (c < 0 || c >= W) continue;
        const int p = image.pixelIndex(r, c);
        if (image.closestPoint(p) < 0) continue;
        range_row[pc] = image.range(p);
        label_row[pc] = pixel_labels[p];
      }
    }
  }
  std::size_t indexOf(int row, int col) const {
    return static_cast<std::size_t>(row) * stride + col;  // top-left cell of the pixel's window
  }
};

}  // namespace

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

namespace {

// One window cell for a block of pixels of one row: d = |range - own| * weight; cells within
// the cutoff vote, and note when their label is not the centre's. restrict lets the compiler
// vectorise without run-time overlap checks.
LPS_VECTOR_CLONES
void screenCell(const float* __restrict cell_range, const uint32_t* __restrict cell_label,
                const float* __restrict own, const uint32_t* __restrict centre_label, float weight,
                float cutoff, int count, int32_t* __restrict voters, int32_t* __restrict disagree) {
  for (int c = 0; c < count; ++c) {
    const float d = std::abs(cell_range[c] - own[c]) * weight;
    const int32_t votes = d <= cutoff;
    voters[c] += votes;
    disagree[c] |= votes & (cell_label[c] != centre_label[c]);
  }
}

// Votes for the points of a band of rows; one per thread, each with its own scratch.
class WindowVoter {
 public:
  WindowVoter(const RangeImage& image, const PaddedImage& padded, const std::vector<float>& weights,
              const KnnBackProjectionOptions& options, BackProjectedLabels& out)
      : image_(image),
        padded_(padded),
        weights_(weights),
        out_(out),
        cells_(options.window * options.window),
        centre_((options.window / 2) * options.window + options.window / 2),
        k_(std::min(options.k, cells_)),
        cutoff_(static_cast<float>(options.cutoff)),
        cell_offset_(cells_),
        cell_d_(cells_),
        best_d_(k_),
        best_label_(cells_) {
    for (int dr = 0; dr < options.window; ++dr) {
      for (int dc = 0; dc < options.window; ++dc) {
        cell_offset_[dr * options.window + dc] = dr * padded.stride + dc;
      }
    }
  }

  // The closest point of each pixel has the pixel's own range, so a block of pixels of one row
  // is screened together in loops over contiguous columns that vectorise: how many cells pass
  // the cutoff, and whether any of them has a label other than the centre's. Where all voters
  // agree, the vote is that label with min(voters, k) votes, as the full selection would give.
  void voteRows(int row_begin, int row_end) {
    const int W = image_.width();
    const auto& ranges = image_.pointRanges();
    for (int r = row_begin; r < row_end; ++r) {
      for (int c0 = 0; c0 < W; c0 += kBlock) {
        const int count = std::min(kBlock, W - c0);
        const std::size_t window0 = padded_.indexOf(r, c0);
        screenBlock(window0, count);
        for (int c = 0; c < count; ++c) {
          const int pixel = image_.pixelIndex(r, c0 + c);
          const int32_t* begin = image_.pointsAtBegin(pixel);
          const int32_t* end = image_.pointsAtEnd(pixel);
          if (begin == end) continue;
          if (voters_[c] > 0 && !disagree_[c]) {
            writeVote(*begin, centre_label_[c], std::min(voters_[c], k_));
          } else {
            voteOnWindow(*begin, window0 + c, own_[c]);
          }
          // Points hidden behind the closest one have ranges of their own.
          for (const int32_t* p = begin + 1; p < end; ++p) {
            voteOnWindow(*p, window0 + c, ranges[*p]);
          }
        }
      }
    }
  }

 private:
  static constexpr int kBlock = 256;

  void screenBlock(std::size_t window0, int count) {
    const float* centre_range = padded_.range.data() + window0 + cell_offset_[centre_];
    const uint32_t* centre_labels = padded_.label.data() + window0 + cell_offset_[centre_];
    for (int c = 0; c < count; ++c) {
      own_[c] = centre_range[c];
      centre_label_[c] = centre_labels[c];
      voters_[c] = 0;
      disagree_[c] = 0;
    }
    for (int j = 0; j < cells_; ++j) {
      screenCell(padded_.range.data() + window0 + cell_offset_[j],
                 padded_.label.data() + window0 + cell_offset_[j], own_, centre_label_, weights_[j],
                 cutoff_, count, voters_, disagree_);
    }
  }

  // One point against its window: the same screen as screenBlock, and for windows whose voters
  // disagree the exact k nearest (cells in index order, inserting only when strictly smaller
  // keeps ties in cell order; all of them when there are no more than k).
  void voteOnWindow(std::size_t point, std::size_t window_index, float own) {
    const float* window_range = padded_.range.data() + window_index;
    const uint32_t* window_label = padded_.label.data() + window_index;
    const std::ptrdiff_t* offset = cell_offset_.data();
    const float* weight = weights_.data();
    float* d = cell_d_.data();
    const int cells = cells_, k = k_;
    const float cutoff = cutoff_;
    const uint32_t centre_label = window_label[offset[centre_]];
    int32_t voters = 0, disagree = 0;
    for (int j = 0; j < cells; ++j) {
      d[j] = std::abs(window_range[offset[j]] - own) * weight[j];
    }
    d[centre_] = 0.f;
    for (int j = 0; j < cells; ++j) {
      const int32_t votes = d[j] <= cutoff;  // not for empty pixels (+inf) either
      voters += votes;
      disagree |= votes & (window_label[offset[j]] != centre_label);
    }
    if (voters == 0) return;
    if (!disagree) {
      writeVote(point, centre_label, std::min(voters, k));
      return;
    }
    uint32_t* label = best_label_.data();
    int kept = 0;
    if (voters <= k) {
      for (int j = 0; j < cells; ++j) {
        if (d[j] <= cutoff) label[kept++] = window_label[offset[j]];
      }
    } else {
      float* best_d = best_d_.data();
      for (int j = 0; j < cells; ++j) {
        const float dj = d[j];
        if (!(dj <= cutoff)) continue;
        if (kept == k && !(dj < best_d[k - 1])) continue;
        int i = kept < k ? kept++ : k - 1;
        for (; i > 0 && dj < best_d[i - 1]; --i) {
          best_d[i] = best_d[i - 1];
          label[i] = label[i - 1];
        }
        best_d[i] = dj;
        label[i] = window_label[offset[j]];
      }
    }
    vote(point, label, kept);
  }

  // Majority of labels[0, n), ties to the smaller label.
  void vote(std::size_t point, uint32_t* labels, int n) {
    std::sort(labels, labels + n);
    uint32_t best = labels[0];
    int best_votes = 0;
    for (int j = 0; j < n;) {
      int e = j;
      while (e < n && labels[e] == labels[j]) ++e;
      if (e - j > best_votes) {
        best_votes = e - j;
        best = labels[j];
      }
      j = e;
    }
    writeVote(point, best, best_votes);
  }

  void writeVote(std::size_t point, uint32_t label, int votes) {
    out_.labels[point] = label;
    out_.vote_share[point] = static_cast<float>(votes) / static_cast<float>(k_);
  }

  const RangeImage& image_;
  const PaddedImage& padded_;
  const std::vector<float>& weights_;
  BackProjectedLabels& out_;
  const int cells_, centre_, k_;
  const float cutoff_;
  std::vector<std::ptrdiff_t> cell_offset_;
  std::vector<float> cell_d_;
  std::vector<float> best_d_;
  std::vector<uint32_t> best_label_;  // voters' labels, up to one per cell
  float own_[kBlock];
  uint32_t centre_label_[kBlock];
  int32_t voters_[kBlock], disagree_[kBlock];
};

}  // namespace

BackProjectedLabels KnnBackProjector::project(const RangeImage& image,
                                              const std::vector<uint32_t>& pixel_labels) const {
  const int H = image.height(), W = image.width();
  const std::size_t n = image.pointCount();
  BackProjectedLabels out;
  out.labels.assign(n, 0);
  out.vote_share.assign(n, 0.f);
  if (options_.k < 1 || options_.window < 1 || H == 0 || W == 0) return out;
  const PaddedImage padded(image, pixel_labels, options_.window, options_.wrap_columns);
  // Every point is written by the band of its pixel's row only, so bands need no locking.
  const int bands = std::clamp(options_.threads, 1, H);
  std::vector<std::thread> workers;
  for (int b = 1; b < bands; ++b) {
    workers.emplace_back([&, b] {
      WindowVoter(image, padded, weights_, options_, out)
          .voteRows(H * b / bands, H * (b + 1) / bands);
    });
  }
  WindowVoter(image, padded, weights_, options_, out).voteRows(0, H / bands);
  for (auto& w : workers) w.join();
  return out;
}

}  // namespace lps
