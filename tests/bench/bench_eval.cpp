// Panoptic evaluation of one real 124,668-point SemanticKITTI scan (target: under 10 ms on one
// core), and border IoU on its range image.

#include <benchmark/benchmark.h>

#include <random>

#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/io/ResourcePaths.h"
#include "model/metrics/BorderIoU.h"
#include "model/metrics/PanopticEvaluator.h"
#include "model/projection/ScanProjector.h"
#include "tests/support/TestData.h"

namespace {

struct EvalInputs {
  lps::Scan scan;
  lps::PanopticLabels gt, pred;
  lps::LabelSchema schema;
  bool ok = false;
};

// GT of 000000 and a prediction that differs on about 5% of the points (other class or
// instance), so that matching, FPs and FNs all have work to do.
const EvalInputs& inputs() {
  static const EvalInputs in = [] {
    EvalInputs e;
    auto scan =
        lps::readKittiBin(lps::test::sharedData("semantickitti/sequences/00/velodyne/000000.bin"));
    auto gt =
        lps::readLabelFile(lps::test::sharedData("semantickitti/sequences/00/labels/000000.label"));
    auto schema = lps::LabelSchema::load(lps::defaultSchemaPath());
    if (!scan || !gt || !schema) return e;
    e.scan = *scan;
    e.gt = *gt;
    e.schema = *schema;
    e.pred = e.gt;
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> pick(0, 99), cls(1, 19), inst(0, 20);
    for (std::size_t i = 0; i < e.pred.size(); ++i) {
      const int r = pick(rng);
      if (r < 3)
        e.pred.set(i, e.schema.toRaw(cls(rng)), inst(rng));
      else if (r < 5)
        e.pred.set(i, e.gt.semantic(i), inst(rng));
    }
    e.ok = e.scan.size() == e.gt.size();
    return e;
  }();
  return in;
}

void BM_PanopticEvaluateScan(benchmark::State& state) {
  const EvalInputs& in = inputs();
  if (!in.ok) return state.SkipWithError("shared data not found");
  lps::PanopticEvaluator evaluator(in.schema);
  for (auto _ : state) {
    const lps::Status s = evaluator.addScan(in.gt, in.pred);
    benchmark::DoNotOptimize(s.isOk());
  }
  state.counters["points"] = static_cast<double>(in.gt.size());
  state.counters["pq"] = evaluator.results().pq;
}
BENCHMARK(BM_PanopticEvaluateScan)->Unit(benchmark::kMillisecond);

void BM_PanopticEvaluatePerfectScan(benchmark::State& state) {
  const EvalInputs& in = inputs();
  if (!in.ok) return state.SkipWithError("shared data not found");
  lps::PanopticEvaluator evaluator(in.schema);
  for (auto _ : state) {
    const lps::Status s = evaluator.addScan(in.gt, in.gt);
    benchmark::DoNotOptimize(s.isOk());
  }
}
BENCHMARK(BM_PanopticEvaluatePerfectScan)->Unit(benchmark::kMillisecond);

void BM_BorderIoUScan(benchmark::State& state) {
  const EvalInputs& in = inputs();
  if (!in.ok) return state.SkipWithError("shared data not found");
  const auto projected = lps::projectScan(in.scan, lps::ProjectionConfig());
  lps::BorderIoUEvaluator evaluator(in.schema);
  for (auto _ : state) {
    const lps::Status s = evaluator.addScan(projected.image, in.gt, in.pred);
    benchmark::DoNotOptimize(s.isOk());
  }
  state.counters["mean_border_iou"] = evaluator.results().mean_iou;
}
BENCHMARK(BM_BorderIoUScan)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
