// A brush-stroke update on the real 124,668-point scan, the budget of one 60 Hz frame (16 ms):
// select the points under a brush in the range image (hidden ones included), assign a class
// through the document (undo step merged into the stroke, autosave journal on), recompute the
// per-point colours and the range-image colours. Also the parts on their own, and the
// incremental colour update a view driven by the change notification would do.

#include <benchmark/benchmark.h>

#include <memory>

#include "model/annotation/AnnotationDocument.h"
#include "model/annotation/RangeImageSelection.h"
#include "model/colouring/PointColouring.h"
#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/io/ResourcePaths.h"
#include "model/projection/ScanProjector.h"
#include "tests/support/RequireOk.h"
#include "tests/support/TestData.h"

namespace {

struct RealScene {
  std::shared_ptr<const lps::Scan> scan;
  lps::PanopticLabels labels;
  lps::ProjectedScan projected;
  lps::LabelSchema schema;
  bool ok = false;
};

const RealScene& scene() {
  static const RealScene s = [] {
    RealScene r;
    auto scan =
        lps::readKittiBin(lps::test::sharedData("semantickitti/sequences/00/velodyne/000000.bin"));
    auto labels =
        lps::readLabelFile(lps::test::sharedData("semantickitti/sequences/00/labels/000000.label"));
    auto schema = lps::LabelSchema::load(lps::defaultSchemaPath());
    if (!scan || !labels || !schema) return r;
    r.scan = std::make_shared<const lps::Scan>(std::move(*scan));
    r.labels = std::move(*labels);
    r.projected = lps::projectScan(*r.scan, lps::ProjectionConfig());
    r.schema = std::move(*schema);
    r.ok = r.labels.size() == r.scan->size();
    return r;
  }();
  return s;
}

// Radius 26 px (hidden points within 1 m included) gives about 2000 points per sample on row 40.
lps::BrushOptions brush() {
  return lps::BrushOptions().radiusPixels(26.f).hiddenPoints(
      lps::HiddenPointOptions().includeHidden(true).hiddenRangeTolerance(1.0f));
}

// Brush centres along row 40, 3 pixels apart, as a mouse drag sampled at 60 Hz would give.
struct Drag {
  int sample = 0;
  int column(int width) const { return (sample * 3) % width; }
};

lps::AnnotationDocument makeDocument(const RealScene& s, const lps::test::TempDir& dir) {
  auto doc = lps::AnnotationDocument::create(s.scan, s.labels, s.schema, dir.file("000000.label"),
                                             {}, lps::Provenance::kPredicted);
  doc->enableAutosave();
  return std::move(*doc);
}

void BM_BrushStrokeUpdate(benchmark::State& state) {
  const RealScene& s = scene();
  if (!s.ok) return state.SkipWithError("shared data not found");
  const lps::RangeImage& image = s.projected.image;
  lps::test::TempDir dir;
  lps::AnnotationDocument doc = makeDocument(s, dir);
  Drag drag;
  double selected = 0;
  doc.beginStroke();
  for (auto _ : state) {
    auto points = lps::brushPoints(image, 40, drag.column(image.width()), brush());
    // Alternate classes so that every sample really changes its points.
    lps::test::requireOk(doc.assignClass(*points, drag.sample % 2 ? 48 : 72));
    const auto colours = lps::semanticColours(doc.labels(), doc.schema());
    const auto pixels = lps::rangeImageColours(image, colours);
    benchmark::DoNotOptimize(pixels.data());
    selected += static_cast<double>(points->size());
    if (++drag.sample % 30 == 0) {  // one stroke = half a second of dragging
      doc.endStroke();
      doc.beginStroke();
    }
  }
  doc.endStroke();
  state.counters["points_per_sample"] = selected / static_cast<double>(state.iterations());
  state.counters["scan_points"] = static_cast<double>(s.scan->size());
  state.counters["journal_ok"] = doc.autosaveStatus() ? 1 : 0;
}
BENCHMARK(BM_BrushStrokeUpdate)->Unit(benchmark::kMillisecond);

// The same, with colours updated only for the points the change notification names.
void BM_BrushStrokeUpdateIncrementalColours(benchmark::State& state) {
  const RealScene& s = scene();
  if (!s.ok) return state.SkipWithError("shared data not found");
  const lps::RangeImage& image = s.projected.image;
  lps::test::TempDir dir;
  lps::AnnotationDocument doc = makeDocument(s, dir);
  std::vector<lps::Rgb> colours = lps::semanticColours(doc.labels(), doc.schema());
  std::vector<lps::Rgb> pixels = lps::rangeImageColours(image, colours);
  doc.addObserver([&](const lps::DocumentChange& change) {
    for (uint32_t p : change.points) {
      colours[p] = doc.schema().rawColour(doc.labels().semantic(p));
      const int32_t pixel = image.pixelOfPoint(p);
      if (pixel >= 0 && image.closestPoint(pixel) == static_cast<int32_t>(p))
        pixels[pixel] = colours[p];
    }
  });
  Drag drag;
  doc.beginStroke();
  for (auto _ : state) {
    auto points = lps::brushPoints(image, 40, drag.column(image.width()), brush());
    lps::test::requireOk(doc.assignClass(*points, drag.sample % 2 ? 48 : 72));
    benchmark::DoNotOptimize(pixels.data());
    if (++drag.sample % 30 == 0) {
      doc.endStroke();
      doc.beginStroke();
    }
  }
  doc.endStroke();
}
BENCHMARK(BM_BrushStrokeUpdateIncrementalColours)->Unit(benchmark::kMillisecond);

void BM_BrushSelectionOnly(benchmark::State& state) {
  const RealScene& s = scene();
  if (!s.ok) return state.SkipWithError("shared data not found");
  const lps::RangeImage& image = s.projected.image;
  Drag drag;
  for (auto _ : state) {
    auto points = lps::brushPoints(image, 40, drag.column(image.width()), brush());
    benchmark::DoNotOptimize(points->data());
    ++drag.sample;
  }
}
BENCHMARK(BM_BrushSelectionOnly)->Unit(benchmark::kMicrosecond);

void BM_FullColourRecompute(benchmark::State& state) {
  const RealScene& s = scene();
  if (!s.ok) return state.SkipWithError("shared data not found");
  for (auto _ : state) {
    const auto colours = lps::semanticColours(s.labels, s.schema);
    const auto pixels = lps::rangeImageColours(s.projected.image, colours);
    benchmark::DoNotOptimize(pixels.data());
  }
}
BENCHMARK(BM_FullColourRecompute)->Unit(benchmark::kMillisecond);

void BM_RegionFillFromRoadPixel(benchmark::State& state) {
  const RealScene& s = scene();
  if (!s.ok) return state.SkipWithError("shared data not found");
  double points = 0;
  for (auto _ : state) {
    auto region = lps::regionFillPoints(s.projected.image, 50, 512, lps::RegionFillOptions());
    points += static_cast<double>(region->size());
    benchmark::DoNotOptimize(region->data());
  }
  state.counters["points"] = points / static_cast<double>(state.iterations());
}
BENCHMARK(BM_RegionFillFromRoadPixel)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
