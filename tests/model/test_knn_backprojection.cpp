#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <optional>
#include <random>

#include "model/backprojection/KnnBackProjector.h"
#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/projection/ScanProjector.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

// Straightforward re-statement of RangeNet++'s KNN.py for one point, written without the
// projector's data layout: collect all window cells, sort, take k, drop far ones, count votes.
uint32_t bruteForceVote(const RangeImage& img, const std::vector<uint32_t>& pixel_labels,
                        std::size_t point, const KnnBackProjectionOptions& o) {
  const int W = img.width(), H = img.height(), half = o.window / 2;
  const int pixel = img.pixelOfPoint(point);
  const int row = pixel / W, col = pixel % W;
  double gsum = 0;
  std::vector<double> g;
  for (int dr = -half; dr <= half; ++dr)
    for (int dc = -half; dc <= half; ++dc) {
      g.push_back(std::exp(-(dr * dr + dc * dc) / (2 * o.sigma * o.sigma)));
      gsum += g.back();
    }
  struct Cand {
    float d;
    int cell;
    uint32_t label;
  };
  std::vector<Cand> cands;
  int cell = 0;
  for (int dr = -half; dr <= half; ++dr)
    for (int dc = -half; dc <= half; ++dc, ++cell) {
      int r = row + dr, c = col + dc;
      if (o.wrap_columns) c = ((c % W) + W) % W;
      float d = std::numeric_limits<float>::infinity();
      uint32_t label = 0;
      if (r >= 0 && r < H && c >= 0 && c < W) {
        const int q = r * W + c;
        label = pixel_labels[q];
        if (dr == 0 && dc == 0)
          d = 0;
        else if (img.closestPoint(q) >= 0)
          d = std::abs(img.range(q) - img.pointRanges()[point]);
        d *= static_cast<float>(1.0 - g[cell] / gsum);
      }
      cands.push_back({d, cell, label});
    }
  std::sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) {
    return a.d < b.d || (a.d == b.d && a.cell < b.cell);
  });
  std::map<uint32_t, int> votes;
  for (int j = 0; j < o.k; ++j) {
    if (cands[j].d <= o.cutoff) ++votes[cands[j].label];
  }
  uint32_t best = 0;
  int best_votes = 0;
  for (const auto& [label, n] : votes) {
    if (n > best_votes) {
      best = label;
      best_votes = n;
    }
  }
  return best;
}

TEST(KnnBackProjector, WindowWeightsAreOneMinusNormalisedGaussian) {
  const KnnBackProjector p(KnnBackProjectionOptions().setWindow(3).setSigma(1.0));
  const double e1 = std::exp(-0.5), e2 = std::exp(-1.0);
  const double sum = 1 + 4 * e1 + 4 * e2;
  EXPECT_NEAR(p.windowWeights()[4], 1 - 1 / sum, 1e-6);
  EXPECT_NEAR(p.windowWeights()[0], 1 - e2 / sum, 1e-6);
  EXPECT_NEAR(p.windowWeights()[1], 1 - e1 / sum, 1e-6);
}

// The real scan 00/000000 with its GT labels, projected, with the GT of each pixel's closest point.
struct RealScanWithGroundTruth {
  Scan scan;
  PanopticLabels gt;
  ProjectedScan projected;
  std::vector<uint32_t> pixel_labels;
};

std::optional<RealScanWithGroundTruth> loadRealScanWithGroundTruth() {
  auto scan = readKittiBin(test::sharedData("semantickitti/sequences/00/velodyne/000000.bin"));
  if (!scan) return std::nullopt;
  auto gt = readLabelFile(test::sharedData("semantickitti/sequences/00/labels/000000.label"),
                          scan->size());
  if (!gt) return std::nullopt;
  RealScanWithGroundTruth r{std::move(*scan), std::move(*gt), {}, {}};
  r.projected = projectScan(r.scan, ProjectionConfig());
  r.pixel_labels = r.projected.image.pixelLabels(r.gt.values());
  return r;
}

