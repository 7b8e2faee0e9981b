// Click-to-segment on the real 124,668-point scan 0 of sequence 00, one thread: one click's
// selection update (what the window's K tool computes after every click, on the graph it built
// once per scan) and, for scale, building that graph; the same for the aggregation window's
// drawn points of the first 20 scans of the real run.
// build/tests/bench/bench_click_segment --benchmark_min_time=1

#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <memory>

#include "model/aggregation/SequenceAggregate.h"
#include "model/aggregation/VoxelDisplaySubset.h"
#include "model/assist/ClickSegmentation.h"
#include "model/assist/DrawnPointsGraph.h"
#include "model/assist/ScanPointGraph.h"
#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "tests/support/TestData.h"

namespace {

const char* kScan = "semantickitti/sequences/00/velodyne/000000.bin";
const char* kLabels = "semantickitti/sequences/00/labels/000000.label";

struct RealScan {
  lps::Scan scan;
  lps::PointGraph graph;
  std::vector<uint8_t> largest_car;  // per point: the true car with the most points
};

const RealScan* realScan() {
  static const std::unique_ptr<RealScan> loaded = []() -> std::unique_ptr<RealScan> {
    auto scan = lps::readKittiBin(lps::test::sharedData(kScan));
    if (!scan) return nullptr;
    auto labels = lps::readLabelFile(lps::test::sharedData(kLabels), scan->size());
    if (!labels) return nullptr;
    auto out = std::make_unique<RealScan>();
    out->scan = std::move(*scan);
    out->graph = lps::scanPointGraph(out->scan);
    std::map<uint32_t, std::size_t> sizes;
    for (std::size_t i = 0; i < labels->size(); ++i) {
      if (labels->semantic(i) == 10) ++sizes[labels->instance(i)];
    }
    uint32_t car = 0;
    std::size_t most = 0;
    for (const auto& [id, n] : sizes) {
      if (n > most) most = n, car = id;
    }
    out->largest_car.assign(labels->size(), 0);
    for (std::size_t i = 0; i < labels->size(); ++i) {
      out->largest_car[i] = labels->semantic(i) == 10 && labels->instance(i) == car;
    }
    return out;
  }();
  return loaded.get();
}

// The robot's clicks on the largest car: the first `count` of them (positive and negative).
std::vector<lps::Click> robotClicks(const RealScan& s, int count) {
  std::vector<lps::Click> clicks;
  std::vector<uint8_t> selected(s.graph.size(), 0);
  lps::Click next;
  while (static_cast<int>(clicks.size()) < count &&
         lps::nextSimulatedClick(s.graph, s.largest_car, selected, next)) {
    clicks.push_back(next);
    selected = lps::segmentFromClicks(s.graph, clicks);
  }
  return clicks;
}

// The update after the last of `range(0)` clicks: the solve over all clicks made so far and
// the selected points as the list the window shows.
void BM_ClickUpdate(benchmark::State& state) {
  const RealScan* s = realScan();
  if (!s) return state.SkipWithError("shared data not found: ../shared/data/semantickitti");
  const std::vector<lps::Click> clicks = robotClicks(*s, static_cast<int>(state.range(0)));
  std::size_t chosen = 0;
  for (auto _ : state) {
    const std::vector<uint8_t> selected = lps::segmentFromClicks(s->graph, clicks);
    std::vector<uint32_t> points;
    for (std::size_t i = 0; i < selected.size(); ++i) {
      if (selected[i]) points.push_back(static_cast<uint32_t>(i));
    }
    chosen = points.size();
    benchmark::DoNotOptimize(points.data());
  }
  state.counters["clicks"] = static_cast<double>(clicks.size());
  state.counters["selected"] = static_cast<double>(chosen);
  state.counters["points"] = static_cast<double>(s->scan.size());
}
BENCHMARK(BM_ClickUpdate)->Arg(1)->Arg(3)->Arg(5)->Unit(benchmark::kMillisecond);

void BM_ScanPointGraph(benchmark::State& state) {
  const RealScan* s = realScan();
  if (!s) return state.SkipWithError("shared data not found: ../shared/data/semantickitti");
  for (auto _ : state) {
    lps::PointGraph graph = lps::scanPointGraph(s->scan);
    benchmark::DoNotOptimize(graph.edgeCount());
  }
}
BENCHMARK(BM_ScanPointGraph)->Unit(benchmark::kMillisecond)->Iterations(2);

// The aggregation window's graph: the drawn points (0.15 m voxels) of the first 20 scans of the
// real run, and one click on the drawn point nearest the centre of scan 0's largest car.
struct RealWindow {
  std::unique_ptr<lps::SequenceAggregate> aggregate;
  lps::VoxelDisplaySubset subset;
  uint32_t click = 0;
};

const RealWindow* realWindow() {
  static const std::unique_ptr<RealWindow> loaded = []() -> std::unique_ptr<RealWindow> {
    const RealScan* s = realScan();
    auto dataset =
        lps::SemanticKittiDataset::open(lps::test::sharedData("semantickitti_seq00_run"));
    if (!s || !dataset) return nullptr;
    auto aggregate = lps::SequenceAggregate::build(*dataset, "00", 0, 19);
    if (!aggregate) return nullptr;
    auto out = std::make_unique<RealWindow>();
    out->aggregate = std::make_unique<lps::SequenceAggregate>(std::move(*aggregate));
    out->subset = lps::VoxelDisplaySubset::build(out->aggregate->positions());
    // Scan 0 of the run is the labelled scan 0 (same points, the window's first frame).
    Eigen::Vector3f centre = Eigen::Vector3f::Zero();
    int n = 0;
    for (std::size_t i = 0; i < s->largest_car.size(); ++i) {
      if (!s->largest_car[i]) continue;
      centre += Eigen::Vector3f(s->scan.points[i].x, s->scan.points[i].y, s->scan.points[i].z);
      ++n;
    }
    centre /= static_cast<float>(std::max(n, 1));
    float best = 1e9f;
    const auto& drawn = out->subset.displayPoints();
    for (uint32_t v = 0; v < drawn.size(); ++v) {
      const float d = (out->aggregate->positions()[drawn[v]] - centre).norm();
      if (d < best) best = d, out->click = v;
    }
    return out;
  }();
  return loaded.get();
}

void BM_DrawnPointsGraph20Scans(benchmark::State& state) {
  const RealWindow* w = realWindow();
  if (!w)
    return state.SkipWithError("shared data not found: ../shared/data/semantickitti_seq00_run");
  for (auto _ : state) {
    lps::PointGraph graph = lps::drawnPointsGraphBuilder(*w->aggregate, w->subset)();
    benchmark::DoNotOptimize(graph.edgeCount());
  }
  state.counters["drawn"] = static_cast<double>(w->subset.voxelCount());
  state.counters["points"] = static_cast<double>(w->aggregate->size());
}
BENCHMARK(BM_DrawnPointsGraph20Scans)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_DrawnPointsClickUpdate(benchmark::State& state) {
  const RealWindow* w = realWindow();
  if (!w)
    return state.SkipWithError("shared data not found: ../shared/data/semantickitti_seq00_run");
  static const lps::PointGraph graph = lps::drawnPointsGraphBuilder(*w->aggregate, w->subset)();
  const std::vector<lps::Click> clicks = {{w->click, true}};
  std::size_t chosen = 0;
  for (auto _ : state) {
    const std::vector<uint8_t> selected = lps::segmentFromClicks(graph, clicks);
    std::vector<uint32_t> points;
    for (std::size_t i = 0; i < selected.size(); ++i) {
      if (selected[i]) points.push_back(static_cast<uint32_t>(i));
    }
    chosen = points.size();
    benchmark::DoNotOptimize(points.data());
  }
  state.counters["selected"] = static_cast<double>(chosen);
}
BENCHMARK(BM_DrawnPointsClickUpdate)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
