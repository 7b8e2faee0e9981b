// What rank 0 of a sharded `lps pseudo search` spends after the gather: parsing every rank's
// per-setting tallies, merging them and scoring every setting, next to ~1 s of network per scan
// and setting group. Run: build/tests/bench/bench_pseudo_batch --benchmark_min_time=0.5

#include <benchmark/benchmark.h>

#include <vector>

#include "inference/pseudo/PseudoSearchTallies.h"
#include "model/io/ResourcePaths.h"
#include "model/metrics/PanopticEvaluator.h"
#include "tests/support/RequireOk.h"

namespace lps::inference {
namespace {

// Each rank's tallies of `scans` scans (2000 labelled points each) for `settings` settings.
std::vector<std::string> rankTallies(const LabelSchema& schema, int scans, int ranks,
                                     int settings) {
  const PanopticEvaluator evaluator(schema);
  const uint32_t classes[] = {10, 30, 40, 48, 50, 70, 72, 80};
  std::vector<ControlParameters> grid(static_cast<std::size_t>(settings));
  for (int s = 0; s < settings; ++s) grid[s].setConfidenceThreshold(0.001 * s);
  std::vector<std::string> texts;
  for (int r = 0; r < ranks; ++r) {
    PseudoSearchTallies t;
    t.schema_name = schema.name();
    t.min_points = evaluator.options().min_points;
    t.search_scans = scans;
    t.grid_key = controlGridKey(grid);
    t.counts.assign(grid.size(), PanopticCounts(schema.numLearningClasses()));
    t.seconds.assign(grid.size(), 1.0);
    for (std::size_t i : shardPositions(static_cast<std::size_t>(scans), ShardSpec{r, ranks})) {
      PanopticLabels gt(2000), pred(2000);
      for (std::size_t p = 0; p < 2000; ++p) {
        const uint32_t c = classes[(p / 250) % 8];
        const uint32_t instance = c < 40 ? static_cast<uint32_t>(p / 250 + 1) : 0u;
        gt.set(p, c, instance);
        pred.set(p, (p + i) % 9 == 0 ? 40u : c, instance);
      }
      auto scan = evaluator.countScan(gt, pred);
      const PanopticCounts placed = scan->atScanPosition(static_cast<int64_t>(i));
      for (PanopticCounts& counts : t.counts) lps::test::requireOk(counts.merge(placed));
    }
    texts.push_back(serialiseSearchTallies(t));
  }
  return texts;
}

void BM_GatherSearchTallies(benchmark::State& state) {
  const LabelSchema schema = *LabelSchema::load(defaultSchemaPath());
  const int scans = static_cast<int>(state.range(0));
  const int ranks = static_cast<int>(state.range(1));
  const int settings = static_cast<int>(state.range(2));
  const std::vector<std::string> texts = rankTallies(schema, scans, ranks, settings);
  std::size_t bytes = 0;
  for (const std::string& t : texts) bytes += t.size();
  ControlParameters controls;
  for (auto _ : state) {
    auto whole = parseSearchTallies(texts[0], "rank 0");
    for (int r = 1; r < ranks; ++r) {
      auto part = parseSearchTallies(texts[r], "rank");
      lps::test::requireOk(mergeSearchTallies(*whole, *part, "rank"));
    }
    std::vector<GridPointScore> scores;
    for (const PanopticCounts& counts : whole->counts) {
      scores.push_back(scoreGridPoint(controls, counts, schema, 0.5));
    }
    benchmark::DoNotOptimize(bestGridPoint(scores));
  }
  state.counters["MB_gathered"] = static_cast<double>(bytes) / 1e6;
}
// The default grid (288 settings) over 100 validation scans, 2 and 8 ranks.
BENCHMARK(BM_GatherSearchTallies)
    ->Args({100, 2, 288})
    ->Args({100, 8, 288})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lps::inference

BENCHMARK_MAIN();
