// Brush and region fill in the range image against brute-force references: a fixed-point flood
// fill over all pixels, and a scan over all points for the brush.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "model/annotation/RangeImageSelection.h"
#include "model/io/PointCloudReaders.h"
#include "model/projection/ScanProjector.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

// A scan whose points sit on the x axis at their range, put into pixels by hand.
struct HandImage {
  Scan scan;
  PixelAssignment assignment;
  RangeImage image;
};

HandImage randomImage(std::mt19937& rng, int height, int width) {
  HandImage h;
  h.assignment.height = height;
  h.assignment.width = width;
  std::uniform_real_distribution<float> u(0.f, 1.f);
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      if (u(rng) < 0.15f) continue;  // empty pixel
      // A smooth wall with a few objects in front of it.
      float range = 10.f + 0.12f * c + 0.1f * r + 0.05f * u(rng);
      if (u(rng) < 0.2f) range = 5.f + u(rng);
      const int points = 1 + static_cast<int>(rng() % 3);
      for (int k = 0; k < points; ++k) {
        const float depth = range + (k == 0 ? 0.f : u(rng) * 1.5f);
        h.scan.points.push_back(LidarPoint{depth, 0.f, 0.f, 0.f});
        h.assignment.row.push_back(r);
        h.assignment.column.push_back(c);
      }
    }
  }
  // Two points with no pixel at all.
  for (int k = 0; k < 2; ++k) {
    h.scan.points.push_back(LidarPoint{3.f, 0.f, 0.f, 0.f});
    h.assignment.row.push_back(-1);
    h.assignment.column.push_back(-1);
  }
  h.image = RangeImage::build(h.scan, h.assignment);
  return h;
}

// Closest range per pixel, from the points directly (0: empty).
std::vector<float> frontRanges(const HandImage& h) {
  std::vector<float> front(h.assignment.height * h.assignment.width, 0.f);
  for (std::size_t i = 0; i < h.scan.size(); ++i) {
    if (h.assignment.row[i] < 0) continue;
    const int p = h.assignment.row[i] * h.assignment.width + h.assignment.column[i];
    const float r = h.scan.points[i].range();
    if (front[p] == 0.f || r < front[p]) front[p] = r;
  }
  return front;
}

std::set<int> bruteForceFill(const HandImage& h, int seed, float tolerance, bool wrap) {
  const auto front = frontRanges(h);
  const int H = h.assignment.height, W = h.assignment.width;
  std::set<int> region;
  if (front[seed] == 0.f) return region;
  region.insert(seed);
  bool grew = true;
  while (grew) {
    grew = false;
    for (int p = 0; p < H * W; ++p) {
      if (front[p] == 0.f || region.count(p)) continue;
      const int r = p / W, c = p % W;
      const int nbr[4][2] = {{r - 1, c}, {r + 1, c}, {r, c - 1}, {r, c + 1}};
      for (const auto& n : nbr) {
        int nr = n[0], nc = n[1];
        if (wrap) nc = (nc + W) % W;
        if (nr < 0 || nr >= H || nc < 0 || nc >= W) continue;
        const int q = nr * W + nc;
        if (region.count(q) && std::fabs(front[q] - front[p]) <= tolerance) {
          region.insert(p);
          grew = true;
          break;
        }
      }
    }
  }
  return region;
}

// Points of the given pixels: the closest, plus those within `hidden` metres behind it.
std::set<uint32_t> bruteForcePoints(const HandImage& h, const std::set<int>& pixels, float hidden,
                                    bool include_hidden) {
  const auto front = frontRanges(h);
  std::set<uint32_t> out;
  for (std::size_t i = 0; i < h.scan.size(); ++i) {
    if (h.assignment.row[i] < 0) continue;
    const int p = h.assignment.row[i] * h.assignment.width + h.assignment.column[i];
    if (!pixels.count(p)) continue;
    const float behind = h.scan.points[i].range() - front[p];
    const bool closest = h.image.closestPoint(p) == static_cast<int32_t>(i);
    if (closest || (include_hidden && behind <= hidden)) out.insert(static_cast<uint32_t>(i));
  }
  return out;
}

