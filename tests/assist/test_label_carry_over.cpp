// Label carry-over: the point grid and the carried labels against brute force, ICP against a
// known rigid motion of a hand-made street, moving objects left out, the poses' relative
// transform and the score on hand-worked examples.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <map>
#include <random>

#include "model/annotation/MovingClasses.h"
#include "model/assist/CarryOverPlan.h"
#include "model/assist/CarryOverScore.h"
#include "model/assist/LabelCarryOver.h"
#include "model/assist/PointGrid.h"
#include "model/assist/ScanIcp.h"
#include "tests/assist/HandMadeGround.h"
#include "tests/support/KittiSchema.h"

namespace lps {
namespace {

Eigen::Matrix4d rigid(double yaw_deg, double pitch_deg, const Eigen::Vector3d& t) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch_deg * M_PI / 180, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix();
  m.topRightCorner<3, 1>() = t;
  return m;
}

Scan transformed(const Scan& s, const Eigen::Matrix4d& m) {
  Scan out = s;
  const std::vector<Eigen::Vector3f> p = transformedPositions(s, m);
  for (std::size_t i = 0; i < p.size(); ++i) {
    out.points[i].x = p[i].x();
    out.points[i].y = p[i].y();
    out.points[i].z = p[i].z();
  }
  return out;
}

// A street: tilted ground with a curb, two house fronts, parked boxes (cars), a pole.
test::TaggedScene street() {
  test::TaggedScene s = test::tiltedGroundWithCurb(1.73f, 0.02f, 0.15f, 5.f, 30.f, 0.5f);
  test::addBox(s, -20.f, 8.f, -1.7f, 5.f, 8.5f, 4.f, 0.25f);  // houses on the left
  test::addBox(s, 8.f, 9.f, -1.7f, 25.f, 9.5f, 5.f, 0.25f);
  test::addBox(s, -15.f, -9.f, -1.7f, 20.f, -8.5f, 3.f, 0.25f);  // on the right
  test::addBox(s, 3.f, -4.f, -1.7f, 7.5f, -2.2f, -0.2f, 0.2f);   // a car
  test::addBox(s, -6.f, 3.f, -1.6f, -1.5f, 4.8f, -0.1f, 0.2f);   // another
  test::addBox(s, 12.f, 2.f, -1.7f, 12.3f, 2.3f, 3.f, 0.1f);     // a pole
  return s;
}

TEST(PointGrid, NearestAndWithinMatchBruteForce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-3.f, 3.f);
  std::vector<Eigen::Vector3f> pts(600);
  for (auto& p : pts) p = {u(rng), u(rng), u(rng)};
  pts[5] = Eigen::Vector3f(NAN, 0, 0);
  const float radius = 0.4f;
  const PointGrid grid(pts, radius);
  std::vector<uint32_t> found;
  for (int q = 0; q < 300; ++q) {
    const Eigen::Vector3f c(u(rng), u(rng), u(rng));
    int64_t best = -1;
    float best_d2 = radius * radius;
    std::vector<uint32_t> expected;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (!pts[i].allFinite()) continue;
      const float d2 = (pts[i] - c).squaredNorm();
      if (d2 <= radius * radius) expected.push_back(static_cast<uint32_t>(i));
      if (d2 < best_d2) best_d2 = d2, best = static_cast<int64_t>(i);
    }
    EXPECT_EQ(grid.nearest(c, radius), best);
    // A nearest query may reach past its cell.
    int64_t far_best = -1;
    float far_d2 = 1.3f * 1.3f;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const float d2 = pts[i].allFinite() ? (pts[i] - c).squaredNorm() : 1e9f;
      if (d2 < far_d2) far_d2 = d2, far_best = static_cast<int64_t>(i);
    }
    EXPECT_EQ(grid.nearest(c, 1.3f), far_best);
    EXPECT_EQ(grid.nearest(c + Eigen::Vector3f(9, 0, 0), 1.3f), -1);
    grid.within(c, radius, found);
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, expected);
  }
}

