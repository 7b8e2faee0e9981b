#include "ScreenshotMode.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QEventLoop>
#include <QTimer>
#include <cstdio>

#include "model/io/AtomicFile.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/window/ErrorReporter.h"

namespace lps {

namespace {
constexpr int kLoadTimeoutMs = 120000;
}

int runScreenshot(MainWindow& window, const StudioCommandLine& line) {
  window.errors()->setDialogsEnabled(false);
  QString failure;
  QObject::connect(
      window.errors(), &ErrorReporter::errorOccurred,
      [&failure](const QString& file, const QString& message) { failure = file + ": " + message; });
  window.resize(line.size);
  window.show();

  QEventLoop loop;
  int shown = -1;
  QObject::connect(&window, &MainWindow::scanShown, &loop, [&](int index) {
    shown = index;
    if (index == line.scan_index) loop.quit();
  });
  QObject::connect(window.errors(), &ErrorReporter::errorOccurred, &loop, &QEventLoop::quit);
  QTimer::singleShot(kLoadTimeoutMs, &loop, &QEventLoop::quit);
  if (!window.openPath(line.path)) {
    std::fprintf(stderr, "lps-studio: %s\n", qPrintable(failure));
    return 2;
  }
  if (line.scan_index != 0) window.showScan(line.scan_index);
  if (shown != line.scan_index && failure.isEmpty()) loop.exec();
  if (shown != line.scan_index) {
    std::fprintf(stderr, "lps-studio: %s\n",
                 failure.isEmpty() ? "scan did not load in time" : qPrintable(failure));
    return 2;
  }
  if (line.mode) {
    window.setColourMode(*line.mode);
    if (window.colourMode() != *line.mode) {
      std::fprintf(stderr,
                   "lps-studio: colour mode %s needs data this scan does not have; using %s\n",
                   colourModeName(*line.mode).c_str(), colourModeName(window.colourMode()).c_str());
    }
  }
  window.cloudView()->applyCameraPreset(line.camera);
  // Let layouts settle and the GL view paint once before grabbing.
  for (int i = 0; i < 5; ++i) QCoreApplication::processEvents();
  window.cloudView()->renderNow();

  // Encode to memory, then write atomically: a failed run leaves no half-written picture.
  QByteArray png;
  {
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    if (!window.screenshot().save(&buffer, "PNG")) {
      std::fprintf(stderr, "lps-studio: could not encode the screenshot\n");
      return 1;
    }
  }
  const Status written = writeFileAtomically(line.screenshot_file.toStdString(), png.constData(),
                                             static_cast<std::size_t>(png.size()));
  if (!written) {
    std::fprintf(stderr, "lps-studio: %s\n", written.message().c_str());
    return 2;
  }
  std::printf("wrote %s\n", qPrintable(line.screenshot_file));
  return 0;
}

}  // namespace lps
