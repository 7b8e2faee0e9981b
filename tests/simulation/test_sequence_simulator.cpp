// A simulated 20-scan sequence as a whole: labels, unfolding, instances, class shares, files.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "model/io/AtomicFile.h"
#include "model/io/ResourcePaths.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/projection/ProjectionMethods.h"
#include "model/schema/LabelSchema.h"
#include "model/simulation/SequenceSimulator.h"
#include "tests/support/KittiSchema.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

constexpr int kScans = 20;

class SimulatedSequence : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    simulator_ = new SequenceSimulator(SequenceSimulationOptions().setScans(kScans).setSeed(1), 0);
    scans_ = new std::vector<SimulatedScan>();
    for (int i = 0; i < kScans; ++i) scans_->push_back(simulator_->simulateScan(i));
  }
  static void TearDownTestSuite() {
    delete scans_;
    delete simulator_;
  }
  static const std::vector<SimulatedScan>& scans() { return *scans_; }
  static const SequenceSimulator& simulator() { return *simulator_; }

 private:
  static SequenceSimulator* simulator_;
  static std::vector<SimulatedScan>* scans_;
};
SequenceSimulator* SimulatedSequence::simulator_ = nullptr;
std::vector<SimulatedScan>* SimulatedSequence::scans_ = nullptr;

TEST_F(SimulatedSequence, EveryPointHasALabelAndAFinitePosition) {
  for (const auto& s : scans()) {
    EXPECT_EQ(s.labels.size(), s.scan.size());
    EXPECT_GT(s.scan.size(), 90000u);
    EXPECT_LT(s.scan.size(), 135000u);
    EXPECT_EQ(s.scan.countNonFinite(), 0u);
    for (const auto& p : s.scan.points) {
      const float r = p.range();
      ASSERT_GT(r, 1.0f);
      ASSERT_LT(r, 80.0f);
    }
  }
}

TEST_F(SimulatedSequence, UnfoldingRecovers64RowsOnEveryScan) {
  for (std::size_t k = 0; k < scans().size(); ++k) {
    const PixelAssignment a = unfoldScan(scans()[k].scan);
    EXPECT_EQ(a.rows_found, 64) << "scan " << k;
    // The unfolded row of each point is the laser that fired it.
    for (std::size_t i = 0; i < a.row.size(); ++i) {
      ASSERT_EQ(a.row[i], scans()[k].beams[i]) << "scan " << k << " point " << i;
    }
  }
}

TEST_F(SimulatedSequence, GroundPointsLieOnTheRelief) {
  // Independent of the ray caster: put each road point back into the world with the ego pose
  // and compare its height with the relief's. The sensor rides 1.73 m above the ground.
  const GroundRelief& relief = simulator().scene().relief;
  ASSERT_NE(relief.options().grade, 0.0);
  double lowest = 0.0, highest = 0.0;
  std::size_t standing = 0, sunk = 0;
  for (int k = 0; k < kScans; ++k) {
    const SimulatedScan& s = scans()[k];
    const GroundPose pose = simulator().egoPose(k);
    const double c = std::cos(pose.heading), sn = std::sin(pose.heading);
    const double sensor_z = relief.height(pose.x, pose.y) + 1.73;
    for (std::size_t i = 0; i < s.scan.size(); ++i) {
      const uint32_t sem = s.labels.semantic(i);
      const auto& p = s.scan.points[i];
      const double wx = pose.x + c * p.x - sn * p.y, wy = pose.y + sn * p.x + c * p.y;
      const double wz = sensor_z + p.z;
      if (sem == 40 || sem == 44) {
        ASSERT_NEAR(wz, relief.height(wx, wy), 0.12) << "scan " << k << " point " << i;
        lowest = std::min(lowest, static_cast<double>(p.z));
        highest = std::max(highest, static_cast<double>(p.z));
      }
      // Buildings and plants stand on the ground.
      if (sem == 50 || sem == 70) ++(wz > relief.height(wx, wy) - 0.5 ? standing : sunk);
    }
  }
  // Grade and cross-fall: the road is not one plane 1.73 m below the sensor.
  EXPECT_GT(highest - lowest, 0.3);
  // A few facade points of buildings on sloping lots show below the ground line next to them
  // (their bases are sunk to the lowest corner); never more than one in a thousand.
  EXPECT_LT(static_cast<double>(sunk), 1e-3 * static_cast<double>(standing + sunk));
  EXPECT_GT(standing, 100000u);
}

