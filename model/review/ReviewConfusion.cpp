#include "model/review/ReviewConfusion.h"

#include <numeric>

namespace lps {
namespace {

// Column of learning class `c` in a matrix over `classes`: its position, or the ignored column.
int columnOf(const std::vector<int>& classes, int c) {
  for (std::size_t i = 0; i < classes.size(); ++i) {
    if (classes[i] == c) return static_cast<int>(i);
  }
  return static_cast<int>(classes.size());
}

std::string ignoredColumnName(const LabelSchema& schema) {
  std::vector<int> ignored;
  for (int c = 0; c < schema.numLearningClasses(); ++c) {
    if (schema.isIgnored(c)) ignored.push_back(c);
  }
  return ignored.size() == 1 ? schema.learningName(ignored.front()) : std::string("ignored");
}

}  // namespace

int64_t ConfusionMatrix::at(int row, int column) const {
  if (row < 0 || column < 0 || row >= rows() || column >= columns()) return 0;
  return counts[static_cast<std::size_t>(row) * columns() + column];
}

int64_t ConfusionMatrix::rowTotal(int row) const {
  int64_t total = 0;
  for (int c = 0; c < columns(); ++c) total += at(row, c);
  return total;
}

double ConfusionMatrix::rowShare(int row, int column) const {
  const int64_t total = rowTotal(row);
  return total > 0 ? static_cast<double>(at(row, column)) / static_cast<double>(total) : 0.0;
}

int64_t ConfusionMatrix::total() const {
  return std::accumulate(counts.begin(), counts.end(), int64_t{0});
}

Status ConfusionMatrix::add(const ConfusionMatrix& other) {
  if (other.classes != classes || other.counts.size() != counts.size()) {
    return badInput("confusion matrices over different classes cannot be added");
  }
  for (std::size_t i = 0; i < counts.size(); ++i) counts[i] += other.counts[i];
  return Status::ok();
}

ConfusionMatrix emptyConfusion(const LabelSchema& schema) {
  ConfusionMatrix m;
  m.classes = schema.evaluatedClasses();
  for (int c : m.classes) m.row_names.push_back(schema.learningName(c));
  m.column_names = m.row_names;
  m.column_names.push_back(ignoredColumnName(schema));
  m.counts.assign(m.classes.size() * m.column_names.size(), 0);
  return m;
}

ConfusionMatrix confusionFromCounts(const PanopticCounts& counts, const LabelSchema& schema) {
  ConfusionMatrix m = emptyConfusion(schema);
  const int n = std::min(counts.num_classes, schema.numLearningClasses());
  for (int r = 0; r < m.rows(); ++r) {
    const int gt = m.classes[static_cast<std::size_t>(r)];
    if (gt >= n) continue;
    for (int pred = 0; pred < n; ++pred) {
      const int column = columnOf(m.classes, pred);
      m.counts[static_cast<std::size_t>(r) * m.columns() + column] += counts.confusionAt(pred, gt);
    }
  }
  return m;
}

int evaluatedLearningClass(const LabelSchema& schema, uint32_t label) {
  const int c = schema.toLearning(PanopticLabels::semanticOf(label));
  return c < 0 ? 0 : c;
}

Result<std::vector<int32_t>> pointsOfConfusionCell(const LabelSchema& schema,
                                                   const PanopticLabels& gt,
                                                   const PanopticLabels& pred, int row,
                                                   int column) {
  if (gt.size() != pred.size()) {
    return badInput("prediction holds " + std::to_string(pred.size()) + " labels, ground truth " +
                    std::to_string(gt.size()));
  }
  const std::vector<int> classes = schema.evaluatedClasses();
  const int rows = static_cast<int>(classes.size());
  if (row < 0 || row >= rows || column < 0 || column > rows) {
    return badInput("no confusion cell (" + std::to_string(row) + ", " + std::to_string(column) +
                    ")");
  }
  const int gt_class = classes[static_cast<std::size_t>(row)];
  std::vector<int32_t> points;
  for (std::size_t i = 0; i < gt.size(); ++i) {
    if (evaluatedLearningClass(schema, gt.raw(i)) != gt_class) continue;
    if (columnOf(classes, evaluatedLearningClass(schema, pred.raw(i))) == column) {
      points.push_back(static_cast<int32_t>(i));
    }
  }
  return points;
}

}  // namespace lps
