#include "widgets/studio/LegendContent.h"

#include <algorithm>
#include <map>

#include "model/colouring/PointColouring.h"
#include "model/viewing/ClassVisibility.h"

namespace lps {

namespace {

QColor toQColor(const Rgb& c) { return QColor(c.r, c.g, c.b); }

std::vector<QColor> rampStops() {
  std::vector<QColor> stops;
  for (int i = 0; i <= 8; ++i) stops.push_back(toQColor(rampColour(i / 8.f)));
  return stops;
}

template <class Map>
std::vector<std::pair<typename Map::key_type, std::size_t>> byCountDescending(const Map& counts) {
  std::vector<std::pair<typename Map::key_type, std::size_t>> sorted(counts.begin(), counts.end());
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  return sorted;
}

}  // namespace

void fillLegend(ColourLegend& legend, ColourMode mode, const ViewedScan& scan,
                const LabelSchema& schema, const ColouringOptions& options) {
  std::vector<ColourLegend::Entry> entries;
  const PanopticLabels* labels = scan.displayedLabels();
  switch (mode) {
    case ColourMode::kSemantic:
      if (labels) {
        for (const auto& [raw, count] : byCountDescending(countPointsPerClass(*labels))) {
          entries.push_back(
              {toQColor(schema.rawColour(raw)), QString::fromStdString(schema.rawName(raw))});
        }
      }
      legend.showEntries(std::move(entries));
      return;
    case ColourMode::kInstance:
      if (labels) {
        std::map<uint32_t, std::size_t> instances;
        for (std::size_t i = 0; i < labels->size(); ++i) {
          if (labels->instance(i) > 0) ++instances[labels->raw(i)];
        }
        for (const auto& [value, count] : byCountDescending(instances)) {
          const uint32_t semantic = PanopticLabels::semanticOf(value);
          const uint32_t instance = PanopticLabels::instanceOf(value);
          entries.push_back({toQColor(instanceColour(semantic, instance)),
                             QString("%1 %2").arg(schema.rawName(semantic).c_str()).arg(instance)});
        }
      }
      legend.showEntries(std::move(entries));
      return;
    case ColourMode::kRange:
      legend.showRamp(rampStops(), "0 m", QString("%1 m").arg(double(options.max_range_m)));
      return;
    case ColourMode::kIntensity:
      legend.showRamp(rampStops(), "0", "1");
      return;
    case ColourMode::kConfidence:
      legend.showRamp(rampStops(), "0", "1");
      return;
    case ColourMode::kError:
      legend.showEntries({{toQColor(options.correct_colour), QObject::tr("correct")},
                          {toQColor(options.wrong_colour), QObject::tr("wrong class")}});
      return;
    case ColourMode::kReview:
      if (scan.hasReviewErrors()) {
        const PointErrorCounts& n = scan.review_errors->counts;
        const ErrorMapColours colours;
        auto entry = [](const Rgb& c, const QString& text, int64_t count) {
          return ColourLegend::Entry{toQColor(c), QObject::tr("%1 %L2").arg(text).arg(count)};
        };
        entries.push_back(entry(colours.wrong, QObject::tr("wrong"), n.wrong));
        if (scan.review_errors->with_baseline) {
          entries.push_back(entry(colours.fixed, QObject::tr("fixed over the baseline"), n.fixed));
        }
        entries.push_back(entry(colours.correct, QObject::tr("correct"), n.correct));
        entries.push_back(entry(colours.ignored, QObject::tr("not evaluated"), n.ignored));
      }
      legend.showEntries(std::move(entries));
      return;
  }
}

}  // namespace lps
