// main() of the GUI tests: one QApplication for all tests, made only when a display exists
// (test discovery at build time runs without one).

#include <QVTKOpenGLNativeWidget.h>
#include <gtest/gtest.h>

#include <QApplication>
#include <QSurfaceFormat>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "tests/widgets/StudioTestSupport.h"

namespace lps::test {
bool& haveDisplay() {
  static bool have = false;
  return have;
}
}  // namespace lps::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const char* display = std::getenv("DISPLAY");
  lps::test::haveDisplay() = display && *display;
  std::unique_ptr<QApplication> app;
  if (lps::test::haveDisplay()) {
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    app = std::make_unique<QApplication>(argc, argv);
    QApplication::setOrganizationName("LPS Studio Tests");
    QApplication::setApplicationName("lps-studio-tests");
  }
  return RUN_ALL_TESTS();
}
