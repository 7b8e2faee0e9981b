// nuScenes label work on the real 34,400-point keyframe: panoptic ground truth from boxes,
// panoptic .npz write and read, challenge renumbering.

#include <benchmark/benchmark.h>

#include <random>

#include "model/io/PointCloudReaders.h"
#include "model/nuscenes/ChallengeNumbering.h"
#include "model/nuscenes/NuScenesSchema.h"
#include "model/nuscenes/PanopticFromBoxes.h"
#include "model/nuscenes/PanopticNpz.h"
#include "tests/support/TestData.h"

namespace {

const lps::Scan& keyframe() {
  static const lps::Scan scan = [] {
    auto s = lps::readNuScenesBin(lps::test::sharedData(
        "nuscenes/samples/LIDAR_TOP/"
        "n008-2018-08-30-10-33-52-0400__LIDAR_TOP__1535639716699138.pcd.bin"));
    return s ? *s : lps::Scan{};
  }();
  return scan;
}

const lps::LabelSchema& schema() {
  static const lps::LabelSchema s = *lps::LabelSchema::load(lps::nuScenesSchemaPath());
  return s;
}

// 60 car boxes (a busy keyframe has a few dozen annotations) centred on random points, and
// lidarseg that calls every point inside a box a car and the rest road.
struct Labelled {
  std::vector<lps::ObjectBox> boxes;
  lps::PanopticLabels lidarseg;
};

const Labelled& labelled() {
  static const Labelled l = [] {
    Labelled out;
    const lps::Scan& scan = keyframe();
    std::mt19937 rng(3);
    std::uniform_int_distribution<std::size_t> pick(0, scan.size() - 1);
    std::uniform_real_distribution<double> yaw(-3.14, 3.14);
    for (int b = 0; b < 60; ++b) {
      const lps::LidarPoint& p = scan.points[pick(rng)];
      lps::ObjectBox box;
      box.general_class = 17;
      box.center[0] = p.x, box.center[1] = p.y, box.center[2] = p.z;
      box.width = 1.9, box.length = 4.5, box.height = 1.7, box.yaw = yaw(rng);
      out.boxes.push_back(box);
    }
    out.lidarseg = lps::PanopticLabels(scan.size(), 24);
    for (std::size_t i = 0; i < scan.size(); ++i) {
      for (const auto& box : out.boxes) {
        if (box.contains(scan.points[i])) out.lidarseg.set(i, 17, 0);
      }
    }
    return out;
  }();
  return l;
}

void BM_PanopticFromBoxes(benchmark::State& state) {
  if (keyframe().size() == 0) return state.SkipWithError("shared data not found");
  const Labelled& l = labelled();
  for (auto _ : state) {
    auto r = lps::panopticFromBoxes(keyframe(), l.lidarseg, l.boxes, schema());
    benchmark::DoNotOptimize(r->labels.values().data());
  }
  state.counters["points"] = static_cast<double>(keyframe().size());
  state.counters["boxes"] = static_cast<double>(l.boxes.size());
}
BENCHMARK(BM_PanopticFromBoxes)->Unit(benchmark::kMillisecond);

lps::PanopticLabels keyframePanoptic() {
  const Labelled& l = labelled();
  return lps::panopticFromBoxes(keyframe(), l.lidarseg, l.boxes, schema())->labels;
}

void BM_WritePanopticNpz(benchmark::State& state) {
  if (keyframe().size() == 0) return state.SkipWithError("shared data not found");
  const lps::PanopticLabels labels = keyframePanoptic();
  lps::test::TempDir dir;
  const std::string path = dir.file("k_panoptic.npz");
  for (auto _ : state) {
    const lps::Status s = lps::writePanopticNpz(path, labels);
    if (!s) return state.SkipWithError(s.message().c_str());
  }
}
BENCHMARK(BM_WritePanopticNpz)->Unit(benchmark::kMillisecond);

void BM_ReadPanopticNpz(benchmark::State& state) {
  if (keyframe().size() == 0) return state.SkipWithError("shared data not found");
  lps::test::TempDir dir;
  const std::string path = dir.file("k_panoptic.npz");
  if (!lps::writePanopticNpz(path, keyframePanoptic())) return state.SkipWithError("write");
  for (auto _ : state) {
    auto r = lps::readPanopticNpz(path, keyframe().size());
    benchmark::DoNotOptimize(r->values().data());
  }
}
BENCHMARK(BM_ReadPanopticNpz)->Unit(benchmark::kMillisecond);

void BM_ChallengeNumbering(benchmark::State& state) {
  if (keyframe().size() == 0) return state.SkipWithError("shared data not found");
  const lps::PanopticLabels labels = keyframePanoptic();
  lps::ChallengeNumbering numbering(schema());
  for (auto _ : state) {
    numbering.startScene();
    auto r = numbering.convertScan(labels);
    benchmark::DoNotOptimize(r->values().data());
  }
}
BENCHMARK(BM_ChallengeNumbering)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