TEST(ScanIcp, RecoversAKnownRigidMotionFromIdentity) {
  const Scan source = street().scan;
  // The car drove 1.2 m forward, drifted 0.15 m left and turned 3 degrees.
  const Eigen::Matrix4d truth = rigid(3.0, 0.5, {1.2, 0.15, 0.05});
  // The target's points are the source's mapped by `truth`: source -> target is `truth`.
  const Scan target = transformed(source, truth);
  const IcpResult icp = registerScans(source, target);
  const Eigen::Matrix4d d = truth.inverse() * icp.source_to_target;
  const Eigen::Vector3d translation_error = d.topRightCorner<3, 1>();
  EXPECT_LT(translation_error.norm(), 0.02);
  const Eigen::Matrix3d rotation_error = d.topLeftCorner<3, 3>();
  EXPECT_LT(Eigen::AngleAxisd(rotation_error).angle() * 180 / M_PI, 0.1);
  EXPECT_GT(icp.pairs, 1000u);
}

// Brute force: nearest source point (after the transform) closer than the range-grown
// threshold; none, or a blocked one, leaves 0.
PanopticLabels bruteForceCarry(const Scan& source, const PanopticLabels& labels, const Scan& target,
                               const Eigen::Matrix4d& m, float d0, float slope,
                               const std::vector<uint8_t>& blocked) {
  const std::vector<Eigen::Vector3f> s = transformedPositions(source, m);
  const std::vector<Eigen::Vector3f> t = scanPositions(target);
  PanopticLabels out(target.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const float limit = d0 + slope * t[i].norm();
    float best = limit * limit;
    int64_t j = -1;
    for (std::size_t k = 0; k < s.size(); ++k) {
      const float d2 = (s[k] - t[i]).squaredNorm();
      if (d2 < best) best = d2, j = static_cast<int64_t>(k);
    }
    if (j >= 0 && !blocked[j]) out.set(i, labels.raw(j));
  }
  return out;
}

TEST(LabelCarryOver, NearestLabelMatchesBruteForce) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-8.f, 8.f);
  Scan source, target;
  PanopticLabels labels(1500);
  for (int i = 0; i < 1500; ++i) {
    source.points.push_back({u(rng), u(rng), 0.3f * u(rng), 0.f});
    labels.set(i, 40 + (i % 3), 0);  // stuff only: nothing can be judged moved
  }
  for (int i = 0; i < 1200; ++i) target.points.push_back({u(rng), u(rng), 0.3f * u(rng), 0.f});
  labels.set(7, 0);  // an unlabelled source point carries nothing
  const Eigen::Matrix4d m = rigid(10.0, 0.0, {0.4, -0.3, 0.0});
  for (float slope : {0.f, 0.05f}) {
    const CarryOverOptions o =
        CarryOverOptions{}.maxDistance(0.4f).rangeSlope(slope).voteNeighbours(1);
    const CarriedLabels carried = carryLabels(source, labels, target, m, o);
    const PanopticLabels expected = bruteForceCarry(source, labels, target, m, 0.4f, slope,
                                                    std::vector<uint8_t>(source.size(), 0));
    EXPECT_EQ(carried.labels, expected) << "slope " << slope;
    std::size_t nonzero = 0;
    for (uint32_t v : expected.values()) nonzero += v != 0;
    EXPECT_EQ(carried.carried_points, nonzero);
    EXPECT_GT(nonzero, 100u);
  }
}

// The vote by brute force: where the nearest source point is within reach, the label with the
// largest sum of 1 / (d^2 + 1e-4) over the k nearest source points within reach, distances with
// heights stretched by `height_scale`.
PanopticLabels bruteForceVote(const Scan& source, const PanopticLabels& labels, const Scan& target,
                              const Eigen::Matrix4d& m, float reach, int k, float height_scale) {
  const std::vector<Eigen::Vector3f> s = transformedPositions(source, m);
  const std::vector<Eigen::Vector3f> t = scanPositions(target);
  const Eigen::Vector3f stretch(1, 1, height_scale);
  PanopticLabels out(target.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    std::vector<std::pair<float, std::size_t>> plain, stretched;
    for (std::size_t j = 0; j < s.size(); ++j) {
      plain.push_back({(s[j] - t[i]).squaredNorm(), j});
      stretched.push_back({(s[j] - t[i]).cwiseProduct(stretch).squaredNorm(), j});
    }
    std::sort(plain.begin(), plain.end());
    if (plain[0].first >= reach * reach) continue;
    std::sort(stretched.begin(), stretched.end());
    std::map<uint32_t, double> votes;
    for (int n = 0; n < k && stretched[n].first < reach * reach; ++n) {
      votes[labels.raw(stretched[n].second)] += 1.0 / (stretched[n].first + 1e-4);
    }
    uint32_t best = labels.raw(plain[0].second);
    double most = 0;
    for (const auto& [label, v] : votes) {
      if (v > most) most = v, best = label;
    }
    out.set(i, best);
  }
  return out;
}