TEST(RegionFill, MatchesBruteForceFloodFill) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 40; ++trial) {
    const HandImage h = randomImage(rng, 8, 16);
    const int seed_row = static_cast<int>(rng() % 8), seed_col = static_cast<int>(rng() % 16);
    const bool wrap = trial % 2 == 0;
    const bool hidden = trial % 3 == 0;
    const auto options = RegionFillOptions().rangeTolerance(0.25f).wrapColumns(wrap).hiddenPoints(
        HiddenPointOptions().includeHidden(hidden).hiddenRangeTolerance(0.7f));
    auto pixels = regionFillPixels(h.image, seed_row, seed_col, options);
    ASSERT_TRUE(pixels) << pixels.message();
    const auto expected = bruteForceFill(h, seed_row * 16 + seed_col, 0.25f, wrap);
    EXPECT_EQ(std::set<int>(pixels->begin(), pixels->end()), expected) << "trial " << trial;
    EXPECT_TRUE(std::is_sorted(pixels->begin(), pixels->end()));
    auto points = regionFillPoints(h.image, seed_row, seed_col, options);
    ASSERT_TRUE(points);
    EXPECT_EQ(std::set<uint32_t>(points->begin(), points->end()),
              bruteForcePoints(h, expected, 0.7f, hidden))
        << "trial " << trial;
  }
}

TEST(RegionFill, StopsAtRangeJumpsAndEmptySeeds) {
  // One row: 10.0 10.1 10.2 | 12.0 12.1, then an empty pixel, then 12.2.
  HandImage h;
  h.assignment.height = 1;
  h.assignment.width = 7;
  const float ranges[] = {10.0f, 10.1f, 10.2f, 12.0f, 12.1f, 0.f, 12.2f};
  for (int c = 0; c < 7; ++c) {
    if (ranges[c] == 0.f) continue;
    h.scan.points.push_back(LidarPoint{ranges[c], 0, 0, 0});
    h.assignment.row.push_back(0);
    h.assignment.column.push_back(c);
  }
  h.image = RangeImage::build(h.scan, h.assignment);
  const auto no_wrap = RegionFillOptions().rangeTolerance(0.15f).wrapColumns(false);
  EXPECT_EQ(*regionFillPixels(h.image, 0, 1, no_wrap), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(*regionFillPixels(h.image, 0, 3, no_wrap), (std::vector<int>{3, 4}));
  // With wrap, column 6 (12.2) is left of column 0 (10.0) but too far in range; 6 joins nothing.
  EXPECT_EQ(*regionFillPixels(h.image, 0, 6, RegionFillOptions().rangeTolerance(0.15f)),
            (std::vector<int>{6}));
  EXPECT_TRUE(regionFillPixels(h.image, 0, 5, no_wrap)->empty());
  EXPECT_FALSE(regionFillPixels(h.image, 1, 0, no_wrap)) << "seed outside the image";
  EXPECT_FALSE(regionFillPixels(h.image, 0, -1, no_wrap));
}

// Brute-force brush: every point whose pixel centre is within the radius, wrapped.
std::set<int> bruteForceBrushPixels(const HandImage& h, int row, int col, float radius, bool wrap) {
  std::set<int> out;
  const int H = h.assignment.height, W = h.assignment.width;
  for (int r = 0; r < H; ++r) {
    for (int c = 0; c < W; ++c) {
      int dc = std::abs(c - col);
      if (wrap) dc = std::min(dc, W - dc);
      if ((r - row) * (r - row) + dc * dc <= radius * radius) out.insert(r * W + c);
    }
  }
  return out;
}

TEST(Brush, MatchesBruteForceDisk) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 40; ++trial) {
    const HandImage h = randomImage(rng, 8, 16);
    const int row = static_cast<int>(rng() % 8), col = static_cast<int>(rng() % 16);
    const float radius = 0.5f + (trial % 10) * 1.1f;  // up to wider than the image
    const bool wrap = trial % 2 == 1, hidden = trial % 4 < 2;
    const auto options = BrushOptions().radiusPixels(radius).wrapColumns(wrap).hiddenPoints(
        HiddenPointOptions().includeHidden(hidden).hiddenRangeTolerance(0.5f));
    auto points = brushPoints(h.image, row, col, options);
    ASSERT_TRUE(points) << points.message();
    const auto disk = bruteForceBrushPixels(h, row, col, radius, wrap);
    EXPECT_EQ(std::set<uint32_t>(points->begin(), points->end()),
              bruteForcePoints(h, disk, 0.5f, hidden))
        << "trial " << trial;
  }
  const HandImage h = randomImage(rng, 4, 4);
  EXPECT_FALSE(brushPoints(h.image, 4, 0, BrushOptions()));
}

