// Ground segmentation on hand-made scenes whose ground is known by construction, the scoring
// protocol on a hand-worked example, and the real labelled scans as a floor.

#include <gtest/gtest.h>

#include "model/assist/GroundLabelPlan.h"
#include "model/assist/GroundScore.h"
#include "model/assist/GroundSegmentation.h"
#include "model/io/SemanticKittiDataset.h"
#include "tests/assist/BeamScene.h"
#include "tests/assist/HandMadeGround.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

GroundScore scoreAgainst(const std::vector<uint8_t>& said, const std::vector<uint8_t>& truth) {
  GroundScore s;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth[i] && said[i]) ++s.true_positives;
    if (!truth[i] && said[i]) ++s.false_positives;
    if (truth[i] && !said[i]) ++s.false_negatives;
  }
  return s;
}

TEST(GroundSegmentation, TiltedPlaneWithCurbIsGroundAndTheBoxesAreNot) {
  test::TaggedScene scene = test::tiltedGroundWithCurb();
  // A car body 0.35 m over the road (ground at x = 12 is at -1.13) and a kiosk standing 0.3 m
  // over the sidewalk (at x = -16: -1.73 - 0.8 + 0.15 = -2.38).
  test::addBox(scene, 8.f, -3.f, -0.78f, 12.f, -1.2f, 0.4f);
  test::addBox(scene, -20.f, 6.f, -2.05f, -16.f, 9.f, 1.f);
  const GroundSegmentation g = segmentGround(scene.scan);
  ASSERT_EQ(g.is_ground.size(), scene.scan.size());
  const GroundScore s = scoreAgainst(g.is_ground, scene.is_ground);
  EXPECT_GE(s.recall(), 0.98) << s.false_negatives << " ground points missed";
  EXPECT_EQ(s.false_positives, 0u);
}

TEST(GroundSegmentation, EstimatesTheSensorHeightFromTheGroundNearTheCar) {
  for (float h : {1.2f, 1.73f, 2.5f}) {
    const test::TaggedScene scene = test::tiltedGroundWithCurb(h, 0.f, 0.f);
    EXPECT_NEAR(segmentGround(scene.scan).sensor_height, h, 1e-3f) << h;
  }
}

TEST(GroundSegmentation, EveryPlanePointIsGroundOnAFlatFloor) {
  const test::TaggedScene scene = test::tiltedGroundWithCurb(1.73f, 0.f, 0.f);
  const GroundSegmentation g = segmentGround(scene.scan);
  EXPECT_EQ(g.groundCount(), scene.scan.size());
  for (const GroundPlane& p : g.bins) {
    if (p.points == 0) continue;
    EXPECT_NEAR(p.nz, 1.f, 1e-4f);
    EXPECT_NEAR(p.d, 1.73f, 1e-3f);  // z = -1.73: 0 x + 0 y + 1 z + 1.73 = 0
  }
}

TEST(GroundSegmentation, AWallIsNeverGround) {
  test::TaggedScene scene;
  // Only a wall 6 m ahead, 4 m high: every bin that sees it holds a vertical plane.
  for (float y = -10.f; y <= 10.f; y += 0.05f) {
    for (float z = -1.73f; z <= 2.3f; z += 0.05f) test::addPoint(scene, 6.f, y, z, false);
  }
  EXPECT_EQ(
      segmentGround(scene.scan, GroundSegmentationOptions().sensorHeight(1.73f)).groundCount(), 0u);
}

TEST(GroundSegmentation, AnElevatedUnevenPlaneNearTheSensorIsRefused) {
  test::TaggedScene scene = test::tiltedGroundWithCurb(1.73f, 0.f, 0.f, 0.f, 30.f);
  // Only the part of the floor away from a bush-top: an upright but bumpy surface 1.2 m above
  // the ground, 4 to 7 m ahead, with nothing below it that the sensor could see.
  test::TaggedScene with_bush;
  for (std::size_t i = 0; i < scene.scan.size(); ++i) {
    const LidarPoint& p = scene.scan.points[i];
    if (p.x > 3.f && p.x < 8.f && std::abs(p.y) < 3.f) continue;
    test::addPoint(with_bush, p.x, p.y, p.z, true);
  }
  for (float x = 4.f; x < 7.f; x += 0.05f) {
    for (float y = -2.f; y < 2.f; y += 0.05f) {
      const float bump = 0.15f * std::sin(7 * x) * std::cos(5 * y);
      test::addPoint(with_bush, x, y, -1.73f + 1.2f + bump, false);
    }
  }
  const GroundSegmentation g = segmentGround(with_bush.scan);
  const GroundScore s = scoreAgainst(g.is_ground, with_bush.is_ground);
  EXPECT_EQ(s.false_positives, 0u);
  EXPECT_GE(s.recall(), 0.99);
}

