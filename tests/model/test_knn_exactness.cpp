// KnnBackProjector's screened, padded-window version gives bit for bit what the first, one point
// at a time implementation gave, on the real scans and with labels that disagree everywhere.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <utility>

#include "model/backprojection/KnnBackProjector.h"
#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/projection/ScanProjector.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

// The first implementation, kept as the reference: per point, walk the window cells in order
// with bounds and wrap tests, keep the k smallest in a sorted array, sort the voters, vote.
BackProjectedLabels referenceProject(const RangeImage& image, const std::vector<uint32_t>& labels,
                                     const KnnBackProjectionOptions& o,
                                     const std::vector<float>& weights) {
  const int H = image.height(), W = image.width();
  const int win = o.window, half = win / 2, k = std::min(o.k, win * win);
  const float cutoff = static_cast<float>(o.cutoff);
  const float inf = std::numeric_limits<float>::infinity();
  BackProjectedLabels out;
  out.labels.assign(image.pointCount(), 0);
  out.vote_share.assign(image.pointCount(), 0.f);
  std::vector<float> pixel_range(image.pixelCount());
  for (int p = 0; p < image.pixelCount(); ++p) {
    pixel_range[p] = image.closestPoint(p) >= 0 ? image.range(p) : inf;
  }
  std::vector<float> best_d(k + 1);
  std::vector<int> best_pixel(k + 1);
  for (std::size_t i = 0; i < image.pointCount(); ++i) {
    const int pixel = image.pixelOfPoint(i);
    if (pixel < 0) continue;
    const int row = pixel / W, col = pixel % W;
    const float own = image.pointRanges()[i];
    int kept = 0;
    for (int dr = 0; dr < win; ++dr) {
      const int r = row + dr - half;
      if (r < 0 || r >= H) continue;
      for (int dc = 0; dc < win; ++dc) {
        int c = col + dc - half;
        if (o.wrap_columns) c = (c + W) % W;
        if (c < 0 || c >= W) continue;
        const int q = r * W + c;
        const float d = (dr == half && dc == half)
                            ? 0.f
                            : std::abs(pixel_range[q] - own) * weights[dr * win + dc];
        if (!(d <= cutoff)) continue;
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
    std::vector<uint32_t> voters;
    for (int j = 0; j < kept; ++j) voters.push_back(labels[best_pixel[j]]);
    std::sort(voters.begin(), voters.end());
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

void expectBitIdentical(const BackProjectedLabels& got, const BackProjectedLabels& want,
                        const std::string& what) {
  ASSERT_EQ(got.labels.size(), want.labels.size()) << what;
  for (std::size_t i = 0; i < want.labels.size(); ++i) {
    ASSERT_EQ(got.labels[i], want.labels[i]) << what << " point " << i;
    ASSERT_EQ(std::memcmp(&got.vote_share[i], &want.vote_share[i], sizeof(float)), 0)
        << what << " point " << i;
  }
}

TEST(KnnBackProjector, RealScansGiveBitForBitTheFirstImplementationsVotes) {
  LPS_REQUIRE_SHARED_DATA();
  std::mt19937 rng(11);
  for (const char* frame : {"000000", "000001", "000002"}) {
    const std::string base = "semantickitti/sequences/00/";
    auto scan = readKittiBin(test::sharedData(base + "velodyne/" + frame + ".bin"));
    ASSERT_TRUE(scan) << scan.message();
    auto gt = readLabelFile(test::sharedData(base + "labels/" + frame + ".label"), scan->size());
    ASSERT_TRUE(gt) << gt.message();
    const ProjectedScan projected = projectScan(*scan, ProjectionConfig());
    const RangeImage& img = projected.image;
    // Ground truth (mostly agreeing neighbours) and random labels (disagreement everywhere).
    const std::vector<uint32_t> gt_pixels = img.pixelLabels(gt->values());
    std::vector<uint32_t> noisy_pixels(gt_pixels.size());
    std::uniform_int_distribution<uint32_t> label(0, 3);
    for (auto& l : noisy_pixels) l = label(rng);
    const KnnBackProjectionOptions options[] = {
        KnnBackProjectionOptions(),
        KnnBackProjectionOptions().wrapColumns(false),
        KnnBackProjectionOptions().setK(1),
        KnnBackProjectionOptions().setK(9).setSigma(1.0),
        KnnBackProjectionOptions().setWindow(3).setK(3).setCutoff(0.3),
        KnnBackProjectionOptions().setWindow(7).setK(7).setCutoff(2.0),
        KnnBackProjectionOptions().setWindow(4).setK(5),  // even window: centre off the middle
        KnnBackProjectionOptions().setThreads(3),         // bands of rows in parallel
    };
    for (const auto& o : options) {
      const KnnBackProjector projector(o);
      for (const std::vector<uint32_t>* pixel_labels : {&gt_pixels, &std::as_const(noisy_pixels)}) {
        const std::string what =
            std::string(frame) + " window " + std::to_string(o.window) + " k " +
            std::to_string(o.k) + " wrap " + std::to_string(o.wrap_columns) + " threads " +
            std::to_string(o.threads) + (pixel_labels == &gt_pixels ? " gt" : " noisy");
        expectBitIdentical(projector.project(img, *pixel_labels),
                           referenceProject(img, *pixel_labels, o, projector.windowWeights()),
                           what);
      }
    }
  }
}

TEST(KnnBackProjector, SmallImagesNarrowerThanTheWindowMatchTheFirstImplementation) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> range(2.f, 4.f);
  for (int width : {1, 2, 3, 6}) {
    Scan scan;
    PixelAssignment a;
    a.height = 3;
    a.width = width;
    for (int i = 0; i < 40; ++i) {
      scan.points.push_back(LidarPoint{range(rng), 0.f, 0.f, 0.f});
      a.row.push_back(i % 3);
      a.column.push_back((i / 3) % width);
    }
    const RangeImage img = RangeImage::build(scan, a);
    std::vector<uint32_t> labels(img.pixelCount());
    for (auto& l : labels) l = rng() % 3;
    for (bool wrap : {false, true}) {
      const auto o = KnnBackProjectionOptions().setCutoff(0.7).wrapColumns(wrap);
      const KnnBackProjector projector(o);
      expectBitIdentical(projector.project(img, labels),
                         referenceProject(img, labels, o, projector.windowWeights()),
                         "width " + std::to_string(width));
    }
  }
}

}  // namespace
}  // namespace lps
