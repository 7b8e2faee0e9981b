// What the pseudo-label search costs per grid point on a real scan with a random lite model:
// the full Predictor per setting against the cached generator, where a setting re-runs only
// fusion + kNN back-projection (same instance-head parameters) or detection as well.

#include <benchmark/benchmark.h>

#include "inference/Predictor.h"
#include "inference/WeightsFile.h"
#include "inference/pseudo/PseudoLabelGenerator.h"
#include "model/io/PointCloudReaders.h"
#include "model/io/ResourcePaths.h"
#include "tests/support/TestData.h"

namespace lps::inference {
namespace {

struct Fixture {
  test::TempDir dir;
  LabelSchema schema = *LabelSchema::load(defaultSchemaPath());
  std::string model = dir.file("lite.h5");
  Scan scan;
  bool ok = false;
  Fixture() {
    auto s = readKittiBin(test::sharedData("semantickitti/sequences/00/velodyne/000000.bin"));
    ok = s && createRandomWeightsFile(EfficientLpsConfig::lite(), schema, 4, model);
    if (s) scan = *s;
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

ControlParameters setting(int i) {
  return ControlParameters()
      .setConfidenceThreshold(0.0)
      .setOverlapThreshold(1.0)
      .setSoftmaxThreshold(0.02 * (i % 3));
}

void BM_PredictorPerSetting(benchmark::State& state) {
  Fixture& f = fixture();
  if (!f.ok) return state.SkipWithError("shared data or model missing");
  auto predictor = Predictor::load(f.model, f.schema);
  int i = 0;
  for (auto _ : state) {
    PredictorOptions o = predictor->options();
    predictor->setOptions(o.setControls(setting(i++)));
    benchmark::DoNotOptimize(predictor->predict(f.scan));
  }
}
BENCHMARK(BM_PredictorPerSetting)->Unit(benchmark::kMillisecond);

void BM_CachedFusionSetting(benchmark::State& state) {
  Fixture& f = fixture();
  if (!f.ok) return state.SkipWithError("shared data or model missing");
  auto generator = PseudoLabelGenerator::load(f.model, f.schema);
  auto cached = generator->prepare(f.scan);
  int i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(cached->predict(setting(i++)));
}
BENCHMARK(BM_CachedFusionSetting)->Unit(benchmark::kMillisecond);

void BM_CachedDetectionSetting(benchmark::State& state) {
  Fixture& f = fixture();
  if (!f.ok) return state.SkipWithError("shared data or model missing");
  auto generator = PseudoLabelGenerator::load(f.model, f.schema);
  auto cached = generator->prepare(f.scan);
  int i = 0;
  for (auto _ : state) {
    // A new RPN proposal count each time: detection re-runs.
    benchmark::DoNotOptimize(cached->predict(setting(0).setRpnProposals(500 + i++)));
  }
}
BENCHMARK(BM_CachedDetectionSetting)->Unit(benchmark::kMillisecond);

void BM_PrepareScan(benchmark::State& state) {
  Fixture& f = fixture();
  if (!f.ok) return state.SkipWithError("shared data or model missing");
  auto generator = PseudoLabelGenerator::load(f.model, f.schema);
  for (auto _ : state) benchmark::DoNotOptimize(generator->prepare(f.scan));
}
BENCHMARK(BM_PrepareScan)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lps::inference

BENCHMARK_MAIN();
