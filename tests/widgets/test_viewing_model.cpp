// The viewer's plain-C++ pieces (model/viewing): cache, catalogue, visibility, boxes, picking,
// links between pixels and points, colour modes.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "model/colouring/PointColouring.h"
#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/io/ResourcePaths.h"
#include "model/viewing/CameraPresets.h"
#include "model/viewing/ClassVisibility.h"
#include "model/viewing/ColourMode.h"
#include "model/viewing/InstanceBoxes.h"
#include "model/viewing/PixelLinks.h"
#include "model/viewing/RayPicking.h"
#include "model/viewing/ScanCache.h"
#include "model/viewing/ScanCatalogue.h"
#include "tests/support/ScanFiles.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

namespace fs = std::filesystem;

LabelSchema kittiSchema() {
  Result<LabelSchema> schema = LabelSchema::load(defaultSchemaPath());
  EXPECT_TRUE(schema.isOk()) << (schema ? "" : schema.message());
  return schema.value();
}

ViewedScanPtr dummyScan(std::size_t points) {
  auto scan = std::make_shared<ViewedScan>();
  scan->scan.points.resize(points);
  return scan;
}

TEST(ScanCache, DropsTheLeastRecentlyUsedBeyondCapacity) {
  ScanCache cache(2);
  cache.insert("a", dummyScan(1));
  cache.insert("b", dummyScan(2));
  ASSERT_NE(cache.find("a"), nullptr);  // a is now the most recent
  cache.insert("c", dummyScan(3));      // evicts b
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_FALSE(cache.contains("b"));
  EXPECT_TRUE(cache.contains("a"));
  EXPECT_EQ(cache.keys(), (std::vector<std::string>{"c", "a"}));
  EXPECT_EQ(cache.find("c")->pointCount(), 3u);
  EXPECT_EQ(cache.find("b"), nullptr);
}

TEST(ScanCache, ReplacingAKeyKeepsOneEntry) {
  ScanCache cache(3);
  cache.insert("a", dummyScan(1));
  cache.insert("a", dummyScan(5));
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_EQ(cache.find("a")->pointCount(), 5u);
}

TEST(ScanCatalogue, SingleScanFindsLabelsInTheSiblingLabelsFolder) {
  test::TempDir dir;
  fs::create_directories(dir.file("seq/velodyne"));
  fs::create_directories(dir.file("seq/labels"));
  const std::vector<LidarPoint> points = {{1, 0, 0, 0.5f}, {0, 1, 0, 0.2f}};
  test::writeKittiBin(dir.file("seq/velodyne/000007.bin"), points);
  ASSERT_TRUE(writeLabelFile(dir.file("seq/labels/000007.label"),
                             PanopticLabels(std::vector<uint32_t>{10, 40})));
  Result<ScanCatalogue> catalogue = ScanCatalogue::open(dir.file("seq/velodyne/000007.bin"));
  ASSERT_TRUE(catalogue.isOk()) << catalogue.message();
  ASSERT_EQ(catalogue->size(), 1u);
  EXPECT_FALSE(catalogue->isDataset());
  EXPECT_EQ(catalogue->entry(0).frame, "000007");
  EXPECT_EQ(catalogue->entry(0).label_path, dir.file("seq/labels/000007.label"));
  EXPECT_EQ(catalogue->state(0), ScanState{true});

  Result<ViewedScanPtr> viewed = loadViewedScan(catalogue->entry(0));
  ASSERT_TRUE(viewed.isOk()) << viewed.message();
  ASSERT_TRUE((*viewed)->hasLabels());
  EXPECT_EQ((*viewed)->labels->semantic(1), 40u);
}

TEST(ScanCatalogue, ScanWithoutLabelsIsUnlabelledAndMissingPathIsAnError) {
  test::TempDir dir;
  test::writeKittiBin(dir.file("a.bin"), {{1, 2, 3, 0.f}});
  Result<ScanCatalogue> catalogue = ScanCatalogue::open(dir.file("a.bin"));
  ASSERT_TRUE(catalogue.isOk());
  EXPECT_EQ(catalogue->state(0), ScanState{});
  Result<ScanCatalogue> missing = ScanCatalogue::open(dir.file("nope.bin"));
  ASSERT_FALSE(missing.isOk());
  EXPECT_NE(missing.message().find("nope.bin"), std::string::npos);
}

