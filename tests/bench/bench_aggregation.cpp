// Sequence aggregation at the size of issue #13: a 50-scan simulated window (about 5.8M points)
// built from disk (read + register), its label documents opened, its voxel display subset, and
// the memory per point of each. The sequence is simulated once per run.

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "model/aggregation/AggregateAnnotation.h"
#include "model/aggregation/SequenceAggregate.h"
#include "model/aggregation/VoxelDisplaySubset.h"
#include "model/io/ResourcePaths.h"
#include "model/simulation/SequenceSimulator.h"
#include "tests/support/TestData.h"

namespace {

constexpr int kScans = 50;

// The simulated sequence on disk, and its aggregate and label schema for the benchmarks that
// start from them.
struct SimulatedDataset {
  lps::test::TempDir dir;
  std::unique_ptr<lps::SemanticKittiDataset> dataset;
  std::unique_ptr<lps::SequenceAggregate> aggregate;
  std::unique_ptr<lps::LabelSchema> schema;
  bool ok() const { return dataset && aggregate && schema; }
};

const SimulatedDataset& simulated() {
  static const auto d = [] {
    auto out = std::make_unique<SimulatedDataset>();
    const lps::SequenceSimulator sim(lps::SequenceSimulationOptions().setScans(kScans).setSeed(1),
                                     0);
    if (!lps::writeSimulatedSequence(sim, out->dir.file("sequences/00"), 2)) return out;
    auto dataset = lps::SemanticKittiDataset::open(out->dir.path());
    if (!dataset) return out;
    out->dataset = std::make_unique<lps::SemanticKittiDataset>(std::move(*dataset));
    auto aggregate = lps::SequenceAggregate::build(*out->dataset, "00", 0, kScans - 1);
    auto schema = lps::LabelSchema::load(lps::defaultSchemaPath());
    if (!aggregate || !schema) return out;
    out->aggregate = std::make_unique<lps::SequenceAggregate>(std::move(*aggregate));
    out->schema = std::make_unique<lps::LabelSchema>(std::move(*schema));
    return out;
  }();
  return *d;
}

void BM_BuildAggregate50Scans(benchmark::State& state) {
  const auto& d = simulated();
  if (!d.ok()) return state.SkipWithError("simulation failed");
  std::size_t points = 0, bytes = 0;
  for (auto _ : state) {
    auto aggregate = lps::SequenceAggregate::build(*d.dataset, "00", 0, kScans - 1);
    if (!aggregate) return state.SkipWithError(aggregate.message().c_str());
    points = aggregate->size();
    bytes = aggregate->memoryBytes();
    benchmark::DoNotOptimize(aggregate->positions().data());
  }
  state.counters["points"] = static_cast<double>(points);
  state.counters["bytes_per_point"] = static_cast<double>(bytes) / static_cast<double>(points);
}
BENCHMARK(BM_BuildAggregate50Scans)->Unit(benchmark::kMillisecond)->Iterations(3);

// The label documents of the 50 scans (labels + provenance per point), read from disk.
void BM_OpenAnnotation50Scans(benchmark::State& state) {
  const auto& d = simulated();
  if (!d.ok()) return state.SkipWithError("simulation failed");
  const lps::SequenceAggregate* aggregate = d.aggregate.get();
  std::size_t bytes = 0;
  for (auto _ : state) {
    auto annotation = lps::AggregateAnnotation::open(*aggregate, *d.schema);
    if (!annotation) return state.SkipWithError(annotation.message().c_str());
    bytes = 0;
    for (std::size_t s = 0; s < annotation->scanCount(); ++s) {
      const auto& doc = annotation->document(s);
      bytes += doc.labels().values().capacity() * sizeof(uint32_t) +
               doc.provenance().capacity() * sizeof(lps::Provenance);
    }
  }
  state.counters["points"] = static_cast<double>(aggregate->size());
  state.counters["label_bytes_per_point"] =
      static_cast<double>(bytes) / static_cast<double>(aggregate->size());
}
BENCHMARK(BM_OpenAnnotation50Scans)->Unit(benchmark::kMillisecond)->Iterations(3);

// One aggregate edit and its undo: the points of a 20 m x 20 m square around the window's
// origin (about a quarter of the aggregate, in every scan) become terrain, then back.
void BM_AssignAndUndo50Scans(benchmark::State& state) {
  const auto& d = simulated();
  if (!d.ok()) return state.SkipWithError("simulation failed");
  const lps::SequenceAggregate* aggregate = d.aggregate.get();
  auto annotation = lps::AggregateAnnotation::open(*aggregate, *d.schema);
  if (!annotation) return state.SkipWithError(annotation.message().c_str());
  std::vector<uint32_t> selection;
  for (uint32_t i = 0; i < aggregate->size(); ++i) {
    const auto& p = aggregate->positions()[i];
    if (std::abs(p.x()) < 10.f && std::abs(p.y()) < 10.f) selection.push_back(i);
  }
  for (auto _ : state) {
    if (!annotation->assignClass(selection, 72) || !annotation->undo()) {
      return state.SkipWithError("edit failed");
    }
  }
  state.counters["selected"] = static_cast<double>(selection.size());
}
BENCHMARK(BM_AssignAndUndo50Scans)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_DisplaySubset50Scans(benchmark::State& state) {
  const auto& d = simulated();
  if (!d.ok()) return state.SkipWithError("simulation failed");
  const lps::SequenceAggregate* aggregate = d.aggregate.get();
  const float voxel = static_cast<float>(state.range(0)) / 100.f;
  std::size_t shown = 0, bytes = 0;
  for (auto _ : state) {
    const auto subset = lps::VoxelDisplaySubset::build(aggregate->positions(),
                                                       lps::VoxelDisplayOptions().voxelSize(voxel));
    shown = subset.voxelCount();
    bytes = subset.memoryBytes();
  }
  state.counters["points"] = static_cast<double>(aggregate->size());
  state.counters["shown"] = static_cast<double>(shown);
  state.counters["subset_bytes_per_point"] =
      static_cast<double>(bytes) / static_cast<double>(aggregate->size());
}
BENCHMARK(BM_DisplaySubset50Scans)
    ->Arg(10)
    ->Arg(15)
    ->Arg(25)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
