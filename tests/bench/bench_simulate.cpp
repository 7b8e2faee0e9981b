// Simulator speed on one core: whole scans (ray casting + noise + labels), scene generation and
// the ray caster's grid build. Run: build/tests/bench/bench_simulate --benchmark_min_time=2

#include <benchmark/benchmark.h>

#include "model/simulation/SequenceSimulator.h"

namespace {

const lps::SequenceSimulator& simulator() {
  static const lps::SequenceSimulator sim(lps::SequenceSimulationOptions().setScans(20).setSeed(1),
                                          0);
  return sim;
}

void BM_SimulateScan(benchmark::State& state) {
  const lps::SequenceSimulator& sim = simulator();
  int index = 0;
  double points = 0;
  for (auto _ : state) {
    const lps::SimulatedScan scan = sim.simulateScan(index);
    benchmark::DoNotOptimize(scan.scan.points.data());
    points += static_cast<double>(scan.scan.size());
    index = (index + 1) % sim.scanCount();
  }
  state.counters["scans_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["points_per_scan"] = points / static_cast<double>(state.iterations());
}
BENCHMARK(BM_SimulateScan)->Unit(benchmark::kMillisecond);

void BM_GenerateStreetScene(benchmark::State& state) {
  uint64_t seed = 1;
  for (auto _ : state) {
    const lps::SimulatedScene scene =
        lps::generateStreetScene(seed++, lps::StreetSceneOptions().routeLength(16.0));
    benchmark::DoNotOptimize(scene.static_parts.data());
  }
}
BENCHMARK(BM_GenerateStreetScene)->Unit(benchmark::kMillisecond);

void BM_BuildRayCaster(benchmark::State& state) {
  const lps::SimulatedScene& scene = simulator().scene();
  const std::vector<lps::ScenePrimitive> primitives = scene.primitivesAt(0.0);
  for (auto _ : state) {
    const lps::RayCaster caster(primitives, &scene.ground);
    benchmark::DoNotOptimize(&caster);
  }
  state.counters["primitives"] = static_cast<double>(primitives.size());
}
BENCHMARK(BM_BuildRayCaster)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