// Pixels whose centre lies within `radius` of the segment between two pixel centres, the disk
// wrapping at the seam (some copy of the pixel shifted by whole image widths is near enough).
std::set<int> bruteForceStrokePixels(const HandImage& h, int row0, int col0, int row1, int col1,
                                     float radius, bool wrap) {
  std::set<int> out;
  const int H = h.assignment.height, W = h.assignment.width;
  const double sx = col1 - col0, sy = row1 - row0, length2 = sx * sx + sy * sy;
  for (int r = 0; r < H; ++r) {
    for (int c = 0; c < W; ++c) {
      for (int k = wrap ? -3 : 0; k <= (wrap ? 3 : 0); ++k) {
        const double px = c + k * W - col0, py = r - row0;
        const double t = length2 > 0 ? std::clamp((px * sx + py * sy) / length2, 0.0, 1.0) : 0.0;
        const double ex = px - t * sx, ey = py - t * sy;
        if (ex * ex + ey * ey <= double(radius) * radius) out.insert(r * W + c);
      }
    }
  }
  return out;
}

TEST(Brush, StrokeBetweenSamplesCoversThePathNotOnlyTheEnds) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 60; ++trial) {
    const HandImage h = randomImage(rng, 10, 40);
    const int r0 = static_cast<int>(rng() % 10), c0 = static_cast<int>(rng() % 40);
    const int r1 = static_cast<int>(rng() % 10), c1 = static_cast<int>(rng() % 40);
    const float radius = 0.5f + (trial % 8) * 1.3f;
    const bool wrap = trial % 2 == 1, hidden = trial % 4 < 2;
    const auto options = BrushOptions().radiusPixels(radius).wrapColumns(wrap).hiddenPoints(
        HiddenPointOptions().includeHidden(hidden).hiddenRangeTolerance(0.5f));
    const auto stroke = pointsOfPixels(h.image, brushStrokePixels(h.image, r0, c0, r1, c1, options),
                                       options.hidden);
    EXPECT_EQ(
        std::set<uint32_t>(stroke.begin(), stroke.end()),
        bruteForcePoints(h, bruteForceStrokePixels(h, r0, c0, r1, c1, radius, wrap), 0.5f, hidden))
        << "trial " << trial;
  }
  // A zero-length step is the brush disk itself.
  const HandImage h = randomImage(rng, 8, 16);
  const auto options = BrushOptions().radiusPixels(2.5f);
  EXPECT_EQ(brushStrokePixels(h.image, 3, 5, 3, 5, options), brushPixels(h.image, 3, 5, options));
  // A 12-column step with radius 1 reaches the pixels between the two dabs.
  const auto step = brushStrokePixels(h.image, 4, 2, 4, 14, BrushOptions().radiusPixels(1.f));
  for (int c = 2; c <= 14; ++c) {
    const int pixel = h.image.pixelIndex(4, c);
    if (h.image.pointCountAt(pixel) == 0) continue;
    EXPECT_TRUE(std::binary_search(step.begin(), step.end(), pixel)) << "column " << c;
  }
}

// Reference point-in-polygon test (PNPOLY-style ray cast to the right, even-odd).
bool insidePolygon(const PixelPolygon& poly, float x, float y) {
  bool inside = false;
  const std::size_t n = poly.xs.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const float xi = poly.xs[i], yi = poly.ys[i], xj = poly.xs[j], yj = poly.ys[j];
    if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

TEST(Lasso, MatchesBruteForcePointInPolygon) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> ux(-3.f, 19.f), uy(-2.f, 10.f);
  for (int trial = 0; trial < 60; ++trial) {
    const HandImage h = randomImage(rng, 8, 16);
    PixelPolygon poly;
    const int vertices = 3 + static_cast<int>(rng() % 7);  // some self-intersecting
    for (int k = 0; k < vertices; ++k) {
      poly.xs.push_back(ux(rng));
      poly.ys.push_back(uy(rng));
    }
    const bool hidden = trial % 2 == 0;
    auto points = lassoPoints(h.image, poly, HiddenPointOptions().includeHidden(hidden));
    ASSERT_TRUE(points) << points.message();
    std::set<int> inside;
    for (int r = 0; r < 8; ++r) {
      for (int c = 0; c < 16; ++c) {
        if (insidePolygon(poly, c + 0.5f, r + 0.5f)) inside.insert(r * 16 + c);
      }
    }
    EXPECT_EQ(std::set<uint32_t>(points->begin(), points->end()),
              bruteForcePoints(h, inside, 0.5f, hidden))
        << "trial " << trial;
    auto pixels = lassoPixels(h.image, poly);
    EXPECT_TRUE(std::is_sorted(pixels->begin(), pixels->end()));
  }
}

