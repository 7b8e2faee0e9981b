// Issue 19, item 6: the palette offers every raw class of the schema (moving-car, lane-marking,
// ...) besides the 19 benchmark classes, with keys for both, and a moving car painted with it
// stays raw 252 through the edit, the status bar, the instance list and the saved file.

#include <gtest/gtest.h>

#include <QListWidget>
#include <QTest>
#include <set>

#include "model/io/LabelFile.h"
#include "tests/widgets/AnnotatorTestSupport.h"
#include "widgets/editing/ClassPaletteDock.h"
#include "widgets/editing/InstancePanelDock.h"
#include "widgets/window/StudioStatusBar.h"

namespace lps {
namespace {

TEST(StudioPalette, AllClassesOfferMovingCarWhoseRawIdSurvivesTheEditAndTheSave) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  test::copyLabelledScans(dir, 1);
  auto window = test::openStudio(dir.path(), StudioOptions());
  ClassPaletteDock* palette = window->session()->palette();
  const LabelSchema& schema = window->schema();
  auto* list = palette->findChild<QListWidget*>();
  ASSERT_NE(list, nullptr);

  // Benchmark palette: 19 classes and unlabelled; a moving car cannot be picked.
  EXPECT_EQ(palette->mode(), PaletteMode::kBenchmark);
  EXPECT_EQ(list->count(), 20);
  palette->setCurrentClass(252);
  EXPECT_NE(palette->currentClass(), 252u);

  // Ctrl+T: every class of the YAML, one row each (34 in semantic-kitti.yaml).
  window->activateWindow();
  QTest::keyClick(window.get(), Qt::Key_T, Qt::ControlModifier);
  ASSERT_EQ(palette->mode(), PaletteMode::kAllClasses);
  ASSERT_EQ(static_cast<std::size_t>(list->count()), schema.rawNames().size());
  std::set<uint32_t> rows;
  for (int r = 0; r < list->count(); ++r)
    rows.insert(list->item(r)->data(Qt::UserRole + 1).toUInt());
  for (const auto& [raw, name] : schema.rawNames()) EXPECT_TRUE(rows.count(raw)) << name;
  // The benchmark keys keep their classes; the others follow in raw id order from 20:
  // outlier 20, bus 21, on-rails 22, other-structure 23, lane-marking 24, other-object 25,
  // moving-car 26, ..., moving-other-vehicle 33.
  QTest::keyClick(window.get(), Qt::Key_Exclam, Qt::ShiftModifier);  // Shift+1, US keyboard
  EXPECT_EQ(palette->currentClass(), 10u);
  QTest::keyClick(window.get(), Qt::Key_5, Qt::AltModifier | Qt::ShiftModifier);
  EXPECT_EQ(palette->currentClass(), 60u);
  EXPECT_EQ(palette->currentText(), "lane-marking");
  QTest::keyClick(window.get(), Qt::Key_4,
                  Qt::ControlModifier | Qt::AltModifier | Qt::ShiftModifier);
  EXPECT_EQ(palette->currentClass(), 259u);
  QTest::keyClick(window.get(), Qt::Key_7, Qt::AltModifier | Qt::ShiftModifier);
  ASSERT_EQ(palette->currentClass(), 252u);
  EXPECT_EQ(window->editing()->currentClass(), 252u);
  EXPECT_TRUE(window->keyMapText().contains("Ctrl+T"));

  // Shift+lasso in the range image: a new moving-car instance.
  const AnnotationDocument* doc = window->editing()->document();
  ASSERT_NE(doc, nullptr);
  const std::vector<uint32_t> before = doc->labels().values();
  QTest::keyClick(window.get(), Qt::Key_2);
  RangeImageView* view = window->rangeView();
  const int w = view->imageWidth(), col = test::middleColumn(view);
  test::lassoRectangle(view, view->pixelCentre(20 * w + col), view->pixelCentre(30 * w + col + 20),
                       Qt::ShiftModifier);
  const std::vector<uint32_t> changed = test::changedPoints(before, doc->labels().values());
  ASSERT_GT(changed.size(), 20u);
  const uint32_t id = doc->labels().instance(changed.front());
  ASSERT_NE(id, 0u);
  for (uint32_t p : changed) ASSERT_EQ(doc->labels().raw(p), PanopticLabels::compose(252, id));

  // The status bar names the raw class under the cursor.
  const int pixel = window->currentScan()->image.pixelOfPoint(changed.front());
  ASSERT_GE(pixel, 0);
  test::sendMouse(view, QEvent::MouseMove, view->pixelCentre(pixel), Qt::NoButton, Qt::NoButton);
  EXPECT_TRUE(window->studioStatusBar()->cursorText().contains("moving-car (252)"))
      << window->studioStatusBar()->cursorText().toStdString();
  // The instance list names it too.
  ASSERT_TRUE(test::waitForEditingPanels(*window));
  InstancePanelDock* panel = window->session()->instancePanel();
  int row = -1;
  for (int r = 0; r < panel->rowCount(); ++r) {
    if (panel->instanceAt(r) == InstanceRef{252, id}) row = r;
  }
  ASSERT_GE(row, 0);
  EXPECT_EQ(panel->cellText(row, 1), "moving-car");

  // Saved as raw 252, not the learning class's static car.
  QTest::keyClick(window.get(), Qt::Key_S, Qt::ControlModifier);
  Result<PanopticLabels> saved = readLabelFile(dir.file("sequences/00/labels/000000.label"));
  ASSERT_TRUE(saved) << saved.message();
  for (uint32_t p : changed) ASSERT_EQ(saved->raw(p), PanopticLabels::compose(252, id)) << p;

  // Back to the benchmark palette: moving-car is not listed, the first class is current.
  QTest::keyClick(window.get(), Qt::Key_T, Qt::ControlModifier);
  EXPECT_EQ(palette->mode(), PaletteMode::kBenchmark);
  EXPECT_EQ(list->count(), 20);
  EXPECT_EQ(palette->currentClass(), 10u);
}

}  // namespace
}  // namespace lps