TEST(LabelCarryOver, VoteMatchesBruteForce) {
  // Road, sidewalk 0.15 m higher beyond y = 0, and a wall: the rows of the two scans lie apart.
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> jitter(-0.05f, 0.05f);
  Scan source, target;
  std::vector<uint32_t> values;
  for (float x = -6; x < 6; x += 0.3f) {
    for (float y = -4; y < 4; y += 0.5f) {
      const bool sidewalk = y > 0;
      source.points.push_back({x + jitter(rng), y, sidewalk ? -1.58f : -1.73f, 0.f});
      values.push_back(sidewalk ? 48 : 40);
      target.points.push_back({x + 0.11f, y + 0.23f, (y + 0.23f > 0 ? -1.58f : -1.73f), 0.f});
    }
    for (float z = -1.5f; z < 1; z += 0.4f) {
      source.points.push_back({x, 4.2f, z, 0.f});
      values.push_back(50);
      target.points.push_back({x + 0.13f, 4.25f, z + 0.2f, 0.f});
    }
  }
  const PanopticLabels labels(values);
  const Eigen::Matrix4d m = rigid(2.0, 0.0, {0.2, -0.1, 0.0});
  for (const auto& [k, scale] : {std::pair<int, float>{15, 3.f}, {5, 1.f}, {8, 6.f}}) {
    const CarryOverOptions o =
        CarryOverOptions{}.rangeSlope(0).maxDistance(0.8f).voteNeighbours(k).heightScale(scale);
    const CarriedLabels carried = carryLabels(source, labels, target, m, o);
    EXPECT_EQ(carried.labels, bruteForceVote(source, labels, target, m, 0.8f, k, scale))
        << "k " << k << ", height scale " << scale;
  }
  // The case is one where the vote and the nearest point disagree somewhere.
  const CarryOverOptions nearest = CarryOverOptions{}.rangeSlope(0).maxDistance(0.8f);
  EXPECT_NE(
      carryLabels(source, labels, target, m, nearest).labels,
      carryLabels(source, labels, target, m, CarryOverOptions(nearest).voteNeighbours(1)).labels);
}

TEST(LabelCarryOver, MovingObjectsAreNotCarried) {
  test::TaggedScene scene = street();
  const std::size_t statics = scene.scan.size();
  PanopticLabels labels(statics, PanopticLabels::compose(40, 0));  // road
  Scan source = scene.scan;
  // A parked car (instance 1), a car that drives off (instance 2, labelled static car: only its
  // motion tells) and a car labelled moving-car (252, instance 3) that stays where it is.
  const auto addCar = [&](Scan& s, float x, float y, std::vector<uint32_t>* l, uint32_t raw) {
    test::TaggedScene box;
    test::addBox(box, x, y, -1.7f, x + 4.f, y + 1.8f, -0.3f, 0.2f);
    for (const LidarPoint& p : box.scan.points) {
      s.points.push_back(p);
      if (l) l->push_back(raw);
    }
  };
  std::vector<uint32_t> values = labels.values();
  addCar(source, 10.f, -3.5f, &values, PanopticLabels::compose(10, 1));
  addCar(source, -12.f, 1.f, &values, PanopticLabels::compose(10, 2));
  addCar(source, 15.f, 2.f, &values, PanopticLabels::compose(252, 3));
  labels = PanopticLabels(values);
  // The target: the same scene from the same place, car 2 now 6 m further on.
  Scan target = scene.scan;
  addCar(target, 10.f, -3.5f, nullptr, 0);
  addCar(target, -6.f, 1.f, nullptr, 0);
  addCar(target, 15.f, 2.f, nullptr, 0);
  const std::size_t car_points = (target.size() - statics) / 3;

  const CarriedLabels carried =
      carryLabels(source, labels, target, Eigen::Matrix4d::Identity(), CarryOverOptions{});
  ASSERT_EQ(carried.moved_instances.size(), 1u);
  EXPECT_EQ(PanopticLabels::instanceOf(carried.moved_instances[0]), 2u);
  EXPECT_EQ(carried.moving_points, car_points);
  for (std::size_t i = 0; i < statics; ++i) ASSERT_EQ(carried.labels.raw(i), labels.raw(i)) << i;
  for (std::size_t k = 0; k < car_points; ++k) {
    EXPECT_EQ(carried.labels.raw(statics + k), PanopticLabels::compose(10, 1));
    EXPECT_NE(carried.labels.instance(statics + car_points + k), 2u);
    EXPECT_EQ(carried.labels.raw(statics + 2 * car_points + k), 0u);
  }

  // Without the check every label goes, moving-car included.
  const CarriedLabels plain = carryLabels(source, labels, target, Eigen::Matrix4d::Identity(),
                                          CarryOverOptions{}.skipMoving(false));
  EXPECT_TRUE(plain.moved_instances.empty());
  EXPECT_EQ(plain.labels.raw(statics + 2 * car_points), PanopticLabels::compose(252, 3));
}