TEST_F(SimulatedSequence, ThingInstancesCarryOneClassAndStayAcrossScans) {
  const LabelSchema& sk = test::kittiSchema();
  std::map<uint32_t, std::set<uint32_t>> classes_of_instance;
  std::map<uint32_t, int> scans_with_instance;
  for (const auto& s : scans()) {
    std::set<uint32_t> here;
    for (std::size_t i = 0; i < s.labels.size(); ++i) {
      const uint32_t inst = s.labels.instance(i), sem = s.labels.semantic(i);
      const int learning = sk.toLearning(sem);
      // Things have an instance, stuff never does.
      ASSERT_EQ(inst != 0, sk.isThing(learning)) << "semantic " << sem;
      if (inst == 0) continue;
      classes_of_instance[inst].insert(sem);
      here.insert(inst);
    }
    for (uint32_t inst : here) ++scans_with_instance[inst];
  }
  ASSERT_GT(classes_of_instance.size(), 20u);
  for (const auto& [inst, classes] : classes_of_instance) {
    EXPECT_EQ(classes.size(), 1u) << "instance " << inst;
  }
  // The scene's own record of each thing agrees with what the points say.
  std::map<uint32_t, uint32_t> scene_class;
  for (const auto& t : simulator().scene().things) {
    scene_class[PanopticLabels::instanceOf(t.label)] = PanopticLabels::semanticOf(t.label);
  }
  for (const auto& [inst, classes] : classes_of_instance) {
    ASSERT_EQ(scene_class.count(inst), 1u);
    EXPECT_EQ(*classes.begin(), scene_class[inst]);
  }
  int seen_throughout = 0;
  for (const auto& [inst, n] : scans_with_instance) seen_throughout += n == kScans ? 1 : 0;
  EXPECT_GT(seen_throughout, 10);
}

TEST_F(SimulatedSequence, ClassSharesLookLikeSemanticKitti) {
  const LabelSchema& sk = test::kittiSchema();
  std::map<int, double> count;
  double total = 0;
  for (const auto& s : scans()) {
    for (uint32_t v : s.labels.values()) {
      count[sk.toLearning(PanopticLabels::semanticOf(v))] += 1;
      total += 1;
    }
  }
  for (int c : sk.evaluatedClasses()) {
    EXPECT_GT(count[c], 0) << "class " << sk.learningName(c) << " missing over " << kScans;
  }
  auto share = [&](const char* name) {
    for (int c : sk.evaluatedClasses()) {
      if (sk.learningName(c) == name) return count[c] / total;
    }
    ADD_FAILURE() << name;
    return 0.0;
  };
  EXPECT_GT(share("road"), 0.10);
  EXPECT_LT(share("road"), 0.45);
  EXPECT_GT(share("building"), 0.04);
  EXPECT_LT(share("building"), 0.45);
  EXPECT_GT(share("vegetation"), 0.05);
  EXPECT_LT(share("vegetation"), 0.50);
  EXPECT_GT(share("sidewalk"), 0.03);
  EXPECT_GT(share("car"), 0.01);
  EXPECT_LT(share("car"), 0.20);
  for (const char* rare : {"person", "bicyclist", "motorcyclist", "bicycle", "motorcycle"}) {
    EXPECT_LT(share(rare), 0.02) << rare;
  }
  // No minor class outweighs one of the three dominant ones.
  const double dominant = std::min({share("road"), share("building"), share("vegetation")});
  for (const char* minor : {"person", "truck", "other-vehicle", "pole", "traffic-sign", "trunk"}) {
    EXPECT_LT(share(minor), dominant) << minor;
  }
}

