// EfficientLPS latency per stage (projection, network, fusion, kNN back-projection, and inside
// the network: backbone, semantic head, instance head) for the lite and b5 presets at their
// input sizes, with 1 and 2 threads, on the real 124,668-point scan; peak RSS of the process.
// Random weights (lps model-init): the cost of a forward pass does not depend on the values,
// except for the number of detections, which is capped by max_detections.
// Run: build/tests/bench/bench_inference --benchmark_min_time=2

#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <torch/torch.h>

#include <chrono>
#include <filesystem>
#include <map>

#include "inference/Predictor.h"
#include "inference/WeightsFile.h"
#include "inference/weights/LoadedNetwork.h"
#include "model/io/PointCloudReaders.h"
#include "model/io/ResourcePaths.h"
#include "tests/support/RequireOk.h"
#include "tests/support/TestData.h"

namespace {

using lps::inference::EfficientLpsConfig;

const lps::Scan& realScan() {
  static const lps::Scan scan = [] {
    auto s =
        lps::readKittiBin(lps::test::sharedData("semantickitti/sequences/00/velodyne/000000.bin"));
    return s ? *s : lps::Scan{};
  }();
  return scan;
}

const lps::LabelSchema& schema() {
  static const lps::LabelSchema s = *lps::LabelSchema::load(lps::defaultSchemaPath());
  return s;
}

// One model file per preset, made once per process and removed when it exits.
struct TemporaryModels {
  std::map<std::string, std::string> files;
  ~TemporaryModels() {
    std::error_code ignored;
    for (const auto& entry : files) std::filesystem::remove(entry.second, ignored);
  }
};

const std::string& modelFile(const std::string& preset) {
  static TemporaryModels models;
  auto it = models.files.find(preset);
  if (it != models.files.end()) return it->second;
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("lps-bench-" + preset + "-" + std::to_string(::getpid()) + ".h5"))
                               .string();
  auto config = EfficientLpsConfig::fromPreset(preset);
  lps::test::requireOk(lps::inference::createRandomWeightsFile(*config, schema(), 0, path));
  return models.files[preset] = path;
}

double peakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

void predictEndToEnd(benchmark::State& state, const std::string& preset) {
  const lps::Scan& scan = realScan();
  if (scan.size() == 0) return state.SkipWithError("shared data not found");
  const int threads = static_cast<int>(state.range(0));
  auto predictor = lps::inference::Predictor::load(
      modelFile(preset), schema(), lps::inference::PredictorOptions().setThreads(threads));
  if (!predictor) return state.SkipWithError(predictor.message().c_str());
  lps::inference::StageTimings sum;
  int runs = 0;
  for (auto _ : state) {
    auto p = predictor->predict(scan);
    if (!p) return state.SkipWithError(p.message().c_str());
    sum.projection_ms += p->timings.projection_ms;
    sum.network_ms += p->timings.network_ms;
    sum.fusion_ms += p->timings.fusion_ms;
    sum.backprojection_ms += p->timings.backprojection_ms;
    ++runs;
  }
  state.counters["projection_ms"] = sum.projection_ms / runs;
  state.counters["network_ms"] = sum.network_ms / runs;
  state.counters["fusion_ms"] = sum.fusion_ms / runs;
  state.counters["backprojection_ms"] = sum.backprojection_ms / runs;
  state.counters["points"] = static_cast<double>(scan.size());
  state.counters["peak_rss_mb"] = peakRssMb();
}

void networkStages(benchmark::State& state, const std::string& preset) {
  const int threads = static_cast<int>(state.range(0));
  auto loaded = lps::inference::loadNetwork(modelFile(preset));
  if (!loaded) return state.SkipWithError(loaded.message().c_str());
  torch::set_num_threads(threads);
  c10::InferenceMode guard;
  const auto& c = loaded->config;
  torch::manual_seed(0);
  torch::Tensor range = torch::rand({1, 1, c.input_height, c.input_width}) * 60;
  torch::Tensor input = torch::randn({1, 5, c.input_height, c.input_width});
  lps::inference::ControlParameters controls;
  double backbone = 0, semantic = 0, instance = 0;
  int runs = 0;
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  for (auto _ : state) {
    const auto t0 = Clock::now();
    auto f = loaded->network->backbone(input, range);
    const auto t1 = Clock::now();
    auto logits = loaded->network->semanticLogits(f, c.input_height, c.input_width);
    const auto t2 = Clock::now();
    auto d =
        loaded->network->instance_head->detect(f.pyramid, c.input_height, c.input_width, controls);
    const auto t3 = Clock::now();
    benchmark::DoNotOptimize(logits.data_ptr());
    backbone += ms(t0, t1);
    semantic += ms(t1, t2);
    instance += ms(t2, t3);
    ++runs;
  }
  state.counters["backbone_ms"] = backbone / runs;
  state.counters["semantic_head_ms"] = semantic / runs;
  state.counters["instance_head_ms"] = instance / runs;
  state.counters["peak_rss_mb"] = peakRssMb();
}

void BM_LitePredict(benchmark::State& s) { predictEndToEnd(s, "lite"); }
void BM_LiteNetworkStages(benchmark::State& s) { networkStages(s, "lite"); }
void BM_B5Predict(benchmark::State& s) { predictEndToEnd(s, "b5"); }
void BM_B5NetworkStages(benchmark::State& s) { networkStages(s, "b5"); }

BENCHMARK(BM_LitePredict)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LiteNetworkStages)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
// b5 at 256 x 4096 takes tens of seconds per pass on a CPU: a single iteration each.
BENCHMARK(BM_B5Predict)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_B5NetworkStages)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
