#pragma once
// The failure review's confusion matrix as the review shows it: one row per evaluated
// ground-truth class, one column per evaluated predicted class plus a last column for points
// predicted as an ignored class (unlabelled, outlier), so that a row holds every evaluated point
// of its GT class and its shares sum to 1. Points whose GT class is ignored are left out, as the
// evaluation drops them. Cells come from the evaluator's tallies (the counts `lps eval` adds
// up); pointsOfConfusionCell finds the points behind one cell with the same class rule.

#include <cstdint>
#include <string>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/core/Result.h"
#include "model/metrics/PanopticCounts.h"
#include "model/schema/LabelSchema.h"

namespace lps {

struct ConfusionMatrix {
  std::vector<int> classes;               // learning ids of the rows and of the first columns
  std::vector<std::string> row_names;     // GT class names
  std::vector<std::string> column_names;  // predicted class names, the ignored column last
  std::vector<int64_t> counts;            // [row * columns() + column]

  int rows() const { return static_cast<int>(classes.size()); }
  int columns() const { return static_cast<int>(column_names.size()); }
  bool empty() const { return classes.empty(); }
  int64_t at(int row, int column) const;
  int64_t rowTotal(int row) const;
  // Share of row `row`'s points in `column`; 0 when the row has no points.
  double rowShare(int row, int column) const;
  int64_t total() const;
  // Adds `other`, which must have the same classes.
  Status add(const ConfusionMatrix& other);
};

// All zero, laid out for `schema`'s evaluated classes.
ConfusionMatrix emptyConfusion(const LabelSchema& schema);
// From tallies of PanopticEvaluator (one scan's or a sum), learning ids of `schema`.
ConfusionMatrix confusionFromCounts(const PanopticCounts& counts, const LabelSchema& schema);

// The learning class the evaluation gives a raw label: raw ids the learning map lacks count as
// class 0, as the benchmark's zero-filled lookup table does.
int evaluatedLearningClass(const LabelSchema& schema, uint32_t label);

// Indices of the points in cell (row, column) of a matrix laid out by emptyConfusion(schema).
// Fails when the label counts differ or the cell is out of range.
Result<std::vector<int32_t>> pointsOfConfusionCell(const LabelSchema& schema,
                                                   const PanopticLabels& gt,
                                                   const PanopticLabels& pred, int row, int column);

}  // namespace lps
