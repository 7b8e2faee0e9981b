// Issue 19, item 12: the instance list says where an instance came from in plain words ("ground
// truth" for the dataset's labels, "manual" for an annotator's), and Split (gap) leaves no piece
// below the minimum instance size: small pieces join the nearest instance of the class or become
// unlabelled. The expected pieces come from a brute-force connectivity count here.

#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSpinBox>
#include <QTest>
#include <algorithm>
#include <map>
#include <numeric>
#include <set>

#include "model/annotation/MovingClasses.h"
#include "tests/widgets/AnnotatorTestSupport.h"
#include "widgets/editing/ClassPaletteDock.h"
#include "widgets/editing/InstancePanelDock.h"

namespace lps {
namespace {

QPushButton* buttonOf(InstancePanelDock& panel, const QString& text) {
  for (QPushButton* b : panel.findChildren<QPushButton*>()) {
    if (b->text() == text) return b;
  }
  return nullptr;
}

// Sizes of the pieces of `members` where points closer than `distance` connect, largest first
// (union-find over all pairs).
std::vector<std::size_t> pieceSizes(const Scan& scan, const std::vector<uint32_t>& members,
                                    float distance) {
  std::vector<std::size_t> parent(members.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (std::size_t a = 0; a < members.size(); ++a) {
    for (std::size_t b = a + 1; b < members.size(); ++b) {
      const LidarPoint &p = scan.points[members[a]], &q = scan.points[members[b]];
      const float dx = p.x - q.x, dy = p.y - q.y, dz = p.z - q.z;
      if (dx * dx + dy * dy + dz * dz <= distance * distance) parent[root(a)] = root(b);
    }
  }
  std::map<std::size_t, std::size_t> sizes;
  for (std::size_t a = 0; a < members.size(); ++a) ++sizes[root(a)];
  std::vector<std::size_t> out;
  for (const auto& [r, n] : sizes) out.push_back(n);
  std::sort(out.rbegin(), out.rend());
  return out;
}

// Points per instance id among the points of the car space.
std::map<uint32_t, std::size_t> carSpaceSizes(const PanopticLabels& labels) {
  std::map<uint32_t, std::size_t> sizes;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels.instance(i) != 0 && instanceSpaceOf(labels.semantic(i)) == 10u) {
      ++sizes[labels.instance(i)];
    }
  }
  return sizes;
}

TEST(StudioInstanceSize, ProvenanceInPlainWordsAndSplitByGapsLeavesNoTinyPieces) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  test::copyLabelledScans(dir, 1);
  auto window = test::openStudio(dir.path(), StudioOptions());
  InstancePanelDock* panel = window->session()->instancePanel();
  panel->raise();
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel->isVisible() && panel->rowCount() > 0; }));
  const AnnotationDocument* doc = window->editing()->document();
  ASSERT_NE(doc, nullptr);
  // Every instance of the label file is the dataset's ground truth (it read "manual").
  for (int r = 0; r < panel->rowCount(); ++r) {
    EXPECT_EQ(panel->cellText(r, 3), "ground truth") << "row " << r;
  }
  auto* min_points = panel->findChild<QSpinBox*>("MinInstancePoints");
  auto* rule = panel->findChild<QComboBox*>("SmallPieceRule");
  auto* distance = panel->findChild<QDoubleSpinBox*>();
  ASSERT_TRUE(min_points && rule && distance);
  EXPECT_EQ(min_points->value(), 20);

  // An annotator's new person reads "manual".
  window->session()->palette()->setCurrentClass(30);
  window->activateWindow();
  QTest::keyClick(window.get(), Qt::Key_2);
  RangeImageView* view = window->rangeView();
  const int w = view->imageWidth(), col = test::middleColumn(view);
  const std::vector<uint32_t> before_person = doc->labels().values();
  test::lassoRectangle(view, view->pixelCentre(22 * w + col), view->pixelCentre(26 * w + col + 8),
                       Qt::ShiftModifier);
  const auto person = test::changedPoints(before_person, doc->labels().values());
  ASSERT_FALSE(person.empty());
  const InstanceRef made{30, doc->labels().instance(person.front())};
  ASSERT_TRUE(test::waitForEditingPanels(*window));
  int made_row = -1;
  for (int r = 0; r < panel->rowCount(); ++r) {
    if (panel->instanceAt(r) == made) made_row = r;
  }
  ASSERT_GE(made_row, 0);
  EXPECT_EQ(panel->cellText(made_row, 3), "manual");
  QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier);
  ASSERT_EQ(doc->labels().values(), before_person);

  // The largest ground-truth car, and a gap distance that cuts pieces below 20 points off it.
  const std::vector<InstanceSummary> instances = listInstances(doc->labels());
  InstanceRef car;
  uint32_t most = 0;
  for (const InstanceSummary& s : instances) {
    if (s.ref.semantic == 10 && s.point_count > most) most = s.point_count, car = s.ref;
  }
  ASSERT_GT(most, 40u);
  const std::vector<uint32_t> members = instanceMembers(doc->labels(), car);
  float gap = 0.f;
  std::vector<std::size_t> pieces;
  for (float d : {0.3f, 0.2f, 0.15f, 0.1f, 0.05f}) {
    pieces = pieceSizes(doc->scan(), members, d);
    if (pieces.size() > 1 && pieces.back() < 20) {
      gap = d;
      break;
    }
  }
  ASSERT_GT(gap, 0.f) << "no gap distance splits small pieces off car " << car.id;
  std::size_t small_points = 0, big_pieces = 0;
  for (std::size_t k = 1; k < pieces.size(); ++k) {
    if (pieces[k] < 20) {
      small_points += pieces[k];
    } else {
      ++big_pieces;
    }
  }
  distance->setValue(gap);
  const std::vector<uint32_t> original = doc->labels().values();
  const std::map<uint32_t, std::size_t> sizes_before = carSpaceSizes(doc->labels());

  // Unlabelled: exactly the small pieces' points lose their labels; one id per big piece.
  rule->setCurrentIndex(rule->findData(static_cast<int>(SmallPieceRule::kUnlabel)));
  panel->selectInstances({car});
  QTest::mouseClick(buttonOf(*panel, "Split (gap)"), Qt::LeftButton);
  std::size_t unlabelled = 0;
  std::set<uint32_t> ids;
  for (uint32_t p : members) {
    if (doc->labels().semantic(p) == 0) {
      ++unlabelled;
    } else {
      ids.insert(doc->labels().instance(p));
    }
  }
  EXPECT_EQ(unlabelled, small_points);
  EXPECT_EQ(ids.size(), 1 + big_pieces);
  for (const auto& [id, n] : carSpaceSizes(doc->labels())) {
    if (!sizes_before.count(id)) {
      EXPECT_GE(n, 20u) << "new instance " << id;
    }
  }
  QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier);
  ASSERT_EQ(doc->labels().values(), original);

  // Join (the default): nothing is unlabelled and every new id has at least 20 points.
  rule->setCurrentIndex(rule->findData(static_cast<int>(SmallPieceRule::kJoinNearest)));
  panel->selectInstances({car});
  QTest::mouseClick(buttonOf(*panel, "Split (gap)"), Qt::LeftButton);
  std::size_t new_ids = 0;
  for (uint32_t p : members) ASSERT_NE(doc->labels().semantic(p), 0u) << "point " << p;
  for (const auto& [id, n] : carSpaceSizes(doc->labels())) {
    if (sizes_before.count(id)) continue;
    ++new_ids;
    EXPECT_GE(n, 20u) << "new instance " << id;
  }
  EXPECT_EQ(new_ids, big_pieces);
  // The split-off pieces are this session's work; the rest of the car is still ground truth.
  ASSERT_TRUE(test::waitForEditingPanels(*window));
  for (int r = 0; r < panel->rowCount(); ++r) {
    const InstanceRef ref = panel->instanceAt(r);
    if (instanceSpaceOf(ref.semantic) != 10u) continue;
    if (!sizes_before.count(ref.id)) {
      EXPECT_EQ(panel->cellText(r, 3), "manual") << ref.id;
    }
    if (ref == car) {
      EXPECT_EQ(panel->cellText(r, 3), "ground truth");
    }
  }
}

}  // namespace
}  // namespace lps
