// Overheads of sharded batch work next to ~1 s of network per scan: what rank 0 spends turning
// gathered tallies back into figures, and what a resumed job spends deciding a scan is done.
// Run: build/tests/bench/bench_batch --benchmark_min_time=0.5

#include <benchmark/benchmark.h>

#include <filesystem>
#include <vector>

#include "model/io/LabelFile.h"
#include "model/io/ResourcePaths.h"
#include "model/jobs/OutputCompleteness.h"
#include "model/jobs/PanopticTallyFile.h"
#include "model/jobs/ShardSpec.h"
#include "model/metrics/PanopticEvaluator.h"
#include "tests/support/RequireOk.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

// Tallies of `scans` scans split over `ranks` shards (random-ish labels, 2000 points a scan).
std::vector<std::string> shardTallies(const LabelSchema& schema, int scans, int ranks) {
  std::vector<std::string> texts;
  const uint32_t classes[] = {10, 30, 40, 48, 50, 70, 72, 80};
  for (int r = 0; r < ranks; ++r) {
    PanopticEvaluator e(schema);
    for (std::size_t i : shardPositions(static_cast<std::size_t>(scans), ShardSpec{r, ranks})) {
      PanopticLabels gt(2000), pred(2000);
      for (std::size_t p = 0; p < 2000; ++p) {
        const uint32_t c = classes[(p / 250) % 8];
        gt.set(p, c, c < 40 ? static_cast<uint32_t>(p / 250 + 1) : 0u);
        pred.set(p, (p + i) % 9 == 0 ? 40u : c, c < 40 ? static_cast<uint32_t>(p / 250 + 1) : 0u);
      }
      lps::test::requireOk(e.addScan(gt, pred, static_cast<int64_t>(i)));
    }
    texts.push_back(serialisePanopticTallies({schema.name(), 50, scans, e.counts()}));
  }
  return texts;
}

// Rank 0's work after the gather: parse every rank's tallies, merge, compute the figures.
void BM_MergeGatheredTallies(benchmark::State& state) {
  auto schema = LabelSchema::load(defaultSchemaPath());
  const int scans = static_cast<int>(state.range(0));
  const std::vector<std::string> texts = shardTallies(*schema, scans, 8);
  std::size_t bytes = 0;
  for (const std::string& t : texts) bytes += t.size();
  for (auto _ : state) {
    auto whole = parsePanopticTallies(texts[0], "rank 0");
    for (std::size_t r = 1; r < texts.size(); ++r) {
      auto part = parsePanopticTallies(texts[r], "rank");
      lps::test::requireOk(mergePanopticTallies(*whole, *part, "rank"));
    }
    benchmark::DoNotOptimize(panopticScores(whole->counts, *schema).pq);
  }
  state.counters["scans"] = scans;
  state.counters["tally_bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_MergeGatheredTallies)->Arg(1000)->Arg(4071)->Unit(benchmark::kMillisecond);

// A resumed job's check of one finished scan (two stat calls on a label file and a .bin).
void BM_OutputCompleteCheck(benchmark::State& state) {
  test::TempDir dir;
  const std::size_t points = 120000;
  const PanopticLabels labels(points, 40);
  lps::test::requireOk(writeLabelFile(dir.file("000000.label"), labels));
  std::vector<float> scan(4 * points, 1.0f);
  lps::test::requireOk(
      writeFileAtomically(dir.file("000000.bin"), scan.data(), scan.size() * sizeof(float)));
  for (auto _ : state) {
    auto n = scanPointCountFromSize(dir.file("000000.bin"));
    benchmark::DoNotOptimize(labelFileComplete(dir.file("000000.label"), *n));
  }
}
BENCHMARK(BM_OutputCompleteCheck)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace lps

BENCHMARK_MAIN();