// Files of one sequence, folder -> bytes.
std::map<std::string, std::string> filesUnder(const std::string& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    auto bytes = readWholeFile(e.path().string());
    EXPECT_TRUE(bytes) << bytes.message();
    out[std::filesystem::relative(e.path(), root).string()] = *bytes;
  }
  return out;
}

TEST(SequenceFiles, SameSeedSameBytesOtherSeedOtherBytes) {
  test::TempDir dir;
  auto options = [](uint64_t seed) {
    return SequenceSimulationOptions().setScans(2).setSeed(seed);
  };
  ASSERT_TRUE(writeSimulatedSequence(SequenceSimulator(options(4), 0), dir.file("a"), 1));
  ASSERT_TRUE(writeSimulatedSequence(SequenceSimulator(options(4), 0), dir.file("b"), 2));
  ASSERT_TRUE(writeSimulatedSequence(SequenceSimulator(options(5), 0), dir.file("c"), 1));
  const auto a = filesUnder(dir.file("a")), b = filesUnder(dir.file("b")),
             c = filesUnder(dir.file("c"));
  ASSERT_EQ(a.size(), 6u);  // 2 bin, 2 label, poses, calib
  EXPECT_EQ(a, b);          // thread count does not matter either
  ASSERT_EQ(c.size(), a.size());
  EXPECT_NE(a.at("velodyne/000000.bin"), c.at("velodyne/000000.bin"));
  EXPECT_NE(a.at("labels/000001.label"), c.at("labels/000001.label"));
}

TEST(SequenceFiles, DatasetReaderLoadsScansLabelsAndPoses) {
  test::TempDir dir;
  const auto options = SequenceSimulationOptions().setScans(3).setSeed(2).egoSpeed(10.0);
  const SequenceSimulator simulator(options, 7);
  auto stats = writeSimulatedSequence(simulator, dir.file("sequences/07"));
  ASSERT_TRUE(stats) << stats.message();
  EXPECT_EQ(stats->scans, 3);
  auto dataset = SemanticKittiDataset::open(dir.path());
  ASSERT_TRUE(dataset) << dataset.message();
  ASSERT_EQ(dataset->scanCount(), 3u);
  std::size_t points = 0;
  for (const auto& entry : dataset->allScans()) {
    auto scan = SemanticKittiDataset::loadScan(entry);
    ASSERT_TRUE(scan) << scan.message();
    auto labels = SemanticKittiDataset::loadLabels(entry, scan->size());
    ASSERT_TRUE(labels) << labels.message();
    points += scan->size();
  }
  EXPECT_EQ(points, stats->points);
  auto poses = dataset->lidarPoses("07");
  ASSERT_TRUE(poses) << poses.message();
  ASSERT_EQ(poses->size(), 3u);
  // Straight drive at 10 m/s, 10 scans per second: 1 m forward per scan in the LiDAR frame,
  // rising and falling with the street's grade.
  const GroundRelief& relief = simulator.scene().relief;
  const GroundPose first = simulator.egoPose(0);
  for (int k = 0; k < 3; ++k) {
    const GroundPose now = simulator.egoPose(k);
    EXPECT_NEAR((*poses)[k](0, 3), 1.0 * k, 1e-6);
    EXPECT_NEAR((*poses)[k](1, 3), 0.0, 1e-6);
    EXPECT_NEAR((*poses)[k](2, 3), relief.height(now.x, now.y) - relief.height(first.x, first.y),
                1e-6);
    EXPECT_NEAR((*poses)[k](0, 0), 1.0, 1e-9);
  }
}

}  // namespace
}  // namespace lps
