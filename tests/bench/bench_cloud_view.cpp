// The 3D view alone on the real 124,668-point scan 00/000000 in semantic colours (run under
// xvfb-run; Mesa software GL there): a camera frame of the full cloud and of the sparse cloud
// drawn while the camera moves, and a frame after new colours (all points, or the ~2,000 points
// of a brush stroke), so that the cost of a colour update is the difference to a camera frame.
// xvfb-run -a -s "-screen 0 1920x1080x24" build/tests/bench/bench_cloud_view
// Wall time is what the user waits; the CPU column is the CPU of all this process's threads
// (Mesa's render threads included).

#include <benchmark/benchmark.h>

#include <QApplication>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "model/io/ResourcePaths.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/viewing/ColourMode.h"
#include "tests/bench/GuiBenchmarkMain.h"
#include "tests/support/TestData.h"
#include "widgets/cloudview/PointCloudView.h"

namespace lps {
namespace {

PointCloudView* g_view = nullptr;
std::vector<Rgb> g_colours;

bool prepareView() {
  Result<LabelSchema> schema = LabelSchema::load(defaultSchemaPath());
  Result<SemanticKittiDataset> dataset =
      SemanticKittiDataset::open(test::sharedData("semantickitti"), {"00"});
  if (!schema || !dataset) return false;
  Result<ViewedScanPtr> scan = loadViewedScan(dataset.value().allScans().front());
  if (!scan) return false;
  g_colours = colourPoints(ColourMode::kSemantic, *scan.value(), schema.value());
  // About the size the view has in lps-studio's 1600 x 1000 main window.
  g_view = new PointCloudView();
  g_view->resize(1000, 900);
  g_view->show();
  g_view->setScan(scan.value());
  g_view->setPointColours(g_colours);
  g_view->applyCameraPreset(CameraPreset::kOrbit);
  for (int i = 0; i < 5; ++i) QCoreApplication::processEvents();
  g_view->renderNow();
  return true;
}

void frame() {
  g_view->orbitCamera(2.0);
  g_view->renderNow();
  QCoreApplication::processEvents();
}

// Arg 1: the sparse cloud drawn while the camera moves; 0: the full cloud.
void BM_CameraFrame(benchmark::State& state) {
  g_view->setInteracting(state.range(0) != 0);
  for (auto _ : state) frame();
  g_view->setInteracting(false);
  state.counters["fps"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CameraFrame)->ArgName("interactive")->Arg(0)->Arg(1)->Apply(test::wallAndProcessCpu);

// New colours for every point (a colour mode switch), then a frame.
void BM_AllColoursAndFrame(benchmark::State& state) {
  std::vector<Rgb> shifted = g_colours;
  int k = 0;
  for (auto _ : state) {
    for (Rgb& c : shifted) c.r = static_cast<uint8_t>(c.r ^ 1);
    g_view->setPointColours(++k % 2 ? shifted : g_colours);
    frame();
  }
  g_view->setPointColours(g_colours);
}
BENCHMARK(BM_AllColoursAndFrame)->Apply(test::wallAndProcessCpu);

// New colours for 2,000 points (a brush stroke sample), then a frame.
void BM_StrokeColoursAndFrame(benchmark::State& state) {
  std::vector<uint32_t> points;
  std::vector<Rgb> colours;
  for (uint32_t i = 0; i < 2000; ++i) points.push_back(40000 + i);
  int k = 0;
  for (auto _ : state) {
    const uint8_t v = ++k % 2 ? 255 : 0;
    colours.assign(points.size(), Rgb{v, v, 0});
    g_view->updatePointColours(points, colours);
    frame();
  }
  g_view->setPointColours(g_colours);
}
BENCHMARK(BM_StrokeColoursAndFrame)->Apply(test::wallAndProcessCpu);

}  // namespace
}  // namespace lps

int main(int argc, char** argv) {
  return lps::test::runGuiBenchmarks(argc, argv, "bench_cloud_view", lps::prepareView,
                                     [] { delete lps::g_view; });
}
