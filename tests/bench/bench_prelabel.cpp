// Pre-labelling at HDL-64E size (120k points): accepting a prediction for the unlabelled half of
// a scan (target labels with instance renaming, then the document's one-step adoption, undone
// each round), and ranking 1,000 predicted scans for "next uncertain scan" (cached figures,
// and after a threshold change).

#include <benchmark/benchmark.h>

#include <memory>
#include <random>

#include "model/annotation/AnnotationDocument.h"
#include "model/io/ResourcePaths.h"
#include "model/prelabel/PredictionAcceptance.h"
#include "model/prelabel/PredictionLayer.h"

namespace {

constexpr std::size_t kPoints = 120000;

lps::PanopticLabels carsAndRoad(uint32_t seed, bool half_unlabelled) {
  std::mt19937 rng(seed);
  std::vector<uint32_t> values(kPoints);
  for (std::size_t i = 0; i < kPoints; ++i) {
    const bool car = (i / 1000) % 4 == 0;
    values[i] = car ? lps::PanopticLabels::compose(10, 1 + static_cast<uint32_t>(i / 4000))
                    : lps::PanopticLabels::compose(rng() % 2 ? 40 : 48, 0);
    if (half_unlabelled && i % 2) values[i] = 0;
  }
  return lps::PanopticLabels(std::move(values));
}

void BM_AcceptUnlabelled(benchmark::State& state) {
  auto schema = lps::LabelSchema::load(lps::defaultSchemaPath());
  auto scan = std::make_shared<lps::Scan>();
  for (std::size_t i = 0; i < kPoints; ++i) {
    scan->points.push_back(lps::LidarPoint{float(i % 500), float(i / 500), 0.f, 0.5f});
  }
  const lps::PanopticLabels prediction = carsAndRoad(2, false);
  auto doc = lps::AnnotationDocument::create(scan, carsAndRoad(1, true), *schema, "");
  for (auto _ : state) {
    const std::vector<uint32_t> points = lps::unlabelledPoints(doc->labels());
    const std::vector<uint32_t> labels = lps::acceptedLabels(doc->labels(), prediction, points);
    if (!doc->adoptLabels(points, labels, lps::Provenance::kPredicted, "accept")) {
      state.SkipWithError("adoptLabels failed");
      break;
    }
    state.PauseTiming();
    doc->undo();
    state.ResumeTiming();
  }
}
BENCHMARK(BM_AcceptUnlabelled)->Unit(benchmark::kMillisecond);

void BM_RankUncertainScans(benchmark::State& state) {
  lps::PredictionLayer layer;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  for (std::size_t s = 0; s < 1000; ++s) {
    auto p = std::make_shared<lps::ScanPrediction>();
    p->confidence.resize(kPoints);
    for (float& c : p->confidence) c = u(rng);
    p->labels = lps::PanopticLabels(std::vector<uint32_t>(kPoints, 40u));
    layer.set(s, std::move(p));
  }
  // range(0) = 1: the threshold changes every time, so every scan's figures are recomputed.
  const bool new_threshold = state.range(0) != 0;
  float threshold = 0.5f;
  layer.nextUncertain(std::size_t{7}, threshold);  // fills the cache
  for (auto _ : state) {
    if (new_threshold) threshold = threshold == 0.5f ? 0.4f : 0.5f;
    benchmark::DoNotOptimize(layer.nextUncertain(std::size_t{7}, threshold));
  }
}
BENCHMARK(BM_RankUncertainScans)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
BENCHMARK_MAIN();
