// Random sequences of edits, undos and redos on a random scan (seeded): the document must always
// show the state the undo position names, undo-all must give the starting labels byte for byte,
// redo-all the edited ones, and the autosave journal must recover the final state.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <set>

#include "model/annotation/AnnotationDocument.h"
#include "model/annotation/InstanceIds.h"
#include "model/annotation/MovingClasses.h"
#include "tests/annotation/AnnotationFixtures.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

struct State {
  std::vector<uint32_t> labels;
  std::vector<Provenance> provenance;
  bool operator==(const State& o) const {
    // Byte comparison, as the .label file would be compared.
    return labels.size() == o.labels.size() &&
           std::memcmp(labels.data(), o.labels.data(), labels.size() * sizeof(uint32_t)) == 0 &&
           provenance == o.provenance;
  }
};

State stateOf(const AnnotationDocument& doc) { return {doc.labels().values(), doc.provenance()}; }

const std::vector<uint32_t> kStuff = {40, 48, 50, 70};
const std::vector<uint32_t> kThings = {10, 252, 30, 254, 18, 31};

struct RandomScene {
  std::shared_ptr<const Scan> scan;
  PanopticLabels labels;
  std::vector<Provenance> provenance;
};

RandomScene randomScene(std::mt19937& rng, std::size_t n) {
  auto scan = std::make_shared<Scan>();
  std::uniform_real_distribution<float> centre(-20.f, 20.f);
  std::normal_distribution<float> spread(0.f, 0.6f);
  std::vector<std::array<float, 3>> centres(8);
  for (auto& c : centres) c = {centre(rng), centre(rng), centre(rng) * 0.1f};
  RandomScene scene;
  scene.labels = PanopticLabels(n);
  scene.provenance.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& c = centres[rng() % centres.size()];
    scan->points.push_back({c[0] + spread(rng), c[1] + spread(rng), c[2] + spread(rng), 0.3f});
    const uint32_t kind = rng() % 3;
    uint32_t semantic = 0, instance = 0;
    if (kind == 1) semantic = kStuff[rng() % kStuff.size()];
    if (kind == 2) {
      semantic = kThings[rng() % kThings.size()];
      instance = rng() % 5;
    }
    scene.labels.set(i, semantic, instance);
    scene.provenance[i] =
        semantic == 0 ? Provenance::kUnlabelled : static_cast<Provenance>(1 + rng() % 3);
  }
  scene.scan = scan;
  return scene;
}

std::vector<uint32_t> randomSubset(std::mt19937& rng, std::size_t n) {
  std::vector<uint32_t> out;
  const std::size_t count = 1 + rng() % 40;
  for (std::size_t k = 0; k < count; ++k) out.push_back(static_cast<uint32_t>(rng() % n));
  return out;
}

std::set<uint32_t> idsInSpace(const PanopticLabels& labels, uint32_t semantic) {
  std::set<uint32_t> ids;
  for (uint32_t v : labels.values()) {
    if (instanceSpaceOf(PanopticLabels::semanticOf(v)) == instanceSpaceOf(semantic)) {
      ids.insert(PanopticLabels::instanceOf(v));
    }
  }
  return ids;
}

// Fresh ids must not have been used in their space before the edit.
void expectFresh(const std::set<uint32_t>& before, const std::vector<uint32_t>& ids) {
  for (uint32_t id : ids) EXPECT_EQ(before.count(id), 0u) << "id " << id << " was in use";
  EXPECT_EQ(std::set<uint32_t>(ids.begin(), ids.end()).size(), ids.size());
}

void randomEdit(std::mt19937& rng, AnnotationDocument& doc) {
  const std::size_t n = doc.size();
  const auto instances = listInstances(doc.labels());
  auto anyInstance = [&] { return instances[rng() % instances.size()].ref; };
  std::vector<uint32_t> all_classes = kStuff;
  all_classes.insert(all_classes.end(), kThings.begin(), kThings.end());
  all_classes.push_back(0);
  const uint32_t op = rng() % 11;
  if (op >= 2 && op <= 7 && instances.empty()) return;
  switch (op) {
    case 0:
      EXPECT_TRUE(doc.assignClass(randomSubset(rng, n), all_classes[rng() % all_classes.size()]));
      break;
    case 1: {
      const uint32_t thing = kThings[rng() % kThings.size()];
      const auto before = idsInSpace(doc.labels(), thing);
      auto id = doc.createInstance(randomSubset(rng, n), thing);
      ASSERT_TRUE(id) << id.message();
      expectFresh(before, {*id});
      break;
    }
    case 2: {
      const InstanceRef target = anyInstance();
      EXPECT_TRUE(doc.addToInstance(randomSubset(rng, n), target));
      break;
    }
    case 3:
      EXPECT_TRUE(doc.removeFromInstance(randomSubset(rng, n), anyInstance()));
      break;
    case 4:
      if (instances.size() >= 2) {
        EXPECT_TRUE(doc.mergeInstances({anyInstance(), anyInstance()}));
      }
      break;
    case 5: {
      const InstanceRef target = anyInstance();
      const auto before = idsInSpace(doc.labels(), target.semantic);
      auto ids = doc.splitInstanceByConnectivity(target, 0.2f + (rng() % 100) * 0.015f);
      ASSERT_TRUE(ids) << ids.message();
      expectFresh(before, *ids);
      break;
    }
    case 6: {
      const InstanceRef target = anyInstance();
      const auto members = instanceMembers(doc.labels(), target);
      const LidarPoint& p = doc.scan().points[members[rng() % members.size()]];
      std::uniform_real_distribution<float> u(-1.f, 1.f);
      SplitPlane plane{u(rng), u(rng), u(rng), 0.f};
      plane.offset = -(plane.nx * p.x + plane.ny * p.y + plane.nz * p.z) + 0.01f;
      const auto before = idsInSpace(doc.labels(), target.semantic);
      auto id = doc.splitInstanceByPlane(target, plane);
      if (id) expectFresh(before, {*id});  // a plane may miss a one-point instance: an error
      break;
    }
    case 7:
      EXPECT_TRUE(doc.deleteInstance(anyInstance(), rng() % 2 ? 0 : kStuff[rng() % kStuff.size()]));
      break;
    case 8:
      EXPECT_TRUE(doc.relabelClass(all_classes[rng() % all_classes.size()],
                                   all_classes[rng() % all_classes.size()]));
      break;
    case 9:
      EXPECT_TRUE(doc.setMoving(randomSubset(rng, n), rng() % 2 == 0));
      break;
    case 10: {
      // Samples overlap (a window of 30 points) and change class, so that merged steps hold
      // points changed several times, some back to where they started.
      doc.beginStroke();
      const int samples = 2 + rng() % 5;
      const uint32_t window = static_cast<uint32_t>(rng() % (n - 30));
      for (int s = 0; s < samples; ++s) {
        std::vector<uint32_t> points;
        for (int k = 0; k < 12; ++k) points.push_back(window + rng() % 30);
        if (rng() % 4 == 0) {
          EXPECT_TRUE(doc.setMoving(points, rng() % 2 == 0));
        } else {
          EXPECT_TRUE(doc.assignClass(points, all_classes[rng() % 4]));
        }
      }
      doc.endStroke();
      break;
    }
  }
}