TEST(ScanCatalogue, OpensTheRealDatasetWithStatuses) {
  LPS_REQUIRE_SHARED_DATA();
  Result<ScanCatalogue> catalogue = ScanCatalogue::open(test::sharedData("semantickitti"));
  ASSERT_TRUE(catalogue.isOk()) << catalogue.message();
  ASSERT_EQ(catalogue->size(), 3u);
  EXPECT_EQ(catalogue->displayName(2), "00/000002");
  EXPECT_EQ(catalogue->find("00", "000001"), 1u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(catalogue->state(i), ScanState{true});
}

TEST(LoadViewedScan, TruncatedScanFailsWithTheFileNamed) {
  test::TempDir dir;
  const char bytes[20] = {};
  test::writeRawFile(dir.file("broken.bin"), bytes, sizeof(bytes));
  ScanEntry entry;
  entry.scan_path = dir.file("broken.bin");
  Result<ViewedScanPtr> viewed = loadViewedScan(entry);
  ASSERT_FALSE(viewed.isOk());
  EXPECT_NE(viewed.message().find("broken.bin"), std::string::npos) << viewed.message();
}

TEST(LoadViewedScan, BrokenLabelFileBecomesAWarning) {
  test::TempDir dir;
  test::writeKittiBin(dir.file("s.bin"), {{1, 0, 0, 0.f}, {2, 0, 0, 0.f}});
  const uint32_t one_label = 10;  // two points, one label
  test::writeRawFile(dir.file("s.label"), &one_label, sizeof(one_label));
  ScanEntry entry;
  entry.scan_path = dir.file("s.bin");
  entry.label_path = dir.file("s.label");
  entry.has_labels = true;
  Result<ViewedScanPtr> viewed = loadViewedScan(entry);
  ASSERT_TRUE(viewed.isOk()) << viewed.message();
  EXPECT_FALSE((*viewed)->hasLabels());
  ASSERT_FALSE((*viewed)->warnings.empty());
  EXPECT_NE((*viewed)->warnings.back().find("s.label"), std::string::npos);
}

TEST(ClassVisibility, GroundClassesOfTheKittiSchema) {
  const std::set<uint32_t> ground = groundRawClasses(kittiSchema());
  // road, parking, sidewalk, other-ground, lane-marking (learning road), terrain.
  EXPECT_EQ(ground, (std::set<uint32_t>{40, 44, 48, 49, 60, 72}));
}

TEST(ClassVisibility, HiddenClassesAndGroundMaskPoints) {
  ClassVisibility visibility({40, 72});
  const PanopticLabels labels(std::vector<uint32_t>{10, 40, 72, 50, 10 | (3u << 16)});
  EXPECT_EQ(visibility.visiblePoints(&labels, 5), (std::vector<uint8_t>{1, 1, 1, 1, 1}));
  visibility.setClassVisible(10, false);
  EXPECT_EQ(visibility.visiblePoints(&labels, 5), (std::vector<uint8_t>{0, 1, 1, 1, 0}));
  visibility.setGroundHidden(true);
  EXPECT_EQ(visibility.visiblePoints(&labels, 5), (std::vector<uint8_t>{0, 0, 0, 1, 0}));
  visibility.showAll();
  EXPECT_TRUE(visibility.hidesNothing());
  // Without labels nothing can be hidden.
  visibility.setClassVisible(50, false);
  EXPECT_EQ(visibility.visiblePoints(nullptr, 3), (std::vector<uint8_t>{1, 1, 1}));
}

TEST(ClassVisibility, CountsPointsPerClass) {
  const PanopticLabels labels(std::vector<uint32_t>{10, 40, 40, 10 | (2u << 16), 72});
  const auto counts = countPointsPerClass(labels);
  EXPECT_EQ(counts, (std::map<uint32_t, std::size_t>{{10, 2}, {40, 2}, {72, 1}}));
}

TEST(InstanceBoxes, HandWorkedBoxesOfThingInstancesOnly) {
  Scan scan;
  scan.points = {{0, 0, 0, 0}, {2, 1, 1, 0}, {1, -1, 3, 0},
                 {5, 5, 5, 0}, {9, 9, 9, 0}, {7, 7, 7, 0}};
  // car 1 = points 0-2, person 4 = point 3, road with an instance id (stuff: no box),
  // car without instance (no box).
  const PanopticLabels labels(
      std::vector<uint32_t>{PanopticLabels::compose(10, 1), PanopticLabels::compose(10, 1),
                            PanopticLabels::compose(10, 1), PanopticLabels::compose(30, 4),
                            PanopticLabels::compose(40, 9), PanopticLabels::compose(10, 0)});
  const std::vector<InstanceBox> boxes = instanceBoxes(scan, labels, kittiSchema());
  ASSERT_EQ(boxes.size(), 2u);
  EXPECT_EQ(boxes[0].semantic, 10u);
  EXPECT_EQ(boxes[0].instance, 1u);
  EXPECT_EQ(boxes[0].points, 3u);
  EXPECT_EQ(boxes[0].min, (std::array<float, 3>{0, -1, 0}));
  EXPECT_EQ(boxes[0].max, (std::array<float, 3>{2, 1, 3}));
  EXPECT_EQ(boxes[1].semantic, 30u);
  EXPECT_EQ(boxes[1].min, boxes[1].max);
  EXPECT_EQ(instanceBoxes(scan, labels, kittiSchema(), 2).size(), 1u);
}

TEST(RayPicking, PicksThePointClosestInAngleAndRespectsVisibility) {
  const std::vector<LidarPoint> points = {{10, 0.5f, 0, 0},   // 0: about 2.9 degrees off the x axis
                                          {10, 0.1f, 0, 0},   // 1: about 0.6 degrees off
                                          {-10, 0, 0, 0},     // 2: behind the origin
                                          {20, 0.2f, 0, 0}};  // 3: same angle as 1, farther
  const Ray ray{{0, 0, 0}, {1, 0, 0}};
  const double tolerance = 5.0 * M_PI / 180.0;
  EXPECT_EQ(pickPointAlongRay(points, {}, ray, tolerance), 1);  // tie with 3 goes to the nearer
  EXPECT_EQ(pickPointAlongRay(points, {1, 0, 1, 1}, ray, tolerance), 3);
  EXPECT_EQ(pickPointAlongRay(points, {1, 0, 1, 0}, ray, tolerance), 0);
  EXPECT_EQ(pickPointAlongRay(points, {1, 0, 1, 0}, ray, 1.0 * M_PI / 180.0), -1);
  const Ray backwards{{0, 0, 0}, {-2, 0, 0}};
  EXPECT_EQ(pickPointAlongRay(points, {}, backwards, tolerance), 2);
}

TEST(RayPicking, AgreesWithABruteForceAngleSearchOnARealScan) {
  LPS_REQUIRE_SHARED_DATA();
  Result<Scan> scan =
      readPointCloud(test::sharedData("semantickitti/sequences/00/velodyne/000000.bin"));
  ASSERT_TRUE(scan.isOk());
  const Ray ray{{-8, 1, 30}, {1, 0.1, -1.2}};
  const double tolerance = 0.01;
  const int32_t picked = pickPointAlongRay(scan->points, {}, ray, tolerance);
  // Independent search: smallest angle via acos of normalised vectors.
  double best = tolerance;
  int32_t expected = -1;
  const double dn = std::sqrt(1 + 0.01 + 1.44);
  for (std::size_t i = 0; i < scan->size(); ++i) {
    const LidarPoint& p = scan->points[i];
    const double v[3] = {p.x + 8.0, p.y - 1.0, p.z - 30.0};
    const double vn = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const double angle =
        std::acos(std::clamp((v[0] + 0.1 * v[1] - 1.2 * v[2]) / (vn * dn), -1.0, 1.0));
    if (angle < best) {
      best = angle;
      expected = static_cast<int32_t>(i);
    }
  }
  ASSERT_GE(expected, 0);
  EXPECT_EQ(picked, expected);
}

TEST(PixelLinks, PointsOfAPixelAndPixelsOfPoints) {
  // Three points straight ahead at different ranges and one to the left: two pixels.
  Scan scan;
  scan.points = {{10, 0, 0, 0}, {5, 0, 0, 0}, {0, 10, 0, 0}, {20, 0, 0, 0}};
  ViewedScan viewed = makeViewedScan(ScanEntry(), scan, std::nullopt,
                                     ProjectionConfig().setKind(ProjectionKind::kSpherical));
  const int ahead = viewed.image.pixelOfPoint(0);
  ASSERT_GE(ahead, 0);
  EXPECT_EQ(pointsAtPixel(viewed.image, ahead), (std::vector<int32_t>{1, 0, 3}));  // closest first
  EXPECT_TRUE(pointsAtPixel(viewed.image, -1).empty());
  const int left = viewed.image.pixelOfPoint(2);
  EXPECT_EQ(pixelsOfPoints(viewed.image, {3, 2, 0, 99}),
            (std::vector<int>{std::min(ahead, left), std::max(ahead, left)}));
}

TEST(ColourMode, NamesRoundTripAndAvailabilityFollowsTheData) {
  for (ColourMode m : allColourModes()) {
    ColourMode parsed;
    ASSERT_TRUE(parseColourMode(colourModeName(m), parsed));
    EXPECT_EQ(parsed, m);
  }
  ColourMode parsed;
  EXPECT_FALSE(parseColourMode("rainbow", parsed));

  ViewedScan scan;
  scan.scan.points = {{1, 0, 0, 0.5f}, {2, 0, 0, 1.0f}};
  EXPECT_FALSE(colourModeAvailable(ColourMode::kSemantic, scan));
  EXPECT_TRUE(colourModeAvailable(ColourMode::kRange, scan));
  EXPECT_EQ(preferredColourMode(scan), ColourMode::kRange);
  scan.labels = PanopticLabels(std::vector<uint32_t>{10, 40});
  EXPECT_TRUE(colourModeAvailable(ColourMode::kSemantic, scan));
  EXPECT_FALSE(colourModeAvailable(ColourMode::kError, scan));
  EXPECT_FALSE(colourModeAvailable(ColourMode::kConfidence, scan));
  scan.prediction = PanopticLabels(std::vector<uint32_t>{10, 48});
  scan.confidence = {0.2f, 0.9f};
  EXPECT_TRUE(colourModeAvailable(ColourMode::kError, scan));
  EXPECT_TRUE(colourModeAvailable(ColourMode::kConfidence, scan));
}

TEST(ColourMode, PointColoursAgainstHandComputedValues) {
  const LabelSchema schema = kittiSchema();
  ViewedScan scan;
  scan.scan.points = {{3, 4, 0, 0.25f}, {0, 0, 60, 1.0f}, {1, 0, 0, 0.f}};
  scan.labels = PanopticLabels(std::vector<uint32_t>{10, 40, 0});
  scan.prediction = PanopticLabels(std::vector<uint32_t>{252, 48, 40});  // moving car = car
  scan.confidence = {0.f, 0.5f, 1.f};
  const ColouringOptions options;
  const auto semantic = colourPoints(ColourMode::kSemantic, scan, schema, options);
  EXPECT_EQ(semantic[0], schema.rawColour(10));
  EXPECT_EQ(semantic[1], schema.rawColour(40));
  const auto range = colourPoints(ColourMode::kRange, scan, schema, options);
  EXPECT_EQ(range[0], rampColour(5.f / 50.f));
  EXPECT_EQ(range[1], rampColour(1.f));  // beyond the maximum range
  const auto intensity = colourPoints(ColourMode::kIntensity, scan, schema, options);
  EXPECT_EQ(intensity[0], rampColour(0.25f));
  const auto confidence = colourPoints(ColourMode::kConfidence, scan, schema, options);
  EXPECT_EQ(confidence[1], rampColour(0.5f));
  const auto error = colourPoints(ColourMode::kError, scan, schema, options);
  EXPECT_EQ(error[0], options.correct_colour);  // 252 and 10 share a learning class
  EXPECT_EQ(error[1], options.wrong_colour);    // road predicted as sidewalk
  EXPECT_EQ(error[2], options.correct_colour);  // unlabelled in the ground truth: not judged
  scan.prediction.reset();
  const auto unavailable = colourPoints(ColourMode::kError, scan, schema, options);
  EXPECT_EQ(unavailable[0], options.unavailable_colour);
}

TEST(ColourMode, PixelColoursShowTheClosestVisiblePoint) {
  Scan scan;
  scan.points = {{10, 0, 0, 0}, {5, 0, 0, 0}, {0, 10, 0, 0}};
  ViewedScan viewed = makeViewedScan(ScanEntry(), scan, std::nullopt,
                                     ProjectionConfig().setKind(ProjectionKind::kSpherical));
  const std::vector<Rgb> colours = {{1, 1, 1}, {2, 2, 2}, {3, 3, 3}};
  const Rgb empty{0, 0, 0}, hidden{9, 9, 9};
  const int ahead = viewed.image.pixelOfPoint(0);
  const int left = viewed.image.pixelOfPoint(2);
  auto all = pixelColours(viewed.image, colours, {}, empty, hidden);
  EXPECT_EQ(all[ahead], colours[1]);
  EXPECT_EQ(all[left], colours[2]);
  auto masked = pixelColours(viewed.image, colours, {1, 0, 0}, empty, hidden);
  EXPECT_EQ(masked[ahead], colours[0]);  // the closer point is hidden, the one behind shows
  EXPECT_EQ(masked[left], hidden);
  const int empty_pixel = (ahead + 7) % viewed.image.pixelCount();
  ASSERT_EQ(viewed.image.pointCountAt(empty_pixel), 0);
  EXPECT_EQ(masked[empty_pixel], empty);
}

TEST(CameraPresets, PosesLookAtTheSensorFromWhereTheyShould) {
  const CameraPresetOptions options;
  const CameraPose birds = cameraPose(CameraPreset::kBirdsEye);
  EXPECT_EQ(birds.position, (std::array<double, 3>{0, 0, options.birds_eye_height_m}));
  EXPECT_EQ(birds.view_up, (std::array<double, 3>{1, 0, 0}));
  const CameraPose driver = cameraPose(CameraPreset::kDriver);
  EXPECT_LT(driver.position[0], 0.0);  // behind the sensor
  EXPECT_GT(driver.focal_point[0], 0.0);
  const CameraPose side = cameraPose(CameraPreset::kOrbit, 90.0);
  EXPECT_NEAR(side.position[0], 0.0, 1e-9);
  EXPECT_NEAR(side.position[1], -options.orbit_radius_m, 1e-9);
  EXPECT_EQ(side.position[2], options.orbit_height_m);
}

}  // namespace
}  // namespace lps