TEST(LabelCarryOver, PosesGiveTheRelativeTransformBothWays) {
  Poses poses = {rigid(0, 0, {0, 0, 0}), rigid(5, 0, {1, 0, 0}), rigid(12, 1, {2, 0.5, 0.1})};
  auto forward = sourceToTargetFromPoses(poses, 0, 2);
  ASSERT_TRUE(forward) << forward.message();
  EXPECT_TRUE(forward->isApprox(poses[2].inverse() * poses[0], 1e-12));
  auto backward = sourceToTargetFromPoses(poses, 2, 1);
  ASSERT_TRUE(backward) << backward.message();
  EXPECT_TRUE(backward->isApprox(poses[1].inverse() * poses[2], 1e-12));
  EXPECT_FALSE(sourceToTargetFromPoses(poses, 0, 3));
}

TEST(CarryOverScore, HandWorkedExample) {
  const LabelSchema& schema = test::kittiSchema();
  // Truth: 4 car (10, id 1), 4 road (40), 2 unlabelled (0).
  const uint32_t car = PanopticLabels::compose(10, 1), road = 40;
  PanopticLabels truth({car, car, car, car, road, road, road, road, 0, 0});
  // Carried: 3 cars right, one car left unlabelled, one road called car with id 1, one car
  // point with the wrong id; the unlabelled points stay unlabelled.
  PanopticLabels carried({car, car, car, 0, car, road, road, road, 0, 0});
  carried.set(2, PanopticLabels::compose(10, 2));
  auto s = scoreCarryOver(carried, truth, schema);
  ASSERT_TRUE(s) << s.message();
  EXPECT_EQ(s->same_label, 7u);  // points 0, 1, 5, 6, 7, 8, 9
  EXPECT_DOUBLE_EQ(s->accuracy, 0.7);
  // car: hit 3 (points 0-2), truth 4, predicted 4 -> 3 / 5; road: hit 3, truth 4, pred 3 -> 3/4.
  ASSERT_EQ(s->class_iou.size(), 2u);
  EXPECT_DOUBLE_EQ(s->miou, (0.6 + 0.75) / 2);
}

TEST(CarryOverPlan, KeepsTheAnnotatorsLabelsUnlessToldAndSkipsLockedPoints) {
  const uint32_t car = PanopticLabels::compose(10, 3);
  // Point: 0 nothing carried, 1 carried onto unlabelled, 2 carried onto the annotator's class,
  // 3 carried label equal to the current one, 4 carried onto a locked point.
  const PanopticLabels carried({0, 40, car, 48, 72});
  const PanopticLabels current({50, 0, 44, 48, 0});
  const CarryOverPlan keep = planCarryOver(carried, current, false);
  EXPECT_EQ(keep.points, (std::vector<uint32_t>{1, 4}));
  EXPECT_EQ(keep.labels, (std::vector<uint32_t>{40, 72}));
  EXPECT_EQ(keep.kept_labelled, 1u);
  const CarryOverPlan replace = planCarryOver(carried, current, true, {1, 1, 1, 1, 0});
  EXPECT_EQ(replace.points, (std::vector<uint32_t>{1, 2}));
  EXPECT_EQ(replace.labels, (std::vector<uint32_t>{40, car}));
  EXPECT_EQ(replace.kept_labelled, 0u);
  EXPECT_TRUE(planCarryOver(PanopticLabels(2), current, true).points.empty());  // sizes differ
}

}  // namespace
}  // namespace lps
