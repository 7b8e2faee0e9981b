// Editing a window of a simulated sequence through the aggregate: the edit reaches exactly the
// points expected in each scan (computed from the simulator's own poses), it is one undo step
// over all scans, undo restores every .label byte for byte, and saving writes each scan.

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <map>
#include <optional>
#include <set>

#include "model/aggregation/AggregateAnnotation.h"
#include "model/aggregation/AggregateDisplay.h"
#include "model/aggregation/VoxelDisplaySubset.h"
#include "tests/aggregation/SimulatedSequence.h"
#include "tests/support/ScanFiles.h"

namespace lps {
namespace {

constexpr std::size_t kFirst = 1, kLast = 4;

struct Box3 {
  Eigen::Vector3d lo, hi;
  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  }
};

class AggregateEditing : public ::testing::Test {
 protected:
  void SetUp() override {
    auto dataset = SemanticKittiDataset::open(sim.root());
    ASSERT_TRUE(dataset) << dataset.message();
    auto aggregate = SequenceAggregate::build(*dataset, "00", kFirst, kLast);
    ASSERT_TRUE(aggregate) << aggregate.message();
    aggregate_ = std::make_unique<SequenceAggregate>(std::move(*aggregate));
    auto group = AggregateAnnotation::open(*aggregate_, test::defaultSchema());
    ASSERT_TRUE(group) << group.message();
    group_ = std::make_unique<AggregateAnnotation>(std::move(*group));
    outside_bytes_ = {test::readWholeFileForTest(sim.labelPath(0)),
                      test::readWholeFileForTest(sim.labelPath(kLast + 1))};
    for (std::size_t s = 0; s < aggregate_->scanCount(); ++s) {
      original_bytes_.push_back(test::readWholeFileForTest(sim.labelPath(kFirst + s)));
      auto labels = readLabelFile(sim.labelPath(kFirst + s));
      ASSERT_TRUE(labels) << labels.message();
      original_.push_back(*labels);
    }
  }

  // Per scan, the points whose position moved by the simulator's pose lies in the box.
  std::vector<std::set<uint32_t>> expectedInBox(const Box3& box) const {
    std::vector<std::set<uint32_t>> expected(aggregate_->scanCount());
    for (std::size_t s = 0; s < aggregate_->scanCount(); ++s) {
      const Eigen::Matrix4d pose = sim.scanToWindow(kFirst, s);
      const auto& points = aggregate_->scan(s).points;
      for (uint32_t i = 0; i < points.size(); ++i) {
        const Eigen::Vector4d p(points[i].x, points[i].y, points[i].z, 1.0);
        if (box.contains((pose * p).head<3>())) expected[s].insert(i);
      }
    }
    return expected;
  }

  std::vector<uint32_t> aggregateInBox(const Box3& box) const {
    std::vector<uint32_t> selected;
    const auto& positions = aggregate_->positions();
    for (uint32_t g = 0; g < positions.size(); ++g) {
      if (box.contains(positions[g].cast<double>())) selected.push_back(g);
    }
    return selected;
  }

  void expectLabelsOriginal() const {
    for (std::size_t s = 0; s < aggregate_->scanCount(); ++s) {
      EXPECT_EQ(group_->document(s).labels(), original_[s]) << "scan " << s;
    }
  }