TEST(GroundSegmentation, APlaneOfABinsLowestFewPointsIsNotGround) {
  // Far out (zone 3, ring 2 of 4, r 26.9 to 31.7 m, sector 0 to 6.7 degrees: no elevation
  // check), in one bin whose floor is hidden: a building's front from 2 m up, and below it a
  // ledge of 6 points 1.5 m over the floor. Its lowest points seed a level plane that holds the
  // ledge alone, fewer points than a bin needs for a plane (4 of them were ground before).
  const float kPi = 3.14159265f;
  const auto inTheBin = [&](float x, float y) {
    const float r = std::hypot(x, y), az = std::atan2(y, x) * 180.f / kPi;
    return r >= 26.8f && r < 31.8f && az >= -0.2f && az < 6.9f;
  };
  const test::TaggedScene floor = test::tiltedGroundWithCurb(1.73f, 0.f, 0.f, 0.f, 50.f);
  test::TaggedScene scene;
  for (std::size_t i = 0; i < floor.scan.size(); ++i) {
    const LidarPoint& p = floor.scan.points[i];
    if (!inTheBin(p.x, p.y)) test::addPoint(scene, p.x, p.y, p.z, true);
  }
  const std::size_t first_thing = scene.scan.size();
  for (int k = 0; k < 6; ++k) {
    test::addPoint(scene, 28.9f + 0.15f * (k % 3), 1.6f + 0.15f * (k / 3), -0.23f, false);
  }
  for (float y = 1.3f; y <= 2.3f; y += 0.05f) {
    for (float z = 0.27f; z <= 2.3f; z += 0.05f) test::addPoint(scene, 29.4f, y, z, false);
  }
  for (std::size_t i = first_thing; i < scene.scan.size(); ++i) {
    ASSERT_TRUE(inTheBin(scene.scan.points[i].x, scene.scan.points[i].y));
  }
  const GroundSegmentationOptions options = GroundSegmentationOptions().sensorHeight(1.73f);
  const GroundSegmentation g = segmentGround(scene.scan, options);
  const GroundScore s = scoreAgainst(g.is_ground, scene.is_ground);
  EXPECT_EQ(s.false_positives, 0u);
  EXPECT_GE(s.recall(), 0.99);
  // The same ledge with as many points as a bin needs for a plane is a (raised) ground plane:
  // the rule counts the plane's points, it does not refuse raised planes as such.
  test::TaggedScene wider = scene;
  for (int k = 6; k < options.min_bin_points; ++k) {
    test::addPoint(wider, 28.9f + 0.15f * (k % 3), 1.6f + 0.15f * (k / 3), -0.23f, false);
  }
  const GroundSegmentation w = segmentGround(wider.scan, options);
  std::size_t ledge_ground = 0;
  for (std::size_t i = first_thing; i < wider.scan.size(); ++i) {
    const LidarPoint& p = wider.scan.points[i];
    ledge_ground += w.is_ground[i] && std::abs(p.z + 0.23f) < 1e-4f;
  }
  EXPECT_EQ(ledge_ground, static_cast<std::size_t>(options.min_bin_points));
}

