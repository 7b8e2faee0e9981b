#pragma once
// The window the Assist GUI tests open: the real scan 0 (and with `scans` 2, scan 1) of sequence
// 00 in a dataset of its own without labels, so that every point starts unlabelled.

#include <gtest/gtest.h>

#include <QApplication>
#include <QSignalSpy>
#include <QTest>
#include <filesystem>
#include <memory>

#include "tests/support/TestData.h"
#include "tests/widgets/StudioTestSupport.h"

namespace lps::test {

inline const char* kAssistScan0 = "semantickitti/sequences/00/velodyne/000000.bin";
inline const char* kAssistLabels0 = "semantickitti/sequences/00/labels/000000.label";

inline std::unique_ptr<MainWindow> openUnlabelledScan(const TempDir& dir, int scans = 1) {
  namespace fs = std::filesystem;
  fs::create_directories(dir.file("sequences/00/velodyne"));
  fs::copy_file(sharedData(kAssistScan0), dir.file("sequences/00/velodyne/000000.bin"));
  if (scans > 1) {
    fs::copy_file(sharedData("semantickitti/sequences/00/velodyne/000001.bin"),
                  dir.file("sequences/00/velodyne/000001.bin"));
  }
  auto window = std::make_unique<LpsStudioWindow>(
      studioSchema(), StudioOptions().useSettings(false).errorDialogs(false));
  window->resize(1200, 800);
  window->show();
  EXPECT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  QApplication::setActiveWindow(window.get());
  QSignalSpy shown(window.get(), &MainWindow::scanShown);
  EXPECT_TRUE(window->openPath(QString::fromStdString(dir.path())));
  EXPECT_TRUE(waitForScan(*window, shown, 0));
  EXPECT_TRUE(QTest::qWaitFor([&] { return window->editing()->document() != nullptr; }, 30000));
  return window;
}

}  // namespace lps::test
