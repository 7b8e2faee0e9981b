// BorderIoUEvaluator on hand-made range images, against hand-worked values and a brute-force
// band computed straight from the definition in BorderIoU.h.

#include <gtest/gtest.h>

#include <cstdlib>

#include "model/metrics/BorderIoU.h"
#include "tests/metrics/MetricsTestSupport.h"

namespace lps {
namespace {

constexpr uint32_t kGrass = 1, kPerson = 3;
constexpr int kRows = 10, kCols = 16;

// One point per pixel, point index = row * kCols + col.
RangeImage gridImage() {
  Scan scan;
  PixelAssignment a;
  a.height = kRows;
  a.width = kCols;
  for (int r = 0; r < kRows; ++r) {
    for (int c = 0; c < kCols; ++c) {
      scan.points.push_back(LidarPoint{10.f, static_cast<float>(c), static_cast<float>(r), 0.f});
      a.row.push_back(r);
      a.column.push_back(c);
    }
  }
  return RangeImage::build(scan, a);
}

// Grass everywhere, person instance 1 on rows [r0, r1] x cols [c0, c1] (inclusive).
PanopticLabels personBlock(int r0, int r1, int c0, int c1) {
  PanopticLabels labels(kRows * kCols, PanopticLabels::compose(kGrass, 0));
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) labels.set(r * kCols + c, kPerson, 1);
  }
  return labels;
}

bool isBorderByDefinition(const PanopticLabels& l, int r, int c) {
  const uint32_t v = l.raw(r * kCols + c);
  if (PanopticLabels::semanticOf(v) != kPerson) return false;
  if (r == 0 || r == kRows - 1) return true;
  const int neighbours[4] = {(r - 1) * kCols + c, (r + 1) * kCols + c,
                             r * kCols + (c + kCols - 1) % kCols, r * kCols + (c + 1) % kCols};
  for (int n : neighbours) {
    if (l.raw(n) != v) return true;
  }
  return false;
}

std::vector<uint8_t> bruteForceBand(const PanopticLabels& gt, const PanopticLabels& pred,
                                    int width) {
  std::vector<uint8_t> band(kRows * kCols, 0);
  for (int r = 0; r < kRows; ++r) {
    for (int c = 0; c < kCols; ++c) {
      for (int qr = 0; qr < kRows; ++qr) {
        for (int qc = 0; qc < kCols; ++qc) {
          if (!isBorderByDefinition(gt, qr, qc) && !isBorderByDefinition(pred, qr, qc)) continue;
          const int dc = std::abs(qc - c);
          if (std::abs(qr - r) <= width && std::min(dc, kCols - dc) <= width) {
            band[r * kCols + c] = 1;
          }
        }
      }
    }
  }
  return band;
}

double personIou(const BorderIoUEvaluator& e) {
  for (const BorderClassIoU& c : e.results().classes) {
    if (c.name == "person") return c.iou;
  }
  return -1.0;
}

TEST(BorderIoU, HandWorkedBorderOnlyCase) {
  // GT person 6 x 8 (rows 2-7, cols 3-10), prediction misses column 10. Width 0: the band is the
  // GT block's outline (24 px) plus the prediction's right edge inside it (col 9, rows 3-6:
  // 4 px) = 28 px, all GT person; the prediction covers 28 - 6 (col 10) = 22 of them.
  const RangeImage image = gridImage();
  const PanopticLabels gt = personBlock(2, 7, 3, 10), pred = personBlock(2, 7, 3, 9);
  BorderIoUEvaluator e(test::selfTestSchema(), BorderIoUOptions().borderWidth(0));
  ASSERT_TRUE(e.addScan(image, gt, pred).isOk());
  EXPECT_DOUBLE_EQ(personIou(e), 22.0 / 28.0);
  EXPECT_EQ(e.results().band_pixels, 28);
}

TEST(BorderIoU, BandMatchesTheDefinition) {
  const RangeImage image = gridImage();
  const PanopticLabels gt = personBlock(2, 7, 3, 10), pred = personBlock(3, 8, 4, 9);
  for (int width : {0, 1, 2, 3}) {
    BorderIoUEvaluator e(test::selfTestSchema(), BorderIoUOptions().borderWidth(width));
    const std::vector<uint8_t> expected = bruteForceBand(gt, pred, width);
    EXPECT_EQ(e.borderBand(image, gt, pred), expected) << "width " << width;
    int64_t inter = 0, uni = 0;
    for (int p = 0; p < kRows * kCols; ++p) {
      if (!expected[p]) continue;
      const bool g = gt.semantic(p) == kPerson, q = pred.semantic(p) == kPerson;
      inter += g && q;
      uni += g || q;
    }
    ASSERT_TRUE(e.addScan(image, gt, pred).isOk());
    EXPECT_DOUBLE_EQ(personIou(e), static_cast<double>(inter) / uni) << "width " << width;
  }
}

TEST(BorderIoU, ColumnsWrapAroundTheSeam) {
  // A person spanning all columns has borders only on its top and bottom rows.
  const RangeImage image = gridImage();
  const PanopticLabels ring = personBlock(3, 6, 0, kCols - 1);
  BorderIoUEvaluator e(test::selfTestSchema(), BorderIoUOptions().borderWidth(0));
  const std::vector<uint8_t> band = e.borderBand(image, ring, ring);
  for (int r = 0; r < kRows; ++r) {
    for (int c = 0; c < kCols; ++c) {
      EXPECT_EQ(band[r * kCols + c], (r == 3 || r == 6) ? 1 : 0) << r << "," << c;
    }
  }
  EXPECT_EQ(band, bruteForceBand(ring, ring, 0));
}

TEST(BorderIoU, PerfectPredictionScoresOneAndMergesAddUp) {
  const RangeImage image = gridImage();
  const PanopticLabels gt = personBlock(2, 7, 3, 10);
  BorderIoUEvaluator a(test::selfTestSchema()), b(test::selfTestSchema());
  ASSERT_TRUE(a.addScan(image, gt, gt).isOk());
  ASSERT_TRUE(b.addScan(image, gt, personBlock(2, 7, 3, 9)).isOk());
  EXPECT_EQ(personIou(a), 1.0);
  const BorderIoUScores before_a = a.results(), before_b = b.results();
  a.merge(b);
  int64_t inter = 0, uni = 0;
  for (const auto* s : {&before_a, &before_b}) {
    for (const BorderClassIoU& c : s->classes) {
      if (c.name == "person") {
        inter += c.intersection;
        uni += c.union_pixels;
      }
    }
  }
  EXPECT_DOUBLE_EQ(personIou(a), static_cast<double>(inter) / uni);
  EXPECT_EQ(a.results().band_pixels, before_a.band_pixels + before_b.band_pixels);
}

TEST(BorderIoU, RejectsLabelsOfAnotherScan) {
  const RangeImage image = gridImage();
  BorderIoUEvaluator e(test::selfTestSchema());
  EXPECT_FALSE(e.addScan(image, PanopticLabels(5), PanopticLabels(5)).isOk());
}

}  // namespace
}  // namespace lps
