// Instance linking over a simulated sequence: the simulator gives every object one id for the
// whole sequence; after the ids are scrambled per scan, linking must give each object one id
// again (up to renaming), and one undo brings the scrambled ids back.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <random>
#include <set>

#include "model/aggregation/AggregateAnnotation.h"
#include "tests/aggregation/SimulatedSequence.h"

namespace lps {
namespace {

constexpr std::size_t kScans = 8;
// Objects with fewer points in a scan are glimpses (a few returns of a far car) whose boxes say
// little; they are linked when they can be, but not counted here.
constexpr std::size_t kMinPoints = 30;

using SimInstance = std::pair<uint32_t, uint32_t>;  // id space, simulator id

struct Occurrence {
  std::size_t scan;
  uint32_t scrambled_id;
  std::size_t points;
};

class InstanceLinkingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    schema_ = test::defaultSchema();
    std::mt19937 rng(5);
    for (std::size_t s = 0; s < kScans; ++s) {
      auto labels = readLabelFile(sim.labelPath(s));
      ASSERT_TRUE(labels) << labels.message();
      // New ids per scan: a random permutation over the scan's objects, offset per scan.
      std::map<SimInstance, std::size_t> counts;
      for (std::size_t i = 0; i < labels->size(); ++i) {
        if (labels->instance(i) && isThing(labels->semantic(i))) {
          ++counts[{instanceSpaceOf(labels->semantic(i)), labels->instance(i)}];
        }
      }
      std::vector<uint32_t> ids(counts.size());
      for (std::size_t k = 0; k < ids.size(); ++k) ids[k] = static_cast<uint32_t>(100 + 7 * s + k);
      std::shuffle(ids.begin(), ids.end(), rng);
      std::map<SimInstance, uint32_t> scrambled;
      std::size_t k = 0;
      for (const auto& [instance, n] : counts) {
        scrambled[instance] = ids[k++];
        occurrences_[instance].push_back({s, scrambled[instance], n});
      }
      for (std::size_t i = 0; i < labels->size(); ++i) {
        const uint32_t semantic = labels->semantic(i);
        if (labels->instance(i) && isThing(semantic)) {
          labels->set(i, semantic, scrambled.at({instanceSpaceOf(semantic), labels->instance(i)}));
        }
      }
      ASSERT_TRUE(writeLabelFile(sim.labelPath(s), *labels));
      scrambled_.push_back(*labels);
    }
  }

  // The whole sequence as one aggregate with its documents.
  void openWindow() {
    auto dataset = SemanticKittiDataset::open(sim.root());
    ASSERT_TRUE(dataset) << dataset.message();
    auto aggregate = SequenceAggregate::build(*dataset, "00", 0, kScans - 1);
    ASSERT_TRUE(aggregate) << aggregate.message();
    aggregate_ = std::make_unique<SequenceAggregate>(std::move(*aggregate));
    auto group = AggregateAnnotation::open(*aggregate_, schema_);
    ASSERT_TRUE(group) << group.message();
    group_ = std::make_unique<AggregateAnnotation>(std::move(*group));
  }

  bool isThing(uint32_t semantic) const { return schema_.isThing(schema_.toLearning(semantic)); }

  test::SimulatedSequence sim{static_cast<int>(kScans), 23};
  LabelSchema schema_;
  std::map<SimInstance, std::vector<Occurrence>> occurrences_;
  std::vector<PanopticLabels> scrambled_;
  std::unique_ptr<SequenceAggregate> aggregate_;
  std::unique_ptr<AggregateAnnotation> group_;
};

TEST_F(InstanceLinkingTest, LinkingRecoversOneIdPerSimulatedObject) {
  ASSERT_NO_FATAL_FAILURE(openWindow());
  AggregateAnnotation* group = group_.get();

  auto changed = group->linkInstances();
  ASSERT_TRUE(changed) << changed.message();
  EXPECT_GT(*changed, 0u);

  // Linked id of every (scan, scrambled id), read from the relabelled documents.
  auto linked_id = [&](std::size_t scan, uint32_t scrambled) {
    const PanopticLabels& labels = group->document(scan).labels();
    for (std::size_t i = 0; i < labels.size(); ++i) {
      if (scrambled_[scan].instance(i) == scrambled && isThing(scrambled_[scan].semantic(i))) {
        return labels.instance(i);
      }
    }
    return 0u;
  };
  std::size_t objects_checked = 0, occurrences_checked = 0;
  std::map<uint32_t, std::set<SimInstance>> objects_of_id;
  for (const auto& [instance, occurrences] : occurrences_) {
    std::set<uint32_t> ids;
    std::size_t counted = 0;
    std::string history;
    for (const Occurrence& o : occurrences) {
      const uint32_t id = linked_id(o.scan, o.scrambled_id);
      history += " scan " + std::to_string(o.scan) + ": " + std::to_string(o.points) +
                 " points -> " + std::to_string(id) + ";";
      if (o.points < kMinPoints) continue;
      objects_of_id[id].insert(instance);
      ids.insert(id);
      ++counted;
    }
    if (counted < 2) continue;
    ++objects_checked;
    occurrences_checked += counted;
    EXPECT_EQ(ids.size(), 1u) << "simulated object " << instance.second << " (class "
                              << instance.first << ") got " << ids.size() << " ids:" << history;
  }
  // No id is shared by two objects (among their occurrences counted above).
  for (const auto& [id, objects] : objects_of_id) {
    std::string what;
    for (const auto& o : objects) {
      what += " object " + std::to_string(o.second) + " class " + std::to_string(o.first) + ":";
      for (const auto& occ : occurrences_.at(o)) {
        if (occ.points >= kMinPoints && linked_id(occ.scan, occ.scrambled_id) == id)
          what += " s" + std::to_string(occ.scan) + "/" + std::to_string(occ.points);
      }
    }
    EXPECT_EQ(objects.size(), 1u) << "linked id " << id << " joins " << objects.size()
                                  << " simulated objects" << what;
  }
  EXPECT_GE(objects_checked, 5u);
  RecordProperty("objects_checked", static_cast<int>(objects_checked));
  RecordProperty("occurrences_checked", static_cast<int>(occurrences_checked));

  // The scan's point classes are untouched, and one undo restores the scrambled ids.
  for (std::size_t s = 0; s < kScans; ++s) {
    const PanopticLabels& labels = group->document(s).labels();
    for (std::size_t i = 0; i < labels.size(); ++i) {
      ASSERT_EQ(labels.semantic(i), scrambled_[s].semantic(i));
    }
  }
  ASSERT_TRUE(group->undo());
  for (std::size_t s = 0; s < kScans; ++s) EXPECT_EQ(group->document(s).labels(), scrambled_[s]);
}

TEST_F(InstanceLinkingTest, LinkedSequenceIsAFixedPoint) {
  ASSERT_NO_FATAL_FAILURE(openWindow());
  AggregateAnnotation* group = group_.get();
  ASSERT_TRUE(group->linkInstances());
  auto again = group->linkInstances();
  ASSERT_TRUE(again) << again.message();
  EXPECT_EQ(*again, 0u) << "linking linked ids changes nothing";
}

}  // namespace
}  // namespace lps
