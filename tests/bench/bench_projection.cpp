// Scan unfolding + range image, and kNN back-projection, on the real 124,668-point scan.
// Reference figures for the same scan on the same machine: tests/bench/unfolding_reference.py.

#include <benchmark/benchmark.h>

#include "model/backprojection/KnnBackProjector.h"
#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/projection/ScanProjector.h"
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

void BM_UnfoldAndBuildRangeImage(benchmark::State& state) {
  const lps::Scan& scan = realScan();
  if (scan.size() == 0) return state.SkipWithError("shared data not found");
  for (auto _ : state) {
    auto projected = lps::projectScan(scan, lps::ProjectionConfig());
    benchmark::DoNotOptimize(projected.image.channels().data());
  }
  state.counters["points"] = static_cast<double>(scan.size());
}
BENCHMARK(BM_UnfoldAndBuildRangeImage)->Unit(benchmark::kMillisecond);

// The two halves of the one above.
void BM_UnfoldScan(benchmark::State& state) {
  const lps::Scan& scan = realScan();
  if (scan.size() == 0) return state.SkipWithError("shared data not found");
  for (auto _ : state) {
    auto assignment = lps::unfoldScan(scan);
    benchmark::DoNotOptimize(assignment.column.data());
  }
}
BENCHMARK(BM_UnfoldScan)->Unit(benchmark::kMillisecond);

void BM_BuildRangeImage(benchmark::State& state) {
  const lps::Scan& scan = realScan();
  if (scan.size() == 0) return state.SkipWithError("shared data not found");
  const lps::PixelAssignment assignment = lps::unfoldScan(scan);
  for (auto _ : state) {
    auto image = lps::RangeImage::build(scan, assignment);
    benchmark::DoNotOptimize(image.channels().data());
  }
}
BENCHMARK(BM_BuildRangeImage)->Unit(benchmark::kMillisecond);

// Argument: threads (bands of rows).
void BM_KnnBackProjection(benchmark::State& state) {
  const lps::Scan& scan = realScan();
  if (scan.size() == 0) return state.SkipWithError("shared data not found");
  auto labels = lps::readLabelFile(
      lps::test::sharedData("semantickitti/sequences/00/labels/000000.label"), scan.size());
  const auto projected = lps::projectScan(scan, lps::ProjectionConfig());
  const auto pixel_labels = projected.image.pixelLabels(labels->values());
  const lps::KnnBackProjector projector(
      lps::KnnBackProjectionOptions().setThreads(static_cast<int>(state.range(0))));
  for (auto _ : state) {
    auto out = projector.project(projected.image, pixel_labels);
    benchmark::DoNotOptimize(out.labels.data());
  }
}
BENCHMARK(BM_KnnBackProjection)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
