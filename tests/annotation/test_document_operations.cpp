// Each document operation on the hand-made twenty-point scan, against labels worked out by hand.

#include <gtest/gtest.h>

#include <set>

#include "model/annotation/AnnotationDocument.h"
#include "model/annotation/InstanceIds.h"
#include "tests/annotation/AnnotationFixtures.h"

namespace lps {
namespace {

using test::L;
using test::TwentyPointScan;
using test::withChanges;

std::vector<uint32_t> labelsOf(const AnnotationDocument& doc) { return doc.labels().values(); }

TEST(AnnotationOperations, AssigningStuffClearsTheInstance) {
  auto doc = TwentyPointScan::document();
  std::vector<uint32_t> reported;
  doc.addObserver([&](const DocumentChange& c) { reported = c.points; });
  ASSERT_TRUE(doc.assignClass({18, 5, 6, 5}, 50));
  EXPECT_EQ(labelsOf(doc),
            withChanges(TwentyPointScan::labels(), {{5, L(50, 0)}, {6, L(50, 0)}, {18, L(50, 0)}}));
  EXPECT_EQ(reported, (std::vector<uint32_t>{5, 6, 18}));
  EXPECT_EQ(doc.provenance()[5], Provenance::kManual);
  EXPECT_EQ(doc.provenance()[18], Provenance::kManual);
  EXPECT_EQ(doc.provenance()[7], Provenance::kPredicted);
  EXPECT_EQ(doc.provenance()[19], Provenance::kUnlabelled);
  EXPECT_TRUE(doc.isDirty());
  EXPECT_EQ(doc.revision(), 1u);
}

TEST(AnnotationOperations, AssigningAThingKeepsIdsOfTheSameIdSpaceOnly) {
  auto doc = TwentyPointScan::document();
  // 16: moving car 3 -> car 3 (same space); 13: person 1 -> car 0; 0: road -> car 0;
  // 5: already car 1, only its provenance changes.
  ASSERT_TRUE(doc.assignClass({0, 5, 13, 16}, 10));
  EXPECT_EQ(labelsOf(doc), withChanges(TwentyPointScan::labels(),
                                       {{0, L(10, 0)}, {13, L(10, 0)}, {16, L(10, 3)}}));
  EXPECT_EQ(doc.provenance()[5], Provenance::kManual);
  ASSERT_EQ(doc.history().size(), 1u);
  EXPECT_EQ(doc.history().stepToUndo().diff.size(), 4u);
}

TEST(AnnotationOperations, AssigningUnlabelledMarksPointsUnlabelled) {
  auto doc = TwentyPointScan::document();
  ASSERT_TRUE(doc.assignClass({1, 8}, 0));
  EXPECT_EQ(labelsOf(doc), withChanges(TwentyPointScan::labels(), {{1, L(0, 0)}, {8, L(0, 0)}}));
  EXPECT_EQ(doc.provenance()[1], Provenance::kUnlabelled);
  EXPECT_EQ(doc.provenance()[8], Provenance::kUnlabelled);
}

TEST(AnnotationOperations, NewInstanceGetsTheNextIdUnusedByAnyClass) {
  auto doc = TwentyPointScan::document();
  // The scan uses ids 1, 2 and 3 (cars, the person, the moving car), so the next car is 4.
  auto car = doc.createInstance({1, 0}, 10);
  ASSERT_TRUE(car) << car.message();
  EXPECT_EQ(*car, 4u);
  // A person too skips every id in use, the new car's 4 included (it got 2 when ids were free
  // per class, the id of car 2).
  auto person = doc.createInstance({18}, 30);
  ASSERT_TRUE(person) << person.message();
  EXPECT_EQ(*person, 5u);
  EXPECT_EQ(labelsOf(doc),
            withChanges(TwentyPointScan::labels(), {{0, L(10, 4)}, {1, L(10, 4)}, {18, L(30, 5)}}));
}

TEST(AnnotationOperations, InstancesAreOnlyMadeOfThingClasses) {
  auto doc = TwentyPointScan::document();
  EXPECT_FALSE(doc.createInstance({0}, 40));
  EXPECT_FALSE(doc.createInstance({}, 10));
  EXPECT_EQ(labelsOf(doc), TwentyPointScan::labels());
  EXPECT_EQ(doc.revision(), 0u);
  EXPECT_FALSE(doc.isDirty());
}

TEST(AnnotationOperations, AddToAndRemoveFromAnInstance) {
  auto doc = TwentyPointScan::document();
  ASSERT_TRUE(doc.addToInstance({0, 13}, InstanceRef{10, 2}));
  EXPECT_EQ(labelsOf(doc), withChanges(TwentyPointScan::labels(), {{0, L(10, 2)}, {13, L(10, 2)}}));
  // Only members of car 1 leave it; point 10 belongs to car 2 and stays.
  ASSERT_TRUE(doc.removeFromInstance({5, 6, 10}, InstanceRef{10, 1}));
  EXPECT_EQ(labelsOf(doc),
            withChanges(TwentyPointScan::labels(),
                        {{0, L(10, 2)}, {13, L(10, 2)}, {5, L(10, 0)}, {6, L(10, 0)}}));
  EXPECT_FALSE(doc.addToInstance({1}, InstanceRef{10, 9})) << "car 9 does not exist";
}

TEST(AnnotationOperations, MergeKeepsTheIdAndClassOfTheFirst) {
  auto doc = TwentyPointScan::document();
  ASSERT_TRUE(doc.mergeInstances({InstanceRef{10, 1}, InstanceRef{10, 2}, InstanceRef{252, 3}}));
  EXPECT_EQ(labelsOf(doc),
            withChanges(
                TwentyPointScan::labels(),
                {{10, L(10, 1)}, {11, L(10, 1)}, {12, L(10, 1)}, {16, L(10, 1)}, {17, L(10, 1)}}));
  EXPECT_FALSE(doc.mergeInstances({InstanceRef{10, 1}}));
  EXPECT_FALSE(doc.mergeInstances({InstanceRef{10, 1}, InstanceRef{10, 7}}));
}

TEST(AnnotationOperations, SplitByConnectivityGivesTheFarPartAFreshId) {
  auto doc = TwentyPointScan::document();
  auto ids = doc.splitInstanceByConnectivity(InstanceRef{10, 1}, 1.0f);
  ASSERT_TRUE(ids) << ids.message();
  // Parts {5,6,7} (largest, keeps 1) and {8,9} -> 4, the next free car id.
  EXPECT_EQ(*ids, (std::vector<uint32_t>{4}));
  EXPECT_EQ(labelsOf(doc), withChanges(TwentyPointScan::labels(), {{8, L(10, 4)}, {9, L(10, 4)}}));
  // A connected instance has nothing to split.
  auto none = doc.splitInstanceByConnectivity(InstanceRef{10, 2}, 1.0f);
  ASSERT_TRUE(none);
  EXPECT_TRUE(none->empty());
  // 0.15 m separates 10 from 10.2 and 10.2 from 10.4: car 1 splits into three.
  auto three = doc.splitInstanceByConnectivity(InstanceRef{10, 1}, 0.15f);
  ASSERT_TRUE(three);
  EXPECT_EQ(*three, (std::vector<uint32_t>{5, 6}));
  EXPECT_FALSE(doc.splitInstanceByConnectivity(InstanceRef{10, 1}, -1.f));
}

TEST(AnnotationOperations, SplitByPlane) {
  auto doc = TwentyPointScan::document();
  auto id = doc.splitInstanceByPlane(InstanceRef{10, 1}, SplitPlane{1, 0, 0, -15});
  ASSERT_TRUE(id) << id.message();
  EXPECT_EQ(*id, 4u);
  EXPECT_EQ(labelsOf(doc), withChanges(TwentyPointScan::labels(), {{8, L(10, 4)}, {9, L(10, 4)}}));
  EXPECT_FALSE(doc.splitInstanceByPlane(InstanceRef{10, 2}, SplitPlane{1, 0, 0, -100}))
      << "plane misses the instance";
  EXPECT_FALSE(doc.splitInstanceByPlane(InstanceRef{10, 2}, SplitPlane{0, 0, 0, 1}));
}

TEST(AnnotationOperations, DeleteInstance) {
  auto doc = TwentyPointScan::document();
  ASSERT_TRUE(doc.deleteInstance(InstanceRef{10, 2}));
  EXPECT_EQ(labelsOf(doc),
            withChanges(TwentyPointScan::labels(), {{10, L(0, 0)}, {11, L(0, 0)}, {12, L(0, 0)}}));
  EXPECT_EQ(doc.provenance()[10], Provenance::kUnlabelled);
  ASSERT_TRUE(doc.deleteInstance(InstanceRef{30, 1}, 48));
  EXPECT_EQ(labelsOf(doc)[13], L(48, 0));
  EXPECT_EQ(doc.provenance()[13], Provenance::kManual);
  EXPECT_FALSE(doc.deleteInstance(InstanceRef{10, 1}, 10)) << "replacement must be stuff";
  EXPECT_FALSE(doc.deleteInstance(InstanceRef{10, 2})) << "already gone";
}

TEST(AnnotationOperations, RelabelAllPointsOfAClass) {
  auto doc = TwentyPointScan::document();
  ASSERT_TRUE(doc.relabelClass(40, 48));
  EXPECT_EQ(
      labelsOf(doc),
      withChanges(TwentyPointScan::labels(),
                  {{0, L(48, 0)}, {1, L(48, 0)}, {2, L(48, 0)}, {3, L(48, 0)}, {4, L(48, 0)}}));
  // Car -> truck crosses id spaces: the instance ids go.
  ASSERT_TRUE(doc.relabelClass(10, 18));
  for (uint32_t p = 5; p <= 12; ++p) EXPECT_EQ(labelsOf(doc)[p], L(18, 0)) << p;
  EXPECT_EQ(labelsOf(doc)[16], L(252, 3));
}

TEST(AnnotationOperations, MovingToggleMapsToTheMovingIdAndBack) {
  auto doc = TwentyPointScan::document();
  ASSERT_TRUE(doc.setMoving({0, 5, 6, 7, 8, 9, 13}, true));
  EXPECT_EQ(labelsOf(doc), withChanges(TwentyPointScan::labels(), {{5, L(252, 1)},
                                                                   {6, L(252, 1)},
                                                                   {7, L(252, 1)},
                                                                   {8, L(252, 1)},
                                                                   {9, L(252, 1)},
                                                                   {13, L(254, 1)}}));
  ASSERT_TRUE(doc.setMoving({5, 6, 7, 8, 9, 13, 16}, false));
  EXPECT_EQ(labelsOf(doc),
            withChanges(TwentyPointScan::labels(), {{16, L(10, 3)}, {17, L(252, 3)}}));
}

TEST(AnnotationOperations, BadInputChangesNothing) {
  auto doc = TwentyPointScan::document();
  EXPECT_FALSE(doc.assignClass({3, 20}, 40));
  EXPECT_FALSE(doc.assignClass({3}, 7)) << "7 is no SemanticKITTI class";
  EXPECT_FALSE(doc.assignClass({3}, 70000));
  EXPECT_FALSE(doc.setMoving({100}, true));
  EXPECT_EQ(labelsOf(doc), TwentyPointScan::labels());
  EXPECT_FALSE(doc.canUndo());
  EXPECT_EQ(doc.revision(), 0u);
}

TEST(AnnotationOperations, EditThatChangesNothingIsNoStep) {
  auto doc = TwentyPointScan::document();
  ASSERT_TRUE(doc.assignClass({18, 19}, 0));
  EXPECT_FALSE(doc.canUndo());
  EXPECT_FALSE(doc.isDirty());
}

TEST(AnnotationOperations, StrokeSamplesAreOneUndoStep) {
  auto doc = TwentyPointScan::document();
  doc.beginStroke();
  ASSERT_TRUE(doc.assignClass({0, 1}, 48));
  ASSERT_TRUE(doc.assignClass({1, 2}, 48));
  ASSERT_TRUE(doc.assignClass({0}, 40));  // painted back: point 0 only changes provenance
  doc.endStroke();
  ASSERT_TRUE(doc.assignClass({3}, 48));
  EXPECT_EQ(doc.history().size(), 2u);
  EXPECT_EQ(labelsOf(doc),
            withChanges(TwentyPointScan::labels(), {{1, L(48, 0)}, {2, L(48, 0)}, {3, L(48, 0)}}));
  ASSERT_TRUE(doc.undo());
  ASSERT_TRUE(doc.undo());
  EXPECT_EQ(labelsOf(doc), TwentyPointScan::labels());
  EXPECT_EQ(doc.provenance()[0], Provenance::kPredicted);
  EXPECT_FALSE(doc.isDirty());
  ASSERT_TRUE(doc.redo());
  EXPECT_EQ(labelsOf(doc), withChanges(TwentyPointScan::labels(), {{1, L(48, 0)}, {2, L(48, 0)}}));
  EXPECT_EQ(doc.provenance()[0], Provenance::kManual);
}

TEST(AnnotationOperations, ObserversSeeEveryChangeUntilRemoved) {
  auto doc = TwentyPointScan::document();
  std::vector<DocumentChange> seen;
  const int id = doc.addObserver([&](const DocumentChange& c) { seen.push_back(c); });
  ASSERT_TRUE(doc.assignClass({2}, 48));
  ASSERT_TRUE(doc.undo());
  ASSERT_TRUE(doc.redo());
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen[0].kind, DocumentChange::Kind::kEdit);
  EXPECT_EQ(seen[1].kind, DocumentChange::Kind::kUndo);
  EXPECT_EQ(seen[2].kind, DocumentChange::Kind::kRedo);
  for (const auto& c : seen) EXPECT_EQ(c.points, (std::vector<uint32_t>{2}));
  EXPECT_EQ(seen[2].revision, 3u);
  EXPECT_TRUE(seen[0].dirty);
  EXPECT_FALSE(seen[1].dirty);
  doc.removeObserver(id);
  ASSERT_TRUE(doc.assignClass({3}, 48));
  EXPECT_EQ(seen.size(), 3u);
}

TEST(AnnotationOperations, UndoToTheSavedStateIsCleanUntilANewBranch) {
  auto doc = TwentyPointScan::document();
  ASSERT_TRUE(doc.assignClass({2}, 48));
  EXPECT_TRUE(doc.isDirty());
  doc.undo();
  EXPECT_FALSE(doc.isDirty());
  doc.redo();
  EXPECT_TRUE(doc.isDirty());
  EXPECT_EQ(doc.undoName(), "Assign sidewalk");
}

TEST(InstanceIds, FreeIdsFillGapsWhenTheTopIdIsTaken) {
  // Ids 1, 2, 3 and 65535 are taken, by whichever class: a fresh id avoids all of them.
  PanopticLabels labels(std::vector<uint32_t>{L(10, 65535), L(10, 1), L(252, 3), L(30, 2)});
  EXPECT_EQ(freeInstanceIds(labels, 10, 3), (std::vector<uint32_t>{4, 5, 6}));
  EXPECT_EQ(freeInstanceId(labels, 252), 4u);
  EXPECT_EQ(freeInstanceId(labels, 30), 4u);
  EXPECT_EQ(freeInstanceIds(labels, 10, 65532).size(), 0u) << "only 65531 ids are free";
  EXPECT_EQ(freeInstanceIds(labels, 10, 65531).size(), 65531u);
}

TEST(InstanceIds, NewInstancesNeverTakeAnIdAnotherClassUses) {
  // The fixture's cars hold ids 1 and 2, its person id 1, its moving car id 3. Before the fix a
  // new person got id 2 (free among persons), the car's id: one id, two classes.
  auto doc = TwentyPointScan::document();
  Result<uint32_t> person = doc.createInstance({0, 1}, 30);
  ASSERT_TRUE(person);
  EXPECT_EQ(*person, 4u);
  Result<uint32_t> car = doc.createInstance({2, 3}, 10);
  ASSERT_TRUE(car);
  EXPECT_EQ(*car, 5u);
  std::set<uint32_t> classes_of_new;
  for (std::size_t i = 0; i < doc.size(); ++i) {
    if (doc.labels().instance(i) >= 4) classes_of_new.insert(doc.labels().raw(i));
  }
  EXPECT_EQ(classes_of_new, (std::set<uint32_t>{L(30, 4), L(10, 5)}));
}

TEST(InstanceIds, ListingNamesTheMajorityClass) {
  PanopticLabels labels(std::vector<uint32_t>{L(10, 1), L(252, 1), L(252, 1), L(30, 1), L(40, 0)});
  const auto list = listInstances(labels);
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].ref, (InstanceRef{252, 1}));
  EXPECT_EQ(list[0].point_count, 3u);
  EXPECT_EQ(list[1].ref, (InstanceRef{30, 1}));
  EXPECT_EQ(list[1].point_count, 1u);
  EXPECT_EQ(list[0].manual_count, 0u) << "no provenance given";

  const auto m = Provenance::kManual, p = Provenance::kPredicted;
  const auto with_provenance = listInstances(labels, {m, p, m, m, m});
  EXPECT_EQ(with_provenance[0].manual_count, 2u);
  EXPECT_EQ(with_provenance[1].manual_count, 1u);
  // The panel's words: one source, or "mixed" (unlabelled points do not count).
  EXPECT_EQ(provenanceSummary(with_provenance[0]), "mixed");
  EXPECT_EQ(provenanceSummary(with_provenance[1]), "manual");
  EXPECT_EQ(provenanceSummary(list[0]), "");
  const auto g = Provenance::kGroundTruth, s = Provenance::kPseudo, u = Provenance::kUnlabelled;
  EXPECT_EQ(provenanceSummary(listInstances(labels, {g, g, g, p, u})[0]), "ground truth");
  EXPECT_EQ(provenanceSummary(listInstances(labels, {p, u, p, p, u})[0]), "predicted");
  EXPECT_EQ(provenanceSummary(listInstances(labels, {s, s, s, s, u})[1]), "pseudo");
}

}  // namespace
}  // namespace lps
