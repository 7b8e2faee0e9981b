#pragma once
// What `lps stats` prints: text tables and JSON of one dataset, or of two side by side.
// The JSON keys are documented in README ("lps stats").

#include <nlohmann/json.hpp>
#include <ostream>

#include "model/statistics/DatasetMeasurement.h"
#include "model/statistics/StatisticsComparison.h"

namespace lps::cli {

nlohmann::json statisticsJson(const DatasetMeasurement& measurement);
// {"dataset": ..., "other": ..., "differences": {key: {dataset, other, absolute, relative}}}
nlohmann::json comparisonJson(const DatasetMeasurement& dataset, const DatasetMeasurement& other,
                              const StatisticsComparison& comparison);

void printStatistics(std::ostream& out, const DatasetStatistics& statistics);
// Columns per figure: DATASET, OTHER, DATASET - OTHER, and for shares (DATASET - OTHER) / OTHER.
void printComparison(std::ostream& out, const DatasetStatistics& dataset,
                     const DatasetStatistics& other, const StatisticsComparison& comparison);

}  // namespace lps::cli
