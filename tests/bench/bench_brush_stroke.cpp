// One brush-stroke sample in lps-studio on the real 124k-point scan 000000 (run under xvfb-run):
// the mouse move event in the range image -> brush selection (radius 5, hidden points included)
// -> AnnotationDocument label change inside the stroke -> colour patch -> new colours written
// into the 3D view's point colours and the range image. Rendering follows asynchronously at the
// next frame and is measured by bench_studio. Target: < 16 ms per sample. Argument: radius.
// xvfb-run -a -s "-screen 0 1920x1080x24" build/tests/bench/bench_brush_stroke

#include <QVTKOpenGLNativeWidget.h>
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QSurfaceFormat>
#include <QThread>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "app/studio/StudioFeatures.h"
#include "model/io/ResourcePaths.h"
#include "tests/support/TestData.h"
#include "widgets/editing/ClassPaletteDock.h"
#include "widgets/editing/EditingSession.h"
#include "widgets/rangeview/RangeImageView.h"

namespace lps {
namespace {

MainWindow* g_window = nullptr;

void send(QWidget* widget, QEvent::Type type, QPointF pos, Qt::MouseButton button,
          Qt::MouseButtons buttons) {
  QMouseEvent event(type, pos, widget->mapToGlobal(pos.toPoint()), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(widget, &event);
}

bool prepareWindow() {
  Result<LabelSchema> schema = LabelSchema::load(defaultSchemaPath());
  if (!schema) return false;
  g_window = new LpsStudioWindow(
      schema.value(),
      StudioOptions().useSettings(false).errorDialogs(false).unsavedAnswer("discard"));
  g_window->resize(1600, 1000);
  g_window->show();
  // A copy of the scan in a temp dataset: the stroke's autosave journal must not land in the
  // shared data.
  static test::TempDir dir;
  std::error_code ec;
  std::filesystem::create_directories(dir.file("sequences/00/velodyne"), ec);
  std::filesystem::create_directories(dir.file("sequences/00/labels"), ec);
  std::filesystem::copy_file(test::sharedData("semantickitti/sequences/00/velodyne/000000.bin"),
                             dir.file("sequences/00/velodyne/000000.bin"), ec);
  std::filesystem::copy_file(test::sharedData("semantickitti/sequences/00/labels/000000.label"),
                             dir.file("sequences/00/labels/000000.label"), ec);
  if (ec || !g_window->openPath(QString::fromStdString(dir.path()))) return false;
  QElapsedTimer timer;
  timer.start();
  while (g_window->currentIndex() != 0 && timer.elapsed() < 60000) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    QThread::msleep(5);
  }
  return g_window->currentIndex() == 0;
}

void BM_BrushStrokeSample(benchmark::State& state) {
  RangeImageView* view = g_window->rangeView();
  g_window->session()->setEditTool(MainWindow::EditTool::kBrush);
  g_window->session()->setBrushRadius(static_cast<float>(state.range(0)));
  g_window->session()->setIncludeHidden(true);
  const int width = view->imageWidth();
  int col = 100, samples = 0;
  std::size_t points = 0;
  auto press = [&] {
    send(view, QEvent::MouseButtonPress, view->pixelCentre(32 * width + col), Qt::LeftButton,
         Qt::LeftButton);
  };
  const AnnotationDocument* doc = g_window->editing()->document();
  if (!doc) return state.SkipWithError("no document");
  const uint64_t revision = doc->revision();
  std::size_t changed_points = 0;
  const QMetaObject::Connection counting = QObject::connect(
      g_window->editing(), &AnnotationController::labelsChanged,
      [&changed_points](const std::vector<uint32_t>& points) { changed_points += points.size(); });
  press();
  for (auto _ : state) {
    // Every sample relabels its whole disk: the class alternates between car and road.
    g_window->session()->palette()->setCurrentClass(samples % 2 ? 10u : 40u);
    col = 100 + (col - 99) % 1800;
    send(view, QEvent::MouseMove, view->pixelCentre(32 * width + col), Qt::NoButton,
         Qt::LeftButton);
    if (++samples % 200 == 0) {  // a new stroke now and then, as an annotator would
      state.PauseTiming();
      send(view, QEvent::MouseButtonRelease, view->pixelCentre(32 * width + col), Qt::LeftButton,
           Qt::NoButton);
      press();
      state.ResumeTiming();
    }
  }
  send(view, QEvent::MouseButtonRelease, view->pixelCentre(32 * width + col), Qt::LeftButton,
       Qt::NoButton);
  points = g_window->currentScan()->pointCount();
  state.counters["points"] = double(points);
  // 1 when every sample changed labels (each is a document edit).
  state.counters["edits_per_sample"] =
      double(doc->revision() - revision) / double(std::max<int>(1, samples));
  state.counters["points_per_sample"] = double(changed_points) / double(std::max<int>(1, samples));
  QObject::disconnect(counting);
}
// Radius 5 (about 80 pixels, ~130 points) and 20 (about 1,250 pixels, ~2,000 points).
BENCHMARK(BM_BrushStrokeSample)->Arg(5)->Arg(20)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace lps

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    std::fprintf(stderr, "bench_brush_stroke needs an X display: run it under xvfb-run\n");
    return 1;
  }
  if (!lps::test::haveSharedData()) {
    std::fprintf(stderr, "bench_brush_stroke needs the shared data\n");
    return 1;
  }
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  if (!lps::prepareWindow()) {
    std::fprintf(stderr, "could not open the sequence\n");
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  delete lps::g_window;
  return 0;
}