  test::SimulatedSequence sim{6, 11};
  std::unique_ptr<SequenceAggregate> aggregate_;
  std::unique_ptr<AggregateAnnotation> group_;
  std::vector<std::string> original_bytes_;
  std::vector<std::string> outside_bytes_;
  std::vector<PanopticLabels> original_;
};

TEST_F(AggregateEditing, AssignChangesExactlyTheRegisteredPointsOfEachScanAndUndoRestoresFiles) {
  // The road a few metres ahead of the window's first pose, seen by every scan.
  const Box3 box{{4.0, -4.0, -3.0}, {14.0, 4.0, 0.5}};
  const auto expected = expectedInBox(box);
  const auto selection = aggregateInBox(box);
  std::size_t scans_hit = 0;
  for (const auto& e : expected) scans_hit += e.empty() ? 0 : 1;
  ASSERT_EQ(scans_hit, aggregate_->scanCount());

  ASSERT_TRUE(group_->assignClass(selection, 72));  // terrain
  for (std::size_t s = 0; s < aggregate_->scanCount(); ++s) {
    const PanopticLabels& labels = group_->document(s).labels();
    std::size_t changed_or_terrain = 0;
    for (uint32_t i = 0; i < labels.size(); ++i) {
      if (expected[s].count(i)) {
        ASSERT_EQ(labels.raw(i), PanopticLabels::compose(72, 0)) << "scan " << s << " point " << i;
        ++changed_or_terrain;
      } else {
        ASSERT_EQ(labels.raw(i), original_[s].raw(i)) << "scan " << s << " point " << i;
      }
    }
    EXPECT_EQ(changed_or_terrain, expected[s].size());
    EXPECT_EQ(group_->document(s).history().size(), 1u) << "one document step per scan";
  }
  EXPECT_TRUE(group_->canUndo());
  EXPECT_EQ(group_->undoName(), "Assign terrain");
  EXPECT_EQ(group_->dirtyScans().size(), aggregate_->scanCount());

  // Saving writes each scan's .label with the edit.
  auto saved = group_->save();
  ASSERT_TRUE(saved) << saved.message();
  EXPECT_EQ(*saved, aggregate_->scanCount());
  EXPECT_FALSE(group_->isDirty());
  for (std::size_t s = 0; s < aggregate_->scanCount(); ++s) {
    auto on_disk = readLabelFile(sim.labelPath(kFirst + s));
    ASSERT_TRUE(on_disk) << on_disk.message();
    EXPECT_EQ(*on_disk, group_->document(s).labels());
  }
  // Scans outside the window are untouched.
  EXPECT_EQ(test::readWholeFileForTest(sim.labelPath(0)), outside_bytes_[0]);
  EXPECT_EQ(test::readWholeFileForTest(sim.labelPath(kLast + 1)), outside_bytes_[1]);

  // One undo restores every scan; saved again, the files are the original bytes.
  ASSERT_TRUE(group_->undo());
  EXPECT_FALSE(group_->canUndo());
  expectLabelsOriginal();
  ASSERT_TRUE(group_->save());
  for (std::size_t s = 0; s < aggregate_->scanCount(); ++s) {
    EXPECT_EQ(test::readWholeFileForTest(sim.labelPath(kFirst + s)), original_bytes_[s])
        << "scan " << s;
  }
  ASSERT_TRUE(group_->redo());
  EXPECT_EQ(group_->document(2).labels().raw(*expected[2].begin()), PanopticLabels::compose(72, 0));
}

TEST_F(AggregateEditing, InstanceFromDisplayVoxelsCoversEveryOriginalPointWithOneSequenceId) {
  const auto subset = VoxelDisplaySubset::build(aggregate_->positions());
  ASSERT_LT(subset.voxelCount(), aggregate_->size());
  // Display points in a box: what a lasso in the view would pick.
  const Box3 box{{-6.0, 3.0, -2.0}, {6.0, 9.0, 3.0}};
  std::vector<uint32_t> picked;
  for (uint32_t v = 0; v < subset.voxelCount(); ++v) {
    if (box.contains(aggregate_->positions()[subset.displayPoints()[v]].cast<double>())) {
      picked.push_back(v);
    }
  }
  ASSERT_FALSE(picked.empty());
  const auto selection = subset.expand(picked);
  ASSERT_GT(selection.size(), picked.size()) << "hidden points are part of the selection";

  std::set<uint32_t> ids_before;
  for (const auto& labels : original_) {
    for (uint32_t v : labels.values()) ids_before.insert(PanopticLabels::instanceOf(v));
  }
  auto id = group_->createInstance(selection, 10);  // car
  ASSERT_TRUE(id) << id.message();
  EXPECT_EQ(ids_before.count(*id), 0u) << "a sequence id unused in every scan";

  const auto by_scan = aggregate_->splitByScan(selection);
  std::vector<std::size_t> expected_scans;
  for (std::size_t s = 0; s < aggregate_->scanCount(); ++s) {
    const std::set<uint32_t> chosen(by_scan[s].begin(), by_scan[s].end());
    if (!chosen.empty()) expected_scans.push_back(s);
    const PanopticLabels& labels = group_->document(s).labels();
    for (uint32_t i = 0; i < labels.size(); ++i) {
      ASSERT_EQ(labels.raw(i),
                chosen.count(i) ? PanopticLabels::compose(10, *id) : original_[s].raw(i));
    }
  }
  EXPECT_GE(expected_scans.size(), 2u);
  EXPECT_EQ(group_->scansWithInstance(*id), expected_scans);
  ASSERT_TRUE(group_->undo());
  expectLabelsOriginal();
  EXPECT_TRUE(group_->scansWithInstance(*id).empty());
}

TEST_F(AggregateEditing, PropagateClassAndMarkMovingPerScan) {
  // The simulator's thing with the most static points in the window (its id is sequence-wide):
  // marking it moving in a scan where it stands is a change there (the simulated streets may
  // hold bigger things that drive, already moving in every scan).
  std::map<uint32_t, std::size_t> sizes;
  const LabelSchema& schema = group_->schema();
  const auto static_thing_of = [&schema](const PanopticLabels& labels, std::size_t i) {
    return labels.instance(i) && schema.isThing(schema.toLearning(labels.semantic(i))) &&
           !isMovingClass(labels.semantic(i));
  };
  for (const auto& labels : original_) {
    for (std::size_t i = 0; i < labels.size(); ++i) {
      if (static_thing_of(labels, i)) ++sizes[labels.instance(i)];
    }
  }
  ASSERT_FALSE(sizes.empty());
  uint32_t id = 0;
  for (const auto& [k, n] : sizes) {
    if (!id || n > sizes[id]) id = k;
  }
  const auto scans = group_->scansWithInstance(id);
  ASSERT_GE(scans.size(), 2u);

  ASSERT_TRUE(group_->propagateInstanceClass(id, 18));  // truck
  for (std::size_t s = 0; s < aggregate_->scanCount(); ++s) {
    const PanopticLabels& labels = group_->document(s).labels();
    for (uint32_t i = 0; i < labels.size(); ++i) {
      const uint32_t before = original_[s].raw(i);
      const bool member = PanopticLabels::instanceOf(before) == id &&
                          schema.isThing(schema.toLearning(PanopticLabels::semanticOf(before)));
      if (!member) {
        ASSERT_EQ(labels.raw(i), before);
      } else {
        const uint32_t want = isMovingClass(PanopticLabels::semanticOf(before)) ? 258 : 18;
        ASSERT_EQ(labels.raw(i), PanopticLabels::compose(want, id));
      }
    }
  }

  // Moving in one scan of the instance only: the last one where it stands.
  std::optional<std::size_t> standing;
  for (std::size_t s : scans) {
    const PanopticLabels& labels = original_[s];
    for (std::size_t i = 0; i < labels.size(); ++i) {
      if (labels.instance(i) == id && static_thing_of(labels, i)) standing = s;
    }
  }
  ASSERT_TRUE(standing.has_value());
  const std::size_t only = *standing;
  ASSERT_TRUE(group_->markInstanceMoving(id, true, {only}));
  for (std::size_t s = 0; s < aggregate_->scanCount(); ++s) {
    const PanopticLabels& labels = group_->document(s).labels();
    for (uint32_t i = 0; i < labels.size(); ++i) {
      if (labels.instance(i) != id || PanopticLabels::instanceOf(original_[s].raw(i)) != id) {
        continue;
      }
      if (s == only) {
        ASSERT_EQ(labels.semantic(i), 258u);
      } else {
        ASSERT_EQ(labels.semantic(i), isMovingClass(original_[s].semantic(i)) ? 258u : 18u);
      }
    }
  }
  // Two group steps; undoing both restores the scans.
  ASSERT_TRUE(group_->undo());
  ASSERT_TRUE(group_->undo());
  expectLabelsOriginal();
}

TEST_F(AggregateEditing, DisplayShowsEachVoxelsFirstPointInItsScanAndClassColour) {
  const auto subset = VoxelDisplaySubset::build(aggregate_->positions());
  const Scan drawn = displayScan(*aggregate_, subset);
  const auto by_scan = displayColours(*group_, subset, AggregateColouring::kScan);
  const auto by_class = displayColours(*group_, subset, AggregateColouring::kClass);
  ASSERT_EQ(drawn.size(), subset.voxelCount());
  ASSERT_EQ(by_scan.size(), subset.voxelCount());
  const LabelSchema& schema = group_->schema();
  for (std::size_t v = 0; v < subset.voxelCount(); v += 97) {
    const uint32_t index = subset.displayPoints()[v];
    // The aggregate's points are in scan order: find the scan by counting sizes.
    std::size_t scan = 0, first = 0;
    while (index >= first + aggregate_->scan(scan).size()) first += aggregate_->scan(scan++).size();
    const LidarPoint& original = aggregate_->scan(scan).points[index - first];
    EXPECT_EQ(drawn.points[v].intensity, original.intensity);
    EXPECT_EQ(drawn.points[v].x, aggregate_->positions()[index].x());
    EXPECT_EQ(by_scan[v], scanColour(scan));
    EXPECT_EQ(by_class[v], schema.rawColour(original_[scan].semantic(index - first)));
  }
}

TEST_F(AggregateEditing, RejectedEditChangesNothingAndMakesNoStep) {
  const auto selection = aggregateInBox({{4.0, -4.0, -3.0}, {14.0, 4.0, 0.5}});
  ASSERT_FALSE(selection.empty());
  EXPECT_FALSE(group_->assignClass(selection, 9999));
  EXPECT_FALSE(group_->createInstance(selection, 40));  // road is stuff
  EXPECT_FALSE(group_->createInstance({}, 10));
  EXPECT_FALSE(group_->propagateInstanceClass(60000, 10));
  EXPECT_FALSE(group_->undo());
  EXPECT_FALSE(group_->canUndo());
  EXPECT_FALSE(group_->isDirty());
  expectLabelsOriginal();
}

// A scan another process holds: a stroke over every scan changes the others' points exactly as
// without the lock and none of that scan's, save writes the others and never its file, and an
// edit whose points all lie in it is refused naming it (and makes no step).
TEST_F(AggregateEditing, ReadOnlyScanIsSkippedByEditsAndNeverWritten) {
  constexpr std::size_t kHeld = 1;
  group_->setScanReadOnly(kHeld, "held by alice on host-a (pid 7)");
  EXPECT_EQ(group_->readOnlyScans(), (std::vector<std::size_t>{kHeld}));
  const Box3 box{{4.0, -4.0, -3.0}, {14.0, 4.0, 0.5}};
  const auto expected = expectedInBox(box);
  ASSERT_FALSE(expected[kHeld].empty()) << "the box should cover points of the held scan";

  ASSERT_TRUE(group_->assignClass(aggregateInBox(box), 72));  // terrain
  for (std::size_t s = 0; s < aggregate_->scanCount(); ++s) {
    const PanopticLabels& labels = group_->document(s).labels();
    for (uint32_t i = 0; i < labels.size(); ++i) {
      const bool edited = s != kHeld && expected[s].count(i);
      ASSERT_EQ(labels.raw(i), edited ? PanopticLabels::compose(72, 0) : original_[s].raw(i))
          << "scan " << s << " point " << i;
    }
  }
  EXPECT_FALSE(group_->document(kHeld).isDirty());
  EXPECT_EQ(group_->dirtyScans().size(), aggregate_->scanCount() - 1);

  auto saved = group_->save();
  ASSERT_TRUE(saved) << saved.message();
  EXPECT_EQ(*saved, aggregate_->scanCount() - 1);
  for (std::size_t s = 0; s < aggregate_->scanCount(); ++s) {
    if (s == kHeld) {
      EXPECT_EQ(test::readWholeFileForTest(sim.labelPath(kFirst + s)), original_bytes_[s]);
    } else {
      EXPECT_EQ(*readLabelFile(sim.labelPath(kFirst + s)), group_->document(s).labels()) << s;
    }
  }

  // Points of the held scan only: refused with its name and holder, nothing changes.
  const uint32_t first_of_held = aggregate_->aggregateIndex(kHeld, 0);
  const uint64_t revision = group_->revision();
  const Status only_held = group_->assignClass({first_of_held, first_of_held + 1}, 40);
  ASSERT_FALSE(only_held);
  EXPECT_NE(only_held.message().find("is read-only in this window: held by alice"),
            std::string::npos)
      << only_held.message();
  EXPECT_EQ(group_->revision(), revision);
  EXPECT_EQ(group_->document(kHeld).labels(), original_[kHeld]);
}

// The on-disk check applies to every file of the window: a label file another program saved
// after the window read it is not overwritten (the edit stays unsaved), the others are saved.
TEST_F(AggregateEditing, SaveLeavesAFileChangedOnDiskSinceItWasRead) {
  const auto selection = aggregateInBox({{4.0, -4.0, -3.0}, {14.0, 4.0, 0.5}});
  ASSERT_TRUE(group_->assignClass(selection, 72));
  PanopticLabels theirs = original_[2];
  theirs.set(0, PanopticLabels::compose(48, 0));
  ASSERT_TRUE(writeLabelFile(sim.labelPath(kFirst + 2), theirs));
  const std::string their_bytes = test::readWholeFileForTest(sim.labelPath(kFirst + 2));

  auto saved = group_->save();
  ASSERT_FALSE(saved);
  EXPECT_NE(saved.message().find(sim.labelPath(kFirst + 2) + ": the label file changed on disk"),
            std::string::npos)
      << saved.message();
  EXPECT_EQ(test::readWholeFileForTest(sim.labelPath(kFirst + 2)), their_bytes);
  EXPECT_EQ(group_->dirtyScans(), (std::vector<std::size_t>{2}));
  for (std::size_t s : {0u, 1u, 3u}) {
    EXPECT_EQ(*readLabelFile(sim.labelPath(kFirst + s)), group_->document(s).labels()) << s;
  }
  EXPECT_EQ(*group_->scansChangedOnDisk(), (std::vector<std::size_t>{2}));

  // Keeping both: a copy beside theirs, the scan still unsaved and bound to its own file.
  auto copy = group_->saveCopy(2);
  ASSERT_TRUE(copy) << copy.message();
  const std::string frame = aggregate_->entry(2).frame;
  EXPECT_EQ(*copy, sim.folder() + "/labels/" + frame + ".mine.label");
  EXPECT_EQ(*readLabelFile(*copy), group_->document(2).labels());
  EXPECT_EQ(group_->document(2).labelPath(), sim.labelPath(kFirst + 2));
  EXPECT_EQ(test::readWholeFileForTest(sim.labelPath(kFirst + 2)), their_bytes);
  // Overwriting, as the user asked: replaced.
  auto overwritten = group_->save({2});
  ASSERT_TRUE(overwritten) << overwritten.message();
  EXPECT_EQ(*overwritten, 1u);
  EXPECT_EQ(*readLabelFile(sim.labelPath(kFirst + 2)), group_->document(2).labels());
  EXPECT_FALSE(group_->isDirty());
}

// Keep theirs over the window: the changed scan takes its file's labels point by point, as one
// group step that undo takes back; the other edited scans save as usual.
TEST_F(AggregateEditing, KeepTheirsReloadsTheChangedScanAsOneGroupStep) {
  const auto selection = aggregateInBox({{4.0, -4.0, -3.0}, {14.0, 4.0, 0.5}});
  ASSERT_TRUE(group_->assignClass(selection, 72));
  ASSERT_GE(group_->dirtyScans().size(), 2u);
  const PanopticLabels mine = group_->document(2).labels();
  PanopticLabels theirs = original_[2];
  for (std::size_t i = 0; i < theirs.size(); i += 3) theirs.set(i, PanopticLabels::compose(48, 0));
  ASSERT_TRUE(writeLabelFile(sim.labelPath(kFirst + 2), theirs));
  ASSERT_EQ(*group_->scansChangedOnDisk(), (std::vector<std::size_t>{2}));

  ASSERT_TRUE(group_->keepLabelsOnDisk({2}));
  EXPECT_EQ(group_->undoName(), kKeepLabelsOnDiskStep);
  ASSERT_EQ(group_->document(2).size(), theirs.size());
  for (std::size_t i = 0; i < theirs.size(); ++i) {
    ASSERT_EQ(group_->document(2).labels().raw(i), theirs.raw(i)) << "point " << i;
  }
  EXPECT_FALSE(group_->document(2).isDirty());
  auto saved = group_->save();
  ASSERT_TRUE(saved) << saved.message();
  for (std::size_t s = 0; s < aggregate_->scanCount(); ++s) {
    EXPECT_EQ(*readLabelFile(sim.labelPath(kFirst + s)), group_->document(s).labels()) << s;
  }
  EXPECT_EQ(*readLabelFile(sim.labelPath(kFirst + 2)), theirs);

  // Undo of the group step: this window's edits of scan 2 again, unsaved.
  ASSERT_TRUE(group_->undo());
  EXPECT_EQ(group_->document(2).labels(), mine);
  EXPECT_EQ(group_->dirtyScans(), (std::vector<std::size_t>{2}));
}

}  // namespace
}  // namespace lps