TEST(GroundSegmentation, TheFootOfAWallIsNotGroundButTheFloorBesideItIs) {
  test::TaggedScene scene = test::tiltedGroundWithCurb(1.73f, 0.f, 0.f, 0.f, 30.f, 0.2f);
  // A low wall 8 m ahead standing on the floor, 21 columns of points from 3 cm above the floor
  // up to 1 m: its lowest rows (3, 7, 11 cm) lie inside the plane's 12.5 cm band.
  const int columns = 21;
  for (int k = 0; k < columns; ++k) {
    for (float z = 0.03f; z <= 1.f; z += 0.04f) {
      test::addPoint(scene, 8.f, -1.f + 0.1f * k, -1.73f + z, false);
    }
  }
  const GroundScore with_feet = scoreAgainst(segmentGround(scene.scan).is_ground, scene.is_ground);
  const GroundScore without =
      scoreAgainst(segmentGround(scene.scan, GroundSegmentationOptions().footCell(0.f)).is_ground,
                   scene.is_ground);
  EXPECT_GE(without.false_positives, 3u * columns);
  // With the column check only the 3 cm row stays (within foot_lift of the floor).
  EXPECT_LE(with_feet.false_positives, 1u * columns);
  EXPECT_EQ(with_feet.false_negatives, without.false_negatives);  // the floor stays whole
  EXPECT_GE(with_feet.recall(), 0.999);
}

TEST(GroundSegmentation, WallFeetNearAndFarAreNotGroundAlongTheBeams) {
  // Ray-cast by a 64-beam sensor: the tilted ground with a curb, a wall 10 m ahead, a car body
  // 0.25 m over the road 15 m behind, a building front 55 m to the left.
  test::BeamScene s;
  s.top_degrees = -2.f;
  s.max_range = 80.f;
  s.azimuths = 2048;
  const float wall = s.groundHeight(10.f, 0.f), car = s.groundHeight(-15.f, 0.f);
  s.boxes.push_back({10.f, -3.f, wall - 0.5f, 10.3f, 3.f, wall + 2.f});
  s.boxes.push_back({-17.f, -1.f, car + 0.25f, -15.f, 1.f, car + 1.5f});
  s.boxes.push_back({-20.f, 55.f, s.groundHeight(0.f, 55.f) - 0.5f, 20.f, 60.f, 5.f});
  const std::vector<test::BeamHit> hits = test::castBeams(s);
  std::vector<uint8_t> truth(hits.size());
  for (std::size_t i = 0; i < hits.size(); ++i) truth[i] = hits[i].box < 0;
  const Scan scan = test::scanOf(hits, false);
  const std::vector<uint8_t> with_beams = segmentGround(scan).is_ground;
  const std::vector<uint8_t> without =
      segmentGround(scan, GroundSegmentationOptions().uprightLeanDegrees(0.f)).is_ground;
  const GroundScore on = scoreAgainst(with_beams, truth), off = scoreAgainst(without, truth);
  EXPECT_GE(off.false_positives, 100u);  // the band takes in the feet of all three
  EXPECT_LE(on.false_positives * 5, off.false_positives);
  EXPECT_GE(on.recall(), 0.99);
  // The only ground lost is what has an upright surface straight above it: the road within
  // 5 cm of the wall (10 to 10.3 m ahead, 3 m either side) and the curb's riser.
  for (std::size_t i = 0; i < hits.size(); ++i) {
    if (!truth[i] || !without[i] || with_beams[i]) continue;
    const LidarPoint& p = hits[i].point;
    const bool wall_base = p.x > 9.95f && p.x < 10.35f && std::abs(p.y) < 3.05f;
    const bool riser = std::abs(p.y - s.curb_y) < 0.03f;
    EXPECT_TRUE(wall_base || riser) << p.x << " " << p.y << " " << p.z;
  }
}

TEST(GroundSegmentation, NonFiniteAndFarPointsAreNotGround) {
  test::TaggedScene scene = test::tiltedGroundWithCurb(1.73f, 0.f, 0.f, 0.f, 20.f);
  const float nan = std::nanf("");
  scene.scan.points.push_back({nan, 1.f, -1.73f, 0.f});
  scene.scan.points.push_back({500.f, 0.f, -1.73f, 0.f});
  scene.scan.points.push_back({0.5f, 0.5f, -1.73f, 0.f});  // inside min_range: the car itself
  const GroundSegmentation g = segmentGround(scene.scan);
  const std::size_t n = scene.scan.size();
  EXPECT_EQ(g.is_ground[n - 3], 0);
  EXPECT_EQ(g.is_ground[n - 2], 0);
  EXPECT_EQ(g.is_ground[n - 1], 0);
  EXPECT_EQ(segmentGround(Scan()).groundCount(), 0u);
}

