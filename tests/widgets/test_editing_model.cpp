// The plain-C++ pieces behind the editing tools: screen selections with the depth test, the
// edit filters and why they hide a point, a scan's marks in words, and the per-edit colour patch
// against a full recolouring.

#include <gtest/gtest.h>

#include <random>

#include "model/io/ResourcePaths.h"
#include "model/projection/ScanProjector.h"
#include "model/viewing/ColourPatch.h"
#include "model/viewing/DrawnShape.h"
#include "model/viewing/HiddenReason.h"
#include "model/viewing/ScanState.h"
#include "model/viewing/ScreenSelection.h"

namespace lps {
namespace {

// A camera at the origin looking along +x with a 90 degree field of view on a 200 x 100 view:
// clip = (y, z * 2, depth terms, x) so that x_ndc = y / x and y_ndc = 2 z / x.
std::array<double, 16> lookAlongX(double n, double f) {
  return {0,
          1,
          0,
          0,  //
          0,
          0,
          2,
          0,  //
          (f + n) / (f - n),
          0,
          0,
          -2 * f * n / (f - n),
          1,
          0,
          0,
          0};
}

TEST(ScreenSelection, ProjectsAndSelectsByHandWorkedPositions) {
  const std::vector<LidarPoint> points = {
      {10, 0, 0, 0},     // centre: (100, 50)
      {10, 5, 0, 0},     // x_ndc 0.5 -> (150, 50)
      {10, 0, 2.5, 0},   // y_ndc 0.5 -> (100, 25)
      {-10, 0, 0, 0},    // behind the camera
      {20, -10, -5, 0},  // x_ndc -0.5, y_ndc -0.5 -> (50, 75)
  };
  const ScreenProjection p = projectToScreen(points, lookAlongX(0.5, 400), 200, 100);
  EXPECT_FLOAT_EQ(p.x[0], 100.f);
  EXPECT_FLOAT_EQ(p.y[0], 50.f);
  EXPECT_FLOAT_EQ(p.x[1], 150.f);
  EXPECT_FLOAT_EQ(p.y[2], 25.f);
  EXPECT_LE(p.depth[3], 0.f);
  EXPECT_FLOAT_EQ(p.x[4], 50.f);
  EXPECT_FLOAT_EQ(p.y[4], 75.f);
  EXPECT_FLOAT_EQ(p.depth[4], 20.f);
  EXPECT_EQ(pointsInScreenCircle(p, {}, 100, 50, 26), (std::vector<uint32_t>{0, 2}));
  // A brush step from (100, 50) to (150, 50), radius 10: points 0 and 1 lie on the path, point 2
  // is 25 px off it; a zero-length step is the circle.
  EXPECT_EQ(pointsInScreenStroke(p, {}, 100, 50, 150, 50, 10), (std::vector<uint32_t>{0, 1}));
  EXPECT_EQ(pointsInScreenStroke(p, {}, 125, 50, 125, 50, 26), (std::vector<uint32_t>{0, 1}));
  EXPECT_EQ(pointsInScreenStroke(p, {}, 100, 60, 150, 60, 10), (std::vector<uint32_t>{0, 1}));
  EXPECT_TRUE(pointsInScreenStroke(p, {}, 100, 61, 150, 61, 10).empty());
  EXPECT_EQ(pointsInScreenBox(p, {}, 40, 20, 160, 60), (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(pointsInScreenBox(p, {1, 0, 1, 1, 1}, 40, 20, 160, 60), (std::vector<uint32_t>{0, 2}));
  // A square around the centre and the lower-left point, not the others.
  EXPECT_EQ(pointsInScreenPolygon(p, {}, {40, 120, 120, 40}, {40, 40, 80, 80}),
            (std::vector<uint32_t>{0, 4}));
  // Points the view does not draw are never projected.
  const ScreenProjection masked =
      projectToScreen(points, lookAlongX(0.5, 400), 200, 100, {0, 1, 1, 1, 1});
  EXPECT_LE(masked.depth[0], 0.f);
}

// The box and lasso tools draw in widget pixels; the projection is in device pixels.
TEST(ScreenSelection, DrawnShapesScaleToDevicePixelsBeforeSelecting) {
  const std::vector<LidarPoint> points = {
      {10, 0, 0, 0},     // (100, 50)
      {10, 5, 0, 0},     // (150, 50)
      {10, 0, 2.5, 0},   // (100, 25)
      {20, -10, -5, 0},  // (50, 75)
  };
  const ScreenProjection p = projectToScreen(points, lookAlongX(0.5, 400), 200, 100);
  // Widget box (40, 20)-(60, 30) at ratio 2.5 is device box (100, 50)-(150, 75): points 0, 1;
  // the corners may come in any order.
  EXPECT_EQ(pointsInDrawnShape(p, {}, DrawnShape::box(40, 20, 60, 30), 2.5),
            (std::vector<uint32_t>{0, 1}));
  EXPECT_EQ(pointsInDrawnShape(p, {}, DrawnShape::box(60, 30, 40, 20), 2.5),
            (std::vector<uint32_t>{0, 1}));
  EXPECT_TRUE(pointsInDrawnShape(p, {}, DrawnShape::box(40, 20, 60, 30), 1.0).empty());
  EXPECT_EQ(pointsInDrawnShape(p, {1, 0, 1, 1}, DrawnShape::box(40, 20, 60, 30), 2.5),
            (std::vector<uint32_t>{0}));
  // Triangle (45, 20), (80, 20), (45, 40) at ratio 2: (90, 40), (160, 40), (90, 80). Point 0
  // is inside; point 1 lies right of the slanted edge (x 142.5 at y 50); 2 above, 3 left of it.
  const DrawnShape triangle = DrawnShape::polygon({45, 80, 45}, {20, 20, 40});
  EXPECT_EQ(pointsInDrawnShape(p, {}, triangle, 2.0), (std::vector<uint32_t>{0}));
  EXPECT_TRUE(pointsInDrawnShape(p, {}, triangle, 1.0).empty());
  EXPECT_TRUE(pointsInDrawnShape(p, {}, DrawnShape::polygon({45, 80}, {20, 20}), 2.0).empty());
  // The same as the device-pixel selections they stand for.
  EXPECT_EQ(pointsInDrawnShape(p, {}, triangle, 2.0),
            pointsInScreenPolygon(p, {}, {90, 160, 90}, {40, 40, 80}));
  EXPECT_EQ(pointsInDrawnShape(p, {}, DrawnShape::box(40, 20, 60, 30), 2.5),
            pointsInScreenBox(p, {}, 100, 50, 150, 75));
}

TEST(ScreenSelection, DepthTestKeepsThePointsTheBufferShows) {
  const double n = 0.5, f = 400;
  const std::vector<LidarPoint> points = {{10, 0, 0, 0}, {15, 0, 0, 0}, {10, 5, 0, 0}};
  const ScreenProjection p = projectToScreen(points, lookAlongX(n, f), 200, 100);
  DepthBuffer buffer;
  buffer.width = 200;
  buffer.height = 100;
  buffer.near_plane = n;
  buffer.far_plane = f;
  buffer.values.assign(200 * 100, 1.f);
  // Window depth of eye depth d: (1/n - 1/d) / (1/n - 1/f).
  auto window_depth = [&](double d) { return float((1 / n - 1 / d) / (1 / n - 1 / f)); };
  EXPECT_NEAR(buffer.eyeDepth(window_depth(10.0)), 10.0, 1e-3);
  // Pixel (100, 50) from the top is row 49 from the bottom; it shows the surface at 10 m.
  buffer.values[49 * 200 + 100] = window_depth(10.0);
  const std::vector<uint8_t> visible = depthVisiblePoints(p, buffer);
  EXPECT_EQ(visible, (std::vector<uint8_t>{1, 0, 1}));  // point 2's pixel shows nothing nearer
  EXPECT_EQ(pointsInScreenCircle(p, visible, 100, 50, 3), (std::vector<uint32_t>{0}));
  EXPECT_EQ(pointsInScreenCircle(p, {}, 100, 50, 3), (std::vector<uint32_t>{0, 1}));
}

TEST(EditFilters, HeightRangeAndUnlabelledHidePoints) {
  Scan scan;
  scan.points = {{1, 0, -2, 0}, {1, 0, 0, 0}, {60, 0, 0, 0}, {2, 0, 0, 0}};
  const PanopticLabels labels(std::vector<uint32_t>{40, 10, 0, 0});
  ClassVisibility classes;
  EXPECT_EQ(editablePoints(scan, &labels, classes, EditFilters()),
            (std::vector<uint8_t>{1, 1, 1, 1}));
  EXPECT_EQ(editablePoints(scan, &labels, classes, EditFilters().hideBelowHeight(true)),
            (std::vector<uint8_t>{0, 1, 1, 1}));
  EXPECT_EQ(editablePoints(scan, &labels, classes, EditFilters().maxRangeM(50)),
            (std::vector<uint8_t>{1, 1, 0, 1}));
  EXPECT_EQ(editablePoints(scan, &labels, classes, EditFilters().onlyUnlabelled(true)),
            (std::vector<uint8_t>{0, 0, 1, 1}));
  classes.setClassVisible(10, false);
  EXPECT_EQ(editablePoints(scan, &labels, classes, EditFilters()),
            (std::vector<uint8_t>{1, 0, 1, 1}));
}

TEST(EditFilters, TheHiddenReasonNamesTheFirstSwitchThatHidesAPoint) {
  // Worked by hand: a road point 1 m below the sensor at 5 m, ground classes {40}.
  const LidarPoint road{5, 0, -1, 0};
  ClassVisibility classes(std::set<uint32_t>{40});
  const EditFilters none;
  EXPECT_EQ(hiddenReason(road, 40, true, classes, none), HiddenReason::kShown);
  EXPECT_EQ(hiddenReason(road, 40, true, classes, EditFilters().maxRangeM(4)),
            HiddenReason::kEditFilters);
  EXPECT_EQ(hiddenReason(road, 40, true, classes,
                         EditFilters().hideBelowHeight(true).groundHeightM(-0.5f)),
            HiddenReason::kEditFilters);
  EXPECT_EQ(hiddenReason(road, 40, true, classes, EditFilters().onlyUnlabelled(true)),
            HiddenReason::kEditFilters);
  EXPECT_EQ(hiddenReason(road, 0, true, classes, EditFilters().onlyUnlabelled(true)),
            HiddenReason::kShown);
  classes.setGroundHidden(true);
  EXPECT_EQ(hiddenReason(road, 40, true, classes, none), HiddenReason::kGroundHidden);
  classes.setClassVisible(40, false);  // the class switch is named before the ground switch
  EXPECT_EQ(hiddenReason(road, 40 | (3u << 16), true, classes, none),
            HiddenReason::kClassSwitchedOff);
  EXPECT_EQ(hiddenReason(road, 40, false, classes, none), HiddenReason::kShown) << "no labels";

  // Shown exactly when isEditable says so, over every switch and label of a small grid.
  const std::vector<LidarPoint> points = {{5, 0, -1, 0}, {30, 0, 0.5f, 0}, {1, 1, -2, 0}};
  std::size_t compared = 0;
  for (const LidarPoint& p : points) {
    for (uint32_t label : {0u, 10u, 40u, 48u | (2u << 16)}) {
      for (int mask = 0; mask < 32; ++mask) {
        ClassVisibility c(std::set<uint32_t>{40, 48});
        c.setClassVisible(10, !(mask & 1));
        c.setGroundHidden(mask & 2);
        const EditFilters f = EditFilters()
                                  .maxRangeM(mask & 4 ? 10.f : 0.f)
                                  .hideBelowHeight(mask & 8)
                                  .onlyUnlabelled(mask & 16);
        for (bool have : {false, true}) {
          EXPECT_EQ(hiddenReason(p, label, have, c, f) == HiddenReason::kShown,
                    isEditable(p, label, have, c, f));
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, 3u * 4u * 32u * 2u);
}

TEST(ScanState, MarksInWordsInTheirFixedOrder) {
  EXPECT_EQ(scanStateWords(ScanState{}), "unlabelled");
  ScanState state{true};
  EXPECT_EQ(scanStateWords(state), "labelled");
  state.predicted = state.edited = true;
  EXPECT_EQ(scanStateWords(state), "labelled, predicted, edited (unsaved)");
  state.noteSaved();
  EXPECT_EQ(scanStateWords(state), "labelled, predicted, saved");
  ScanState fresh;
  fresh.edited = true;
  EXPECT_EQ(scanStateWords(fresh), "unlabelled, edited (unsaved)");
  fresh.noteSaved();
  EXPECT_EQ(fresh, (ScanState{true, false, false, true}));
}

TEST(ColourPatch, EqualsAFullRecolouringAfterRandomEdits) {
  Result<LabelSchema> schema = LabelSchema::load(defaultSchemaPath());
  ASSERT_TRUE(schema.isOk());
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coord(-30.f, 30.f);
  Scan scan;
  for (int i = 0; i < 20000; ++i)
    scan.points.push_back({coord(rng), coord(rng), coord(rng) / 10, 0.3f});
  std::vector<uint32_t> raw(scan.size(), 40);
  ViewedScan viewed = makeViewedScan(ScanEntry(), scan, PanopticLabels(raw), ProjectionConfig());
  ClassVisibility classes;
  classes.setClassVisible(50, false);  // edits into a hidden class disappear from the views
  const EditFilters filters = EditFilters().maxRangeM(35);
  for (ColourMode mode : {ColourMode::kSemantic, ColourMode::kInstance, ColourMode::kRange}) {
    PanopticLabels labels = *viewed.labels;
    std::vector<Rgb> colours = colourPoints(mode, viewed, &labels, schema.value());
    std::vector<uint8_t> editable = editablePoints(scan, &labels, classes, filters);
    std::vector<uint32_t> changed;
    for (uint32_t i = 0; i < scan.size(); i += 3) {
      labels.set(i, i % 2 ? 50 : 10, i % 5);
      changed.push_back(i);
    }
    const ColourPatch patch = patchColours(mode, viewed, labels, changed, schema.value(),
                                           ColouringOptions(), classes, filters, colours, editable);
    EXPECT_EQ(colours, colourPoints(mode, viewed, &labels, schema.value()));
    const std::vector<uint8_t> full_editable = editablePoints(scan, &labels, classes, filters);
    EXPECT_EQ(editable, full_editable);
    EXPECT_TRUE(patch.visibility_changed);
    const std::vector<Rgb> pixels = pixelColours(viewed.image, colours, full_editable);
    for (std::size_t k = 0; k < patch.pixels.size(); ++k) {
      ASSERT_EQ(patch.pixel_colours[k], pixels[patch.pixels[k]]) << "pixel " << patch.pixels[k];
    }
    EXPECT_GT(patch.pixels.size(), 1000u);
  }
}

}  // namespace
}  // namespace lps
