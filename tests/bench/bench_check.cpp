// The consistency checks (lps check, the Problems dock) on the real 124,668-point scan 00/000000:
// all checks of one scan, the isolation check's neighbour search on its own, and the flicker
// check between the registered frames 0 and 1 of the real run.

#include <benchmark/benchmark.h>

#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/io/ResourcePaths.h"
#include "model/io/SemanticKittiDataset.h"
#include "model/workflow/ScanConsistency.h"
#include "model/workflow/SequenceConsistency.h"
#include "model/workflow/VoxelNeighbourhood.h"
#include "tests/support/TestData.h"

namespace {

struct RealFrames {
  lps::Scan scans[2];
  lps::PanopticLabels labels[2];
  lps::Poses poses;
  lps::LabelSchema schema;
  bool ok = false;
};

const RealFrames& frames() {
  static const RealFrames f = [] {
    RealFrames r;
    auto schema = lps::LabelSchema::load(lps::defaultSchemaPath());
    auto dataset =
        lps::SemanticKittiDataset::open(lps::test::sharedData("semantickitti_seq00_run"));
    if (!schema || !dataset) return r;
    r.schema = std::move(*schema);
    const auto& scans = dataset->sequences().at(0).scans;
    for (int k = 0; k < 2; ++k) {
      auto scan = lps::SemanticKittiDataset::loadScan(scans[k]);
      if (!scan) return r;
      auto labels = lps::SemanticKittiDataset::loadLabels(scans[k], scan->size());
      if (!labels) return r;
      r.scans[k] = std::move(*scan);
      r.labels[k] = std::move(*labels);
    }
    auto poses = dataset->lidarPoses("00");
    if (!poses) return r;
    r.poses = std::move(*poses);
    r.ok = true;
    return r;
  }();
  return f;
}

void BM_CheckScanLabels(benchmark::State& state) {
  const RealFrames& f = frames();
  if (!f.ok) return state.SkipWithError("real run not found under ../shared/data");
  for (auto _ : state) {
    benchmark::DoNotOptimize(lps::checkScanLabels(f.scans[0], f.labels[0], f.schema));
  }
  state.counters["points"] = static_cast<double>(f.scans[0].size());
}
BENCHMARK(BM_CheckScanLabels)->Unit(benchmark::kMillisecond);

void BM_NeighbourhoodBuildAndCount(benchmark::State& state) {
  const RealFrames& f = frames();
  if (!f.ok) return state.SkipWithError("real run not found under ../shared/data");
  for (auto _ : state) {
    const lps::VoxelNeighbourhood grid(f.scans[0].points, 0.5f);
    std::size_t pairs = 0;
    for (uint32_t i = 0; i < f.scans[0].size(); i += 16) {
      grid.forEachNeighbour(i, [&](uint32_t) { return ++pairs, true; });
    }
    benchmark::DoNotOptimize(pairs);
  }
}
BENCHMARK(BM_NeighbourhoodBuildAndCount)->Unit(benchmark::kMillisecond);

void BM_ClassFlicker(benchmark::State& state) {
  const RealFrames& f = frames();
  if (!f.ok) return state.SkipWithError("real run not found under ../shared/data");
  const lps::RegisteredLabels a{&f.scans[0], &f.labels[0], f.poses[0]};
  const lps::RegisteredLabels b{&f.scans[1], &f.labels[1], f.poses[1]};
  for (auto _ : state) {
    benchmark::DoNotOptimize(lps::classFlicker(a, b, f.schema, {}, "00/000001", "00/000000"));
  }
}
BENCHMARK(BM_ClassFlicker)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
