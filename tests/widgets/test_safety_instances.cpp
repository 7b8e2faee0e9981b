// The Instances panel while its tab is showing: a scan switch (Right) lists the new scan's
// instances, and no selection survives it, so Merge cannot act on the next scan's instances that
// happen to share the ids.

#include <gtest/gtest.h>

#include <QPushButton>
#include <QTest>
#include <QTreeWidget>
#include <map>

#include "model/io/LabelFile.h"
#include "tests/widgets/StudioDatasets.h"
#include "widgets/editing/InstancePanelDock.h"

namespace lps {
namespace {

// Instance id -> points, over points with an instance id, counted from the label file.
std::map<uint32_t, uint32_t> instanceSizes(const std::string& label_path) {
  std::map<uint32_t, uint32_t> sizes;
  Result<PanopticLabels> labels = readLabelFile(label_path);
  EXPECT_TRUE(labels) << labels.message();
  if (!labels) return sizes;
  for (std::size_t i = 0; i < labels->size(); ++i) {
    if (labels->instance(i) != 0) ++sizes[labels->instance(i)];
  }
  return sizes;
}

std::map<uint32_t, uint32_t> listedSizes(const InstancePanelDock& panel) {
  std::map<uint32_t, uint32_t> listed;
  for (int r = 0; r < panel.rowCount(); ++r) {
    listed[panel.instanceAt(r).id] = panel.cellText(r, 2).toUInt();
  }
  return listed;
}

QPushButton* buttonOf(InstancePanelDock& panel, const QString& text) {
  for (QPushButton* b : panel.findChildren<QPushButton*>()) {
    if (b->text() == text) return b;
  }
  return nullptr;
}

TEST(StudioInstancesPanel, RightShowsTheNextScansInstancesAndDropsTheSelection) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  test::copyLabelledScans(dir, 2);
  auto window = test::openStudio(dir.path(), StudioOptions());
  InstancePanelDock* panel = window->session()->instancePanel();
  panel->raise();
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel->isVisible() && panel->rowCount() > 0; }));
  // Each real scan's instances have their own ids (cars 208-219, a motorcyclist 1, ...), with
  // the point counts of its own file.
  const auto first = instanceSizes(dir.file("sequences/00/labels/000000.label"));
  const auto second = instanceSizes(dir.file("sequences/00/labels/000001.label"));
  ASSERT_NE(first, second);
  EXPECT_EQ(listedSizes(*panel), first);

  // Two cars selected with the mouse, as an annotator would before pressing Merge.
  auto* list = panel->findChild<QTreeWidget*>();
  ASSERT_NE(list, nullptr);
  ASSERT_GE(list->topLevelItemCount(), 2);
  QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::NoModifier,
                    list->visualItemRect(list->topLevelItem(0)).center());
  QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::ControlModifier,
                    list->visualItemRect(list->topLevelItem(1)).center());
  const std::vector<InstanceRef> chosen = panel->selectedInstances();
  ASSERT_EQ(chosen.size(), 2u);

  QSignalSpy shown(window.get(), &MainWindow::scanShown);
  window->activateWindow();
  QTest::keyClick(window.get(), Qt::Key_Right);
  ASSERT_TRUE(test::waitForScan(*window, shown, 1));
  ASSERT_TRUE(panel->isVisible());
  ASSERT_TRUE(QTest::qWaitFor([&] { return listedSizes(*panel) == second; }, 10000));
  EXPECT_TRUE(panel->selectedInstances().empty());

  // Both cars exist in scan 1 too: Merge now must not merge them there.
  const AnnotationDocument* doc = window->editing()->document();
  ASSERT_NE(doc, nullptr);
  ASSERT_TRUE(second.count(chosen[0].id) && second.count(chosen[1].id));
  const std::vector<uint32_t> before = doc->labels().values();
  ASSERT_NE(buttonOf(*panel, "Merge"), nullptr);
  QTest::mouseClick(buttonOf(*panel, "Merge"), Qt::LeftButton);
  EXPECT_EQ(doc->labels().values(), before);
  EXPECT_FALSE(doc->isDirty());
}

}  // namespace
}  // namespace lps
