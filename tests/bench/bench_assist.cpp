// Ground segmentation and object clusters on the real 124,668-point scan, one thread.
// build/tests/bench/bench_assist --benchmark_min_time=1

#include <benchmark/benchmark.h>

#include "model/assist/GroundSegmentation.h"
#include "model/assist/ObjectClusters.h"
#include "model/io/PointCloudReaders.h"
#include "tests/support/TestData.h"

namespace {

const lps::Scan& realScan() {
  static const lps::Scan scan = [] {
    auto s =
        lps::readKittiBin(lps::test::sharedData("semantickitti/sequences/00/velodyne/000000.bin"));
    return s ? *s : lps::Scan{};
  }();
  return scan;
}

void BM_GroundSegmentation(benchmark::State& state) {
  const lps::Scan& scan = realScan();
  if (scan.size() == 0) return state.SkipWithError("shared data not found");
  for (auto _ : state) {
    auto ground = lps::segmentGround(scan);
    benchmark::DoNotOptimize(ground.is_ground.data());
  }
  state.counters["points"] = static_cast<double>(scan.size());
}
BENCHMARK(BM_GroundSegmentation)->Unit(benchmark::kMillisecond);

void BM_ObjectClusters(benchmark::State& state) {
  const lps::Scan& scan = realScan();
  if (scan.size() == 0) return state.SkipWithError("shared data not found");
  const auto ground = lps::segmentGround(scan);
  for (auto _ : state) {
    auto clusters = lps::clusterObjects(scan, ground.is_ground);
    benchmark::DoNotOptimize(clusters.cluster_of_point.data());
  }
  state.counters["points"] = static_cast<double>(scan.size());
}
BENCHMARK(BM_ObjectClusters)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