TEST(GroundScore, FollowsThePaperProtocolOnAHandWorkedExample) {
  // road, sidewalk, terrain, lane-marking, car, building, vegetation, vegetation, unlabelled
  const PanopticLabels labels(
      std::vector<uint32_t>{40, 48, 72, 60, 10 | (3u << 16), 50, 70, 70, 0});
  const std::vector<uint8_t> mask = {1, 1, 0, 1, 1, 0, 1, 0, 0};
  auto s = scoreGround(mask, labels);
  ASSERT_TRUE(s) << s.message();
  EXPECT_EQ(s->true_positives, 3u);   // road, sidewalk, lane-marking
  EXPECT_EQ(s->false_negatives, 1u);  // terrain
  EXPECT_EQ(s->false_positives, 1u);  // car; vegetation is not scored
  EXPECT_EQ(s->true_negatives, 2u);   // building, unlabelled
  EXPECT_DOUBLE_EQ(s->precision(), 0.75);
  EXPECT_DOUBLE_EQ(s->recall(), 0.75);
  EXPECT_DOUBLE_EQ(s->f1(), 0.75);
  EXPECT_FALSE(scoreGround({1, 0}, labels));
}

TEST(GroundScore, CanLeaveUnlabelledPointsOutAsPatchworkPlusPlusScriptDoes) {
  // road, road, sidewalk, unlabelled, outlier, building, unlabelled
  const PanopticLabels labels(std::vector<uint32_t>{40, 40, 48, 0, 1, 50, 0});
  const std::vector<uint8_t> mask = {1, 1, 0, 1, 1, 1, 0};
  auto s = scoreGround(mask, labels);
  ASSERT_TRUE(s) << s.message();
  EXPECT_EQ(s->true_positives, 2u);
  EXPECT_EQ(s->false_positives, 3u);  // unlabelled, outlier, building
  EXPECT_EQ(s->unlabelled_positives, 2u);
  EXPECT_DOUBLE_EQ(s->precision(), 2.0 / 5.0);
  EXPECT_DOUBLE_EQ(s->precisionWithoutUnlabelled(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s->recall(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s->f1WithoutUnlabelled(), 2.0 / 3.0);
  GroundScore twice = *s;
  twice += *s;
  EXPECT_EQ(twice.unlabelled_positives, 4u);
}

TEST(GroundLabelPlan, KeepsPredictedGroundClassesAndSkipsLockedPoints) {
  const std::vector<uint8_t> ground = {1, 1, 1, 0, 1};
  const PanopticLabels prediction(std::vector<uint32_t>{40, 10, 72, 48, 44});
  const GroundLabelPlan all = planGroundLabels(ground, 49, nullptr);
  EXPECT_EQ(all.points, (std::vector<uint32_t>{0, 1, 2, 4}));
  EXPECT_EQ(all.labels, (std::vector<uint32_t>{49, 49, 49, 49}));
  const GroundLabelPlan split = planGroundLabels(ground, 49, &prediction, {1, 1, 1, 1, 0});
  EXPECT_EQ(split.points, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(split.labels, (std::vector<uint32_t>{40, 49, 72}));
}

TEST(GroundSegmentationRealData, ScoresWellOnTheLabelledScans) {
  LPS_REQUIRE_SHARED_DATA();
  auto dataset = SemanticKittiDataset::open(test::sharedData("semantickitti"), {"00"});
  ASSERT_TRUE(dataset) << dataset.message();
  GroundScore total;
  for (const ScanEntry& e : dataset->allScans()) {
    auto scan = SemanticKittiDataset::loadScan(e);
    ASSERT_TRUE(scan) << scan.message();
    auto labels = SemanticKittiDataset::loadLabels(e, scan->size());
    ASSERT_TRUE(labels) << labels.message();
    total += *scoreGround(segmentGround(*scan).is_ground, *labels);
  }
  // A floor well under the measured figures in README, so that a regression shows.
  EXPECT_GT(total.f1(), 0.97);
}

}  // namespace
}  // namespace lps
