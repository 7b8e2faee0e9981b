// The simulated HDL-64E against its data sheet and against the real KITTI scan: beam table,
// file order (rows top-down, yaw rising from ~0 to 360 within a row), the hood gap.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "model/io/PointCloudReaders.h"
#include "model/projection/ProjectionMethods.h"
#include "model/simulation/LidarSensorModel.h"
#include "model/simulation/SequenceSimulator.h"
#include "model/simulation/VehicleBodyMask.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

double yawOf(const LidarPoint& p) {
  double yaw = std::atan2(p.y, p.x) / kDegree;
  return yaw < 0 ? yaw + 360.0 : yaw;
}

// Per row (as unfolded): median elevation, first yaw, share of increasing yaw steps, count and
// the smallest angular distance of any point to straight ahead.
struct RowPattern {
  double median_elevation = 0;
  double first_yaw = 0;
  double increasing_share = 0;
  double closest_to_ahead = 0;
  std::size_t points = 0;
};

std::vector<RowPattern> rowPatterns(const Scan& scan) {
  const PixelAssignment a = unfoldScan(scan);
  std::vector<std::vector<std::size_t>> rows(a.rows_found);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (a.row[i] >= 0) rows[a.row[i]].push_back(i);
  }
  std::vector<RowPattern> out;
  for (const auto& idx : rows) {
    RowPattern r;
    r.points = idx.size();
    if (idx.empty()) {
      out.push_back(r);
      continue;
    }
    std::vector<double> el;
    std::size_t up = 0;
    r.closest_to_ahead = 180.0;
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const LidarPoint& p = scan.points[idx[k]];
      el.push_back(std::atan2(p.z, std::hypot(p.x, p.y)) / kDegree);
      const double yaw = yawOf(p);
      r.closest_to_ahead = std::min(r.closest_to_ahead, std::min(yaw, 360.0 - yaw));
      if (k > 0 && yaw > yawOf(scan.points[idx[k - 1]])) ++up;
    }
    std::nth_element(el.begin(), el.begin() + el.size() / 2, el.end());
    r.median_elevation = el[el.size() / 2];
    r.first_yaw = yawOf(scan.points[idx.front()]);
    r.increasing_share = idx.size() > 1 ? double(up) / double(idx.size() - 1) : 1.0;
    out.push_back(r);
  }
  return out;
}

// The properties both the real and the simulated file must have.
void expectKittiPattern(const std::vector<RowPattern>& rows, const char* what) {
  ASSERT_EQ(rows.size(), 64u) << what;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    EXPECT_GT(rows[r].points, 1000u) << what << " row " << r;
    EXPECT_LT(rows[r].points, 2300u) << what << " row " << r;
    // Motion-corrected points at depth edges may step back a little (simulated rows: >= 0.977).
    EXPECT_GE(rows[r].increasing_share, 0.97) << what << " row " << r;
    EXPECT_LT(rows[r].first_yaw, 25.0) << what << " row " << r;
    if (r > 0) {
      EXPECT_LT(rows[r].median_elevation, rows[r - 1].median_elevation) << what << r;
    }
  }
  EXPECT_GT(rows[0].median_elevation, 1.5) << what;
  EXPECT_LT(rows[63].median_elevation, -23.0) << what;
  // Hood: the lowest rows see nothing within 10 degrees of straight ahead, upper rows do.
  for (std::size_t r = 59; r < 64; ++r) EXPECT_GT(rows[r].closest_to_ahead, 10.0) << what << r;
  EXPECT_LT(rows[20].closest_to_ahead, 1.0) << what;
}

TEST(LidarSensorModel, BeamTableFollowsTheHdl64eLayout) {
  const auto e = LidarSensorModel().beamElevationsDegrees();
  ASSERT_EQ(e.size(), 64u);
  EXPECT_NEAR(e.front(), 2.5, 0.1);
  EXPECT_NEAR(e.back(), -23.8, 0.2);
  for (int b = 1; b < 32; ++b) EXPECT_NEAR(e[b - 1] - e[b], 1.0 / 3.0, 0.11) << b;
  for (int b = 33; b < 64; ++b) EXPECT_NEAR(e[b - 1] - e[b], 0.5, 0.11) << b;
  EXPECT_EQ(e, LidarSensorModel().beamElevationsDegrees());  // a fixed calibration
}

TEST(LidarSensorModel, HoodBlocksOnlyLowBeamsAhead) {
  const LidarSensorModel s;
  EXPECT_TRUE(s.hoodBlocks(-23.5, 5.0));
  EXPECT_TRUE(s.hoodBlocks(-23.5, 355.0));
  EXPECT_FALSE(s.hoodBlocks(-23.5, 90.0));
  EXPECT_FALSE(s.hoodBlocks(-10.0, 0.0));
  EXPECT_EQ(s.firingsPerRevolution(), 2000);
}

TEST(LidarSensorModel, RealKittiScanHasThePatternTheSimulatorWrites) {
  LPS_REQUIRE_SHARED_DATA();
  auto real = readKittiBin(test::sharedData("semantickitti/sequences/00/velodyne/000000.bin"));
  ASSERT_TRUE(real) << real.message();
  const auto real_rows = rowPatterns(*real);
  expectKittiPattern(real_rows, "real");

  const SequenceSimulator sim(SequenceSimulationOptions().setScans(1).setSeed(3), 0);
  const auto sim_rows = rowPatterns(sim.simulateScan(0).scan);
  expectKittiPattern(sim_rows, "simulated");
  // Beam by beam the simulated elevations match the real file's row medians.
  ASSERT_EQ(sim_rows.size(), real_rows.size());
  for (std::size_t r = 0; r < 64; ++r) {
    EXPECT_NEAR(sim_rows[r].median_elevation, real_rows[r].median_elevation, 0.45) << r;
  }
}

}  // namespace
}  // namespace lps

namespace lps {
namespace {

TEST(KittiBodyMask, BlocksTheBonnetBootAndMastOnTheLowestBeamsOnly) {
  // Hand-read from the measured table: sector k covers [4k, 4k + 4) degrees.
  EXPECT_EQ(kittiBodyBlockedShare(63, 2.0), 1.0);     // bonnet, straight ahead
  EXPECT_EQ(kittiBodyBlockedShare(63, 358.0), 1.0);   // bonnet, just right of ahead
  EXPECT_EQ(kittiBodyBlockedShare(63, 90.0), 0.0);    // left side is free
  EXPECT_EQ(kittiBodyBlockedShare(50, 202.0), 1.0);   // rear post (sector 50)
  EXPECT_EQ(kittiBodyBlockedShare(50, 206.0), 0.0);   // just beside it (sector 51)
  EXPECT_EQ(kittiBodyBlockedShare(50, 162.0), 0.5);   // the other post, partly (sector 40)
  EXPECT_EQ(kittiBodyBlockedShare(48, 295.0), 1.0);   // mast on the right (sector 73)
  EXPECT_EQ(kittiBodyBlockedShare(39, 180.0), 0.0);   // beams above 40 see over the car
  EXPECT_EQ(kittiBodyBlockedShare(63, -358.0), 1.0);  // yaw wraps
  // The sensor model uses the mask for 64 beams and the hood model otherwise.
  LidarSensorModel sensor;
  EXPECT_EQ(sensor.bodyBlockedShare(50, -15.0, 202.0), 1.0);
  sensor.kittiBodyMask(false);
  EXPECT_EQ(sensor.bodyBlockedShare(50, -15.0, 202.0), 0.0);
  EXPECT_EQ(sensor.bodyBlockedShare(63, -23.5, 5.0), 1.0);
}

}  // namespace
}  // namespace lps
