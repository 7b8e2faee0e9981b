// Failure review and pseudo-label curation at HDL-64E size (about 120k points a scan): the
// curation preview that runs on every slider move, the per-point error map of one scan, and
// scoring a review of simulated scans (panoptic + border IoU, prediction and baseline).

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <random>

#include "model/curation/ScanCuration.h"
#include "model/io/LabelFile.h"
#include "model/io/ResourcePaths.h"
#include "model/review/ReviewSession.h"
#include "model/simulation/SequenceSimulator.h"
#include "tests/support/TestData.h"

namespace {

constexpr std::size_t kPoints = 120000;
constexpr int kInstances = 60;
constexpr int kReviewScans = 4;

struct CurationInputs {
  lps::PanopticLabels network;
  std::vector<float> confidence;
  std::vector<lps::PseudoCandidate> candidates;
};

// Half the points road, the rest split over cars of 1000 points, confidence uniform.
const CurationInputs& curationInputs() {
  static const CurationInputs in = [] {
    CurationInputs c;
    c.network = lps::PanopticLabels(kPoints, 40u);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    for (std::size_t i = 0; i < kPoints; ++i) c.confidence.push_back(u(rng));
    for (int k = 0; k < kInstances; ++k) {
      lps::PseudoCandidate cand;
      cand.instance_id = static_cast<uint32_t>(k + 1);
      cand.raw_class = 10;
      cand.class_name = "car";
      cand.score = u(rng);
      c.candidates.push_back(cand);
      for (std::size_t i = 0; i < 1000; ++i) c.network.set(kPoints / 2 + k * 1000 + i, 10u, k + 1);
    }
    return c;
  }();
  return in;
}

void BM_CurationPreview(benchmark::State& state) {
  const CurationInputs& in = curationInputs();
  const auto t = lps::CurationThresholds().pLimit(400).softmaxThreshold(0.5).minScore(0.3);
  for (auto _ : state) {
    const lps::CuratedScan out =
        lps::curateScan({&in.network, &in.confidence, &in.candidates, nullptr}, t);
    benchmark::DoNotOptimize(out.points_labelled);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(kPoints));
}
BENCHMARK(BM_CurationPreview)->Unit(benchmark::kMillisecond);

void BM_PointErrorMap(benchmark::State& state) {
  const lps::LabelSchema schema = *lps::LabelSchema::load(lps::defaultSchemaPath());
  const CurationInputs& in = curationInputs();
  lps::PanopticLabels pred = in.network, base = in.network;
  for (std::size_t i = 0; i < kPoints; i += 5) pred.set(i, 70u);
  for (std::size_t i = 0; i < kPoints; i += 3) base.set(i, 70u);
  for (auto _ : state) {
    auto map = lps::classifyPointErrors(in.network, pred, &base, schema);
    benchmark::DoNotOptimize(map->counts.wrong);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(kPoints));
}
BENCHMARK(BM_PointErrorMap)->Unit(benchmark::kMillisecond);

struct ReviewFolders {
  lps::test::TempDir dir;
  bool ok = false;
};

// A simulated sequence, its labels as the prediction with every 9th point made road, and as the
// baseline with every 4th point made vegetation.
const ReviewFolders& reviewFolders() {
  static const auto folders = [] {
    namespace fs = std::filesystem;
    auto f = std::make_unique<ReviewFolders>();
    const lps::SequenceSimulator sim(
        lps::SequenceSimulationOptions().setScans(kReviewScans).setSeed(2), 0);
    if (!lps::writeSimulatedSequence(sim, f->dir.file("data/sequences/08"), 1)) return f;
    for (const char* model : {"pred", "base"}) {
      const fs::path out = fs::path(f->dir.file(model)) / "sequences/08/predictions";
      fs::create_directories(out);
      for (const auto& e : fs::directory_iterator(f->dir.file("data/sequences/08/labels"))) {
        auto labels = lps::readLabelFile(e.path().string());
        if (!labels) return f;
        const std::size_t stride = std::string(model) == "pred" ? 9 : 4;
        for (std::size_t i = 0; i < labels->size(); i += stride) {
          labels->set(i, stride == 9 ? 40u : 70u);
        }
        if (!lps::writeLabelFile((out / e.path().filename()).string(), *labels)) return f;
      }
    }
    f->ok = true;
    return f;
  }();
  return *folders;
}

void BM_ReviewOpenPerScan(benchmark::State& state) {
  const ReviewFolders& f = reviewFolders();
  if (!f.ok) return state.SkipWithError("simulation failed");
  const lps::LabelSchema schema = *lps::LabelSchema::load(lps::defaultSchemaPath());
  const auto options = lps::ReviewOptions()
                           .datasetPath(f.dir.file("data"))
                           .predictionsPath(f.dir.file("pred"))
                           .baselinePath(f.dir.file("base"))
                           .borderIoU(state.range(0) != 0);
  for (auto _ : state) {
    auto session = lps::ReviewSession::open(options, schema);
    if (!session) return state.SkipWithError(session.message().c_str());
    benchmark::DoNotOptimize(session->prediction().scores.pq);
  }
  state.SetItemsProcessed(state.iterations() * kReviewScans);
}
BENCHMARK(BM_ReviewOpenPerScan)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
