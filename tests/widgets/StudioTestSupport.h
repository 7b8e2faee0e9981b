#pragma once
// Shared by the GUI tests: the QApplication made in studio_test_main.cpp, skipping without a
// display, and waiting for a window to show a scan.

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QString>

#include "model/io/ResourcePaths.h"
#include "model/schema/LabelSchema.h"
#include "widgets/studio/MainWindow.h"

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

}  // namespace lps::test

#define LPS_REQUIRE_DISPLAY()                                           \
  do {                                                                  \
    if (!::lps::test::haveDisplay())                                    \
      GTEST_SKIP() << "no X display: run the GUI tests under xvfb-run"; \
  } while (0)