TEST(KnnBackProjector, WindowOneKOneKeepsVisibleLabelsExactly) {
  LPS_REQUIRE_SHARED_DATA();
  auto real = loadRealScanWithGroundTruth();
  ASSERT_TRUE(real);
  const ProjectedScan& projected = real->projected;
  const auto& pixel_labels = real->pixel_labels;
  const KnnBackProjector p(KnnBackProjectionOptions().setWindow(1).setK(1).setCutoff(1e9));
  const auto out = p.project(projected.image, pixel_labels);
  for (std::size_t i = 0; i < real->scan.size(); ++i) {
    const int pixel = projected.image.pixelOfPoint(i);
    ASSERT_EQ(out.labels[i], pixel_labels[pixel]);  // hidden points take their pixel's label
    if (projected.image.closestPoint(pixel) == static_cast<int32_t>(i)) {
      ASSERT_EQ(out.labels[i], real->gt.raw(i));
    }
  }
}

TEST(KnnBackProjector, RecoversGroundTruthOfTheRealScan) {
  LPS_REQUIRE_SHARED_DATA();
  auto real = loadRealScanWithGroundTruth();
  ASSERT_TRUE(real);
  const ProjectedScan& projected = real->projected;
  const auto& pixel_labels = real->pixel_labels;
  std::size_t naive_ok = 0, knn_ok = 0;
  const auto out = KnnBackProjector().project(projected.image, pixel_labels);
  for (std::size_t i = 0; i < real->scan.size(); ++i) {
    naive_ok += pixel_labels[projected.image.pixelOfPoint(i)] == real->gt.raw(i);
    knn_ok += out.labels[i] == real->gt.raw(i);
  }
  const double naive = static_cast<double>(naive_ok) / real->scan.size();
  const double knn = static_cast<double>(knn_ok) / real->scan.size();
  std::cout << "[ measured ] panoptic labels recovered at 64x2048: pixel copy " << naive * 100
            << "%, kNN back-projection " << knn * 100 << "%\n";
  EXPECT_GT(knn, 0.95);
  EXPECT_GE(knn, naive - 0.005);
}

TEST(KnnBackProjector, AgreesWithBruteForceOnARandomImage) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> yaw(-3.14f, 3.14f), range(2.f, 6.f);
  std::uniform_int_distribution<int> label(0, 3), row(0, 7);
  Scan scan;
  PixelAssignment a;
  a.height = 8;
  a.width = 24;
  for (int i = 0; i < 600; ++i) {
    const float phi = yaw(rng), r = range(rng);
    scan.points.push_back(LidarPoint{r * std::cos(phi), r * std::sin(phi), 0.f, 0.f});
    a.row.push_back(row(rng));
    a.column.push_back(columnOfYaw(phi, a.width));
  }
  const RangeImage img = RangeImage::build(scan, a);
  std::vector<uint32_t> pixel_labels(img.pixelCount());
  for (auto& l : pixel_labels) l = PanopticLabels::compose(label(rng), label(rng) % 2);
  for (bool wrap : {false, true}) {
    for (int k : {1, 3, 5, 9}) {
      const auto o = KnnBackProjectionOptions().setK(k).setCutoff(0.8).wrapColumns(wrap);
      const auto out = KnnBackProjector(o).project(img, pixel_labels);
      for (std::size_t i = 0; i < scan.size(); ++i) {
        ASSERT_EQ(out.labels[i], bruteForceVote(img, pixel_labels, i, o))
            << "point " << i << " k " << k << " wrap " << wrap;
      }
    }
  }
}

TEST(KnnBackProjector, VoteShareAndNoVoters) {
  // One row: the middle point is far from its neighbours, which all agree.
  Scan scan;
  PixelAssignment a;
  a.height = 1;
  a.width = 5;
  for (int c = 0; c < 5; ++c) {
    scan.points.push_back(LidarPoint{c == 2 ? 50.f : 5.f, 0.f, 0.f, 0.f});
    a.row.push_back(0);
    a.column.push_back(c);
  }
  const RangeImage img = RangeImage::build(scan, a);
  const std::vector<uint32_t> pixel_labels = {9, 9, 4, 9, 9};
  const auto out = KnnBackProjector(KnnBackProjectionOptions().setK(3).wrapColumns(false))
                       .project(img, pixel_labels);
  EXPECT_EQ(out.labels[2], 4u);  // only its own pixel is within the cutoff
  EXPECT_FLOAT_EQ(out.vote_share[2], 1.f / 3.f);
  EXPECT_EQ(out.labels[0], 9u);
  EXPECT_FLOAT_EQ(out.vote_share[0], 2.f / 3.f);  // itself and column 1; column 2 is far
}

}  // namespace
}  // namespace lps
