// lps-studio speed on the real sequence (run under xvfb-run; Mesa software GL there):
//   switching to an already-prefetched 124k-point scan and redrawing both views (target < 200 ms)
//   one interactive camera frame of the 3D view (target >= 20 fps, i.e. <= 50 ms)
// xvfb-run -a -s "-screen 0 1920x1080x24" build/tests/bench/bench_studio
// Wall time is what the user waits; the CPU column is the CPU of all this process's threads
// (Mesa's render threads included), which tells the cost when other work shares the cores.

#include <benchmark/benchmark.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QThread>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "app/studio/StudioFeatures.h"
#include "model/io/ResourcePaths.h"
#include "tests/bench/GuiBenchmarkMain.h"
#include "tests/support/TestData.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/loading/ScanLoader.h"
#include "widgets/rangeview/RangeImageView.h"

namespace lps {
namespace {

MainWindow* g_window = nullptr;

void drainEvents() {
  for (int i = 0; i < 3; ++i) QCoreApplication::processEvents();
}

template <class Predicate>
bool waitUntil(Predicate done, int timeout_ms = 60000) {
  QElapsedTimer timer;
  timer.start();
  while (!done()) {
    if (timer.elapsed() > timeout_ms) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    QThread::msleep(5);
  }
  return true;
}

// Opens the sequence and waits until scans 0 and 1 are decoded and cached.
bool prepareWindow() {
  Result<LabelSchema> schema = LabelSchema::load(defaultSchemaPath());
  if (!schema) return false;
  g_window =
      new LpsStudioWindow(schema.value(), StudioOptions().useSettings(false).errorDialogs(false));
  g_window->resize(1600, 1000);
  g_window->show();
  if (!g_window->openPath(QString::fromStdString(test::sharedData("semantickitti")))) return false;
  if (!waitUntil([] { return g_window->currentIndex() == 0; })) return false;
  return waitUntil([] { return !g_window->loader()->isLoading(); }) &&
         g_window->loader()->isCached(1);
}

void BM_SwitchToPrefetchedScanAndRedraw(benchmark::State& state) {
  int next = 1;
  for (auto _ : state) {
    g_window->showScan(next);  // from the cache: synchronous
    g_window->rangeView()->repaint();
    g_window->cloudView()->renderNow();
    drainEvents();
    if (g_window->currentIndex() != next) state.SkipWithError("scan was not cached");
    next = 1 - next;
  }
  state.counters["points"] = double(g_window->currentScan()->pointCount());
}
BENCHMARK(BM_SwitchToPrefetchedScanAndRedraw)->Apply(test::wallAndProcessCpu);

// A camera frame while the user drags: the sparse interactive cloud (arg 1) or, for
// comparison, the full cloud (arg 0). Boxes and tags shown as by default.
void BM_CameraFrame(benchmark::State& state) {
  PointCloudView* cloud = g_window->cloudView();
  cloud->applyCameraPreset(CameraPreset::kOrbit);
  cloud->setInteracting(state.range(0) != 0);
  for (auto _ : state) {
    cloud->orbitCamera(2.0);
    cloud->renderNow();
    drainEvents();
  }
  cloud->setInteracting(false);
  state.counters["fps"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CameraFrame)->ArgName("interactive")->Arg(1)->Arg(0)->Apply(test::wallAndProcessCpu);

}  // namespace
}  // namespace lps

int main(int argc, char** argv) {
  return lps::test::runGuiBenchmarks(argc, argv, "bench_studio", lps::prepareWindow,
                                     [] { delete lps::g_window; });
}
