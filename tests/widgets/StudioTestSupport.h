#pragma once
// Shared by the GUI tests: the QApplication made in studio_test_main.cpp, skipping without a
// display, and waiting for a window to show a scan or to refresh its editing panels.

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QString>
#include <QTest>

#include "app/studio/StudioFeatures.h"
#include "model/io/ResourcePaths.h"
#include "model/schema/LabelSchema.h"
#include "widgets/editing/EditingSession.h"

namespace lps::test {

// Set by main: false when no X display was found (run under xvfb-run).
bool& haveDisplay();

inline LabelSchema studioSchema() {
  Result<LabelSchema> schema = LabelSchema::load(defaultSchemaPath());
  if (!schema) ADD_FAILURE() << schema.message();
  return schema ? schema.value() : LabelSchema();
}

// Waits (processing events) until the window shows scan `index`; false on timeout.
inline bool waitForScan(MainWindow& window, QSignalSpy& shown, int index, int timeout_ms = 30000) {
  if (window.currentIndex() == index && window.currentScan()) return true;
  while (shown.wait(timeout_ms)) {
    if (window.currentIndex() == index) return true;
  }
  return window.currentIndex() == index;
}

// Processes events until the window's debounced instance list and class counts have caught up
// with the last edit; false on timeout.
inline bool waitForEditingPanels(const MainWindow& window, int timeout_ms = 30000) {
  return QTest::qWaitFor([&] { return !window.session()->panelsPending(); }, timeout_ms);
}

}  // namespace lps::test

#define LPS_REQUIRE_DISPLAY()                                           \
  do {                                                                  \
    if (!::lps::test::haveDisplay())                                    \
      GTEST_SKIP() << "no X display: run the GUI tests under xvfb-run"; \
  } while (0)
