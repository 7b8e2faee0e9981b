#pragma once
// Datasets the annotator-safety GUI tests open, copied into temporary folders (the shared data is
// read-only), plus opening a studio window on one and driving the aggregation window from its
// menu.

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QInputDialog>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "app/studio/StudioFeatures.h"
#include "tests/support/TestData.h"
#include "tests/widgets/StudioTestSupport.h"
#include "widgets/aggregation/AggregateWindow.h"

namespace lps::test {

inline std::string frameName(int frame) {
  std::string digits = std::to_string(frame);
  return std::string(6 - digits.size(), '0') + digits;
}

// The first `lines` lines of a text file.
inline void copyFirstLines(const std::string& from, const std::string& to, int lines) {
  std::ifstream in(from);
  std::ofstream out(to);
  std::string line;
  for (int k = 0; k < lines && std::getline(in, line); ++k) out << line << '\n';
}

inline std::string runSequence() { return sharedData("semantickitti_seq00_run/sequences/00"); }
inline bool haveRunData() { return std::filesystem::is_directory(runSequence()); }

// Scans 0..count-1 of the real 101-scan run (PCD without remission; labels for 0-2 only), with
// their poses, calibration and times, as sequence 00 of a dataset in `dir`.
inline void copyRunScans(const TempDir& dir, int count) {
  namespace fs = std::filesystem;
  const std::string from = runSequence(), to = dir.file("sequences/00");
  fs::create_directories(to + "/velodyne");
  fs::create_directories(to + "/labels");
  for (int k = 0; k < count; ++k) {
    const std::string frame = frameName(k);
    fs::copy_file(from + "/velodyne/" + frame + ".pcd", to + "/velodyne/" + frame + ".pcd");
    if (fs::exists(from + "/labels/" + frame + ".label")) {
      fs::copy_file(from + "/labels/" + frame + ".label", to + "/labels/" + frame + ".label");
    }
  }
  fs::copy_file(from + "/calib.txt", to + "/calib.txt");
  copyFirstLines(from + "/poses.txt", to + "/poses.txt", count);
  copyFirstLines(from + "/times.txt", to + "/times.txt", count);
}

// The labelled real scans 000000..count-1 (KITTI .bin and .label) as sequence 00 in `dir`.
inline void copyLabelledScans(const TempDir& dir, int count) {
  namespace fs = std::filesystem;
  const std::string to = dir.file("sequences/00");
  fs::create_directories(to + "/velodyne");
  fs::create_directories(to + "/labels");
  for (int k = 0; k < count; ++k) {
    const std::string frame = frameName(k);
    fs::copy_file(sharedData("semantickitti/sequences/00/velodyne/" + frame + ".bin"),
                  to + "/velodyne/" + frame + ".bin");
    fs::copy_file(sharedData("semantickitti/sequences/00/labels/" + frame + ".label"),
                  to + "/labels/" + frame + ".label");
  }
}

inline std::unique_ptr<MainWindow> openStudio(const std::string& dataset, StudioOptions options) {
  auto window = std::make_unique<LpsStudioWindow>(studioSchema(),
                                                  options.useSettings(false).errorDialogs(false));
  window->resize(1400, 900);
  window->show();
  EXPECT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  QApplication::setActiveWindow(window.get());
  QSignalSpy shown(window.get(), &MainWindow::scanShown);
  EXPECT_TRUE(window->openPath(QString::fromStdString(dataset)));
  EXPECT_TRUE(waitForScan(*window, shown, 0));
  return window;
}

inline void sendMouse(QWidget* widget, QEvent::Type type, QPointF pos, Qt::MouseButton button,
                      Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
  QMouseEvent event(type, pos, widget->mapToGlobal(pos.toPoint()), button, buttons, modifiers);
  QApplication::sendEvent(widget, &event);
}

// Ctrl+Shift+A in the main window, answering its "how many scans" dialog with `scans`; returns
// the aggregation window once it has loaded (null on failure).
inline AggregateWindow* openAggregationFromMenu(MainWindow& window, int scans) {
  auto* action = window.findChild<QAction*>("AggregateScansAction");
  if (!action) return nullptr;
  // The dialog runs its own event loop: answer it from a timer once it shows.
  QTimer answer;
  answer.setInterval(10);
  QObject::connect(&answer, &QTimer::timeout, [&answer, scans] {
    auto* dialog = qobject_cast<QInputDialog*>(QApplication::activeModalWidget());
    if (!dialog) return;
    dialog->setIntValue(scans);
    dialog->accept();
    answer.stop();
  });
  answer.start();
  action->trigger();
  auto* aggregate = window.findChild<AggregateWindow*>("AggregateWindow");
  if (!aggregate) return nullptr;
  if (!QTest::qWaitFor([aggregate] { return aggregate->hasAggregate(); }, 120000)) return nullptr;
  return aggregate;
}

// A box drawn with the aggregation window's box tool.
inline void dragAggregateBox(AggregateWindow& aggregate, const QRect& box) {
  aggregate.setTool(CloudTool::kBox);
  PointCloudView* view = aggregate.view();
  QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, box.topLeft());
  QMouseEvent move(QEvent::MouseMove, box.bottomRight(), Qt::NoButton, Qt::LeftButton,
                   Qt::NoModifier);
  QApplication::sendEvent(view, &move);
  QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, box.bottomRight());
}

}  // namespace lps::test

#define LPS_REQUIRE_RUN_DATA()                                                 \
  do {                                                                         \
    if (!::lps::test::haveRunData())                                           \
      GTEST_SKIP() << "the real run is not at " << ::lps::test::runSequence(); \
  } while (0)