class UndoProperty : public ::testing::TestWithParam<int> {};

TEST_P(UndoProperty, RandomEditsUndoAndRedoExactly) {
  std::mt19937 rng(static_cast<uint32_t>(GetParam()));
  const RandomScene scene = randomScene(rng, 400);
  test::TempDir dir;
  const std::string label_path = dir.file("000000.label");
  auto opened = AnnotationDocument::create(scene.scan, scene.labels, test::kittiSchema(),
                                           label_path, scene.provenance);
  ASSERT_TRUE(opened) << opened.message();
  AnnotationDocument doc = std::move(*opened);
  // Odd seeds keep the journal small, so that it is compacted again and again.
  const bool compacting = GetParam() % 2 == 1;
  doc.enableAutosave(JournalOptions().syncIntervalSeconds(3600).compactAboveBytes(
      compacting ? 20000 : JournalOptions().compact_above_bytes));

  // states[k]: the document after k steps of the current branch.
  std::vector<State> states{stateOf(doc)};
  for (int step = 0; step < 150; ++step) {
    if (rng() % 4 == 0) {
      const bool back = rng() % 2 == 0;
      const std::size_t before = doc.history().position();
      const bool moved = back ? doc.undo() : doc.redo();
      EXPECT_EQ(moved, back ? before > 0 : before < states.size() - 1);
    } else {
      const std::size_t before = doc.history().position();
      randomEdit(rng, doc);
      if (doc.history().position() != before) {
        ASSERT_EQ(doc.history().position(), before + 1);
        states.resize(before + 1);
        states.push_back(stateOf(doc));
      }
      ASSERT_EQ(doc.history().size(), states.size() - 1);
    }
    ASSERT_TRUE(stateOf(doc) == states[doc.history().position()]) << "after step " << step;
  }
  const State final_state = stateOf(doc);
  while (doc.undo()) {
  }
  EXPECT_TRUE(stateOf(doc) == states.front()) << "undo all must give the start";
  while (doc.redo()) {
  }
  EXPECT_TRUE(stateOf(doc) == states.back()) << "redo all must give the edited labels";
  // Leave the document where it was, so recovery has undo and redo records to replay.
  while (doc.history().position() > 0 && !(stateOf(doc) == final_state)) doc.undo();
  const State last_seen = stateOf(doc);
  const std::size_t last_position = doc.history().position();
  ASSERT_TRUE(doc.autosaveStatus()) << doc.autosaveStatus().message();
  ASSERT_NE(doc.journal(), nullptr);
  if (compacting) {
    // At most the threshold plus one record (400 points of 14 bytes, and framing).
    EXPECT_LE(doc.journal()->bytes(), 20000u + 400u * 14u + 400u);
  }
  {
    AnnotationDocument crashed = std::move(doc);  // dropped unsaved: the journal stays
  }

  auto reopened = AnnotationDocument::create(scene.scan, scene.labels, test::kittiSchema(),
                                             label_path, scene.provenance);
  ASSERT_TRUE(reopened);
  ASSERT_TRUE(reopened->hasRecoverableJournal());
  auto report = reopened->recoverFromJournal();
  ASSERT_TRUE(report) << report.message();
  EXPECT_FALSE(report->damaged_tail);
  EXPECT_TRUE(stateOf(*reopened) == last_seen);
  // Compaction folds the history before it into one step.
  if (!compacting) {
    EXPECT_EQ(reopened->history().position(), last_position);
  }
  while (reopened->undo()) {
  }
  EXPECT_TRUE(stateOf(*reopened) == states.front()) << "recovered history undoes to the start";
}

INSTANTIATE_TEST_SUITE_P(Seeds, UndoProperty, ::testing::Range(1, 21));

}  // namespace
}  // namespace lps