TEST(Lasso, SquareAndBadPolygons) {
  std::mt19937 rng(1);
  HandImage h = randomImage(rng, 4, 6);
  // Centres (c + 0.5, r + 0.5) inside [2, 5) x [1, 3): columns 2-4 of rows 1-2.
  auto pixels = lassoPixels(h.image, PixelPolygon{{2, 5, 5, 2}, {1, 1, 3, 3}});
  ASSERT_TRUE(pixels);
  std::vector<int> expected;
  for (int r = 1; r <= 2; ++r) {
    for (int c = 2; c <= 4; ++c) {
      if (h.image.pointCountAt(r * 6 + c) > 0) expected.push_back(r * 6 + c);
    }
  }
  EXPECT_EQ(*pixels, expected);
  EXPECT_FALSE(lassoPixels(h.image, PixelPolygon{{0, 1}, {0, 1}}));
  EXPECT_FALSE(lassoPixels(h.image, PixelPolygon{{0, 1, 2}, {0, 1}}));
  EXPECT_FALSE(lassoPixels(h.image, PixelPolygon{{0, NAN, 2}, {0, 1, 2}}));
  auto huge = lassoPixels(h.image, PixelPolygon{{-1e30f, 1e30f, 0}, {-1e30f, -1e30f, 1e30f}});
  ASSERT_TRUE(huge);
  EXPECT_EQ(static_cast<int>(huge->size()), h.image.occupiedPixelCount());
}

TEST(Brush, RealScanHiddenPointsAreReachable) {
  LPS_REQUIRE_SHARED_DATA();
  auto scan = readKittiBin(test::sharedData("semantickitti/sequences/00/velodyne/000000.bin"));
  ASSERT_TRUE(scan) << scan.message();
  const auto projected = projectScan(*scan, ProjectionConfig());
  const RangeImage& image = projected.image;
  const int row = 40, col = 1024;
  const float radius = 8.f;
  auto visible = brushPoints(image, row, col, BrushOptions().radiusPixels(radius));
  auto through =
      brushPoints(image, row, col,
                  BrushOptions().radiusPixels(radius).hiddenPoints(
                      HiddenPointOptions().includeHidden(true).hiddenRangeTolerance(1e9f)));
  ASSERT_TRUE(visible && through);
  // Brute force over the points: those whose pixel lies in the disk.
  std::set<uint32_t> expected_all, expected_front;
  for (std::size_t i = 0; i < scan->size(); ++i) {
    const int32_t p = image.pixelOfPoint(i);
    if (p < 0) continue;
    const int r = p / image.width(), c = p % image.width();
    if ((r - row) * (r - row) + (c - col) * (c - col) > radius * radius) continue;
    expected_all.insert(static_cast<uint32_t>(i));
    if (image.closestPoint(p) == static_cast<int32_t>(i))
      expected_front.insert(static_cast<uint32_t>(i));
  }
  EXPECT_EQ(std::set<uint32_t>(visible->begin(), visible->end()), expected_front);
  EXPECT_EQ(std::set<uint32_t>(through->begin(), through->end()), expected_all);
  EXPECT_GT(through->size(), visible->size()) << "some points hide behind others";
}

// Hand-worked: one pixel with points at 5.0, 5.2, 5.4 and 7.0 m; the 5.0 m one is filtered out.
TEST(EditablePointsOfPixels, FirstEditablePointStandsInForTheClosest) {
  HandImage h;
  h.assignment.height = 1;
  h.assignment.width = 2;
  for (float range : {5.4f, 5.0f, 7.0f, 5.2f}) {
    h.scan.points.push_back(LidarPoint{range, 0.f, 0.f, 0.f});
    h.assignment.row.push_back(0);
    h.assignment.column.push_back(0);
  }
  h.image = RangeImage::build(h.scan, h.assignment);
  const std::vector<uint8_t> all_but_closest = {1, 0, 1, 1};
  const HiddenPointOptions off;
  const HiddenPointOptions on = HiddenPointOptions().includeHidden(true).hiddenRangeTolerance(0.3f);
  EXPECT_EQ(editablePointsOfPixels(h.image, {0, 1}, off, all_but_closest),
            (std::vector<uint32_t>{3}));
  // From 5.2 m: 5.4 m is within 0.3 m, 7.0 m is not.
  EXPECT_EQ(editablePointsOfPixels(h.image, {0}, on, all_but_closest),
            (std::vector<uint32_t>{0, 3}));
  EXPECT_TRUE(editablePointsOfPixels(h.image, {0}, on, {0, 0, 0, 0}).empty());
  // Without a mask it is pointsOfPixels: the closest, then 5.2 m (5.4 m is 0.4 m behind).
  EXPECT_EQ(editablePointsOfPixels(h.image, {0}, on, {}), pointsOfPixels(h.image, {0}, on));
  EXPECT_EQ(pointsOfPixels(h.image, {0}, on), (std::vector<uint32_t>{1, 3}));
}

}  // namespace
}  // namespace lps
