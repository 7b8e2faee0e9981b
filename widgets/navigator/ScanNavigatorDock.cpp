#include "widgets/navigator/ScanNavigatorDock.h"

#include <QComboBox>
#include <QFontDatabase>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <map>

#include "model/workflow/ReviewState.h"

namespace lps {

namespace {
constexpr int kIndexRole = Qt::UserRole + 1;
constexpr int kStatusColumn = 1;
constexpr int kReviewColumn = 2;
constexpr int kAssigneeColumn = 3;
const QColor kUnsavedColour(200, 90, 0);  // a scan with unsaved edits stands out in the list

// One letter per mark in a fixed place, a dot where it is absent: "LP·S".
QString stateMarks(const ScanState& state) {
  const QChar absent(0x00B7);
  QString marks;
  marks += state.labelled ? QChar('L') : absent;
  marks += state.predicted ? QChar('P') : absent;
  marks += state.edited ? QChar('E') : absent;
  marks += state.saved ? QChar('S') : absent;
  return marks;
}

void showState(QTreeWidgetItem* item, const ScanState& state) {
  item->setText(kStatusColumn, stateMarks(state));
  item->setToolTip(kStatusColumn, QString::fromStdString(scanStateWords(state)));
  item->setData(kStatusColumn, Qt::AccessibleTextRole, item->toolTip(kStatusColumn));
  item->setForeground(kStatusColumn, state.edited ? QBrush(kUnsavedColour) : QBrush());
}
}  // namespace

ScanNavigatorDock::ScanNavigatorDock(QWidget* parent) : QDockWidget(tr("Scans"), parent) {
  setObjectName("ScanNavigatorDock");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(4, 4, 4, 4);
  tree_ = new QTreeWidget(body);
  tree_->setColumnCount(4);
  tree_->setHeaderLabels({tr("Scan"), tr("Status"), tr("Review"), tr("Assignee")});
  // The scan name keeps room for its six digits under the sequence's indentation; with four
  // columns in a narrow dock a stretched first column was squeezed to nothing.
  tree_->setColumnWidth(0, 2 * tree_->indentation() + fontMetrics().horizontalAdvance("00000000"));
  // The marks column holds its four letters in a fixed-pitch font, so that they line up.
  marks_font_ = QFontDatabase::systemFont(QFontDatabase::FixedFont);
  marks_font_.setPointSizeF(tree_->font().pointSizeF());
  const int marks_width = std::max(QFontMetrics(marks_font_).horizontalAdvance("LPES"),
                                   fontMetrics().horizontalAdvance(tr("Status")));
  tree_->setColumnWidth(kStatusColumn, marks_width + fontMetrics().height());
  tree_->headerItem()->setToolTip(kStatusColumn,
                                  tr("L labelled, P predicted, E edited (not saved yet), "
                                     "S saved in this session; a dot: not so"));
  tree_->setUniformRowHeights(true);  // thousands of scans per sequence stay fast
  tree_->setSelectionMode(QAbstractItemView::ExtendedSelection);  // assign several at once
  tree_->setContextMenuPolicy(Qt::ActionsContextMenu);
  layout->addWidget(tree_);

  auto* filters = new QHBoxLayout();
  state_filter_ = new QComboBox(body);
  state_filter_->addItem(tr("All review states"), QString());
  for (ReviewState state : allReviewStates()) {
    state_filter_->addItem(reviewStateLabel(state), QString(reviewStateLabel(state)));
  }
  assignee_filter_ = new QLineEdit(body);
  assignee_filter_->setPlaceholderText(tr("assignee"));
  assignee_filter_->setClearButtonEnabled(true);
  filters->addWidget(state_filter_);
  filters->addWidget(assignee_filter_);
  layout->addLayout(filters);
  connect(state_filter_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          [this] { applyReviewFilter(); });
  connect(assignee_filter_, &QLineEdit::textChanged, this, [this] { applyReviewFilter(); });

  auto* row = new QHBoxLayout();
  auto* previous = new QPushButton(tr("Previous"), body);
  auto* next = new QPushButton(tr("Next"), body);
  jump_ = new QSpinBox(body);
  jump_->setPrefix(tr("#"));
  jump_->setKeyboardTracking(false);
  position_ = new QLabel(body);
  row->addWidget(previous);
  row->addWidget(next);
  row->addWidget(jump_);
  row->addWidget(position_);
  layout->addLayout(row);
  setWidget(body);

  connect(previous, &QPushButton::clicked, this, [this] {
    if (current_ > 0) emit scanRequested(current_ - 1);
  });
  connect(next, &QPushButton::clicked, this, [this] {
    if (current_ + 1 < scanCount()) emit scanRequested(current_ + 1);
  });
  connect(jump_, QOverload<int>::of(&QSpinBox::valueChanged), this, [this](int value) {
    if (value != current_ && value >= 0 && value < scanCount()) emit scanRequested(value);
  });
  connect(tree_, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* item, int) {
    const QVariant index = item->data(0, kIndexRole);
    if (index.isValid()) emit scanRequested(index.toInt());
  });
}

void ScanNavigatorDock::setCatalogue(const ScanCatalogue& catalogue) {
  tree_->clear();
  items_.clear();
  sequence_items_.clear();
  progress_bars_.clear();  // the tree owned them
  current_ = -1;
  std::map<std::string, QTreeWidgetItem*>& sequences = sequence_items_;
  for (std::size_t i = 0; i < catalogue.size(); ++i) {
    const ScanEntry& e = catalogue.entry(i);
    const QString sequence_name =
        e.sequence.empty() ? tr("(single scan)") : tr("sequence %1").arg(e.sequence.c_str());
    QTreeWidgetItem*& parent = sequences[e.sequence];
    if (!parent) {
      parent = new QTreeWidgetItem(tree_, {sequence_name});
      parent->setExpanded(true);
    }
    auto* item = new QTreeWidgetItem(parent, {QString::fromStdString(e.frame)});
    item->setData(0, kIndexRole, static_cast<int>(i));
    item->setFont(kStatusColumn, marks_font_);
    showState(item, catalogue.state(i));
    items_.push_back(item);
  }
  const QSignalBlocker block(jump_);
  jump_->setRange(0, std::max(0, scanCount() - 1));
  position_->setText(tr("of %1").arg(scanCount()));
}

void ScanNavigatorDock::setCurrent(std::size_t index) {
  if (index >= items_.size()) return;
  current_ = static_cast<int>(index);
  tree_->setCurrentItem(items_[index]);
  tree_->scrollToItem(items_[index]);
  const QSignalBlocker block(jump_);
  jump_->setValue(current_);
}

void ScanNavigatorDock::setState(std::size_t index, const ScanState& state) {
  if (index < items_.size()) showState(items_[index], state);
}

QString ScanNavigatorDock::statusText(std::size_t index) const {
  return index < items_.size() ? items_[index]->toolTip(kStatusColumn) : QString();
}

void ScanNavigatorDock::setReview(std::size_t index, const QString& state, const QString& assignee,
                                  const QString& reviewer) {
  if (index >= items_.size()) return;
  items_[index]->setText(kReviewColumn, state);
  items_[index]->setText(kAssigneeColumn, assignee);
  items_[index]->setData(kAssigneeColumn, Qt::UserRole, reviewer);
  items_[index]->setToolTip(kAssigneeColumn,
                            reviewer.isEmpty() ? QString() : tr("reviewer: %1").arg(reviewer));
}

void ScanNavigatorDock::setSequenceProgress(const std::string& sequence,
                                            const SequenceProgress& progress) {
  const auto it = sequence_items_.find(sequence);
  if (it == sequence_items_.end()) return;
  QProgressBar*& bar = progress_bars_[sequence];
  if (!bar) {
    bar = new QProgressBar(tree_);
    bar->setObjectName(QString("SequenceProgress_%1").arg(QString::fromStdString(sequence)));
    bar->setTextVisible(true);
    bar->setMaximumHeight(tree_->fontMetrics().height() + 4);
    // In the review column of the sequence's row (scans show their state there).
    tree_->setItemWidget(it->second, kReviewColumn, bar);
  }
  bar->setRange(0, std::max(1, progress.total));
  bar->setValue(progress.approved);
  bar->setFormat(tr("approved %1 of %2, labelled %3")
                     .arg(progress.approved)
                     .arg(progress.total)
                     .arg(progress.labelled));
  const auto percent = [&](int n) { return progress.total ? 100 * n / progress.total : 0; };
  bar->setToolTip(tr("%1 % approved, %2 % labelled (labelled, in review or approved)")
                      .arg(percent(progress.approved))
                      .arg(percent(progress.labelled)));
}

const QProgressBar* ScanNavigatorDock::sequenceProgressBar(const std::string& sequence) const {
  const auto it = progress_bars_.find(sequence);
  return it == progress_bars_.end() ? nullptr : it->second;
}

std::vector<std::size_t> ScanNavigatorDock::selectedScans() const {
  std::vector<std::size_t> scans;
  for (QTreeWidgetItem* item : tree_->selectedItems()) {
    const QVariant index = item->data(0, kIndexRole);
    if (index.isValid()) {
      scans.push_back(static_cast<std::size_t>(index.toInt()));
      continue;
    }
    for (int c = 0; c < item->childCount(); ++c) {
      const QVariant child = item->child(c)->data(0, kIndexRole);
      if (child.isValid()) scans.push_back(static_cast<std::size_t>(child.toInt()));
    }
  }
  if (scans.empty() && current_ >= 0) scans.push_back(static_cast<std::size_t>(current_));
  std::sort(scans.begin(), scans.end());
  scans.erase(std::unique(scans.begin(), scans.end()), scans.end());
  return scans;
}

void ScanNavigatorDock::selectScans(const std::vector<std::size_t>& indices) {
  tree_->clearSelection();
  for (std::size_t i : indices) {
    if (i < items_.size()) items_[i]->setSelected(true);
  }
}

void ScanNavigatorDock::addScanAction(QAction* action) { tree_->addAction(action); }

void ScanNavigatorDock::setReviewFilter(const QString& state, const QString& assignee) {
  const QSignalBlocker block_state(state_filter_), block_assignee(assignee_filter_);
  const int row = state_filter_->findData(state);
  state_filter_->setCurrentIndex(row < 0 ? 0 : row);
  assignee_filter_->setText(assignee);
  applyReviewFilter();
}

void ScanNavigatorDock::applyReviewFilter() {
  const QString state = state_filter_->currentData().toString();
  const QString assignee = assignee_filter_->text();
  for (QTreeWidgetItem* item : items_) {
    const bool shown =
        (state.isEmpty() || item->text(kReviewColumn) == state) &&
        (assignee.isEmpty() || item->text(kAssigneeColumn).contains(assignee, Qt::CaseInsensitive));
    item->setHidden(!shown);
  }
}

bool ScanNavigatorDock::isScanHidden(std::size_t index) const {
  return index < items_.size() && items_[index]->isHidden();
}

QString ScanNavigatorDock::reviewText(std::size_t index) const {
  return index < items_.size() ? items_[index]->text(kReviewColumn) : QString();
}

QString ScanNavigatorDock::assigneeText(std::size_t index) const {
  return index < items_.size() ? items_[index]->text(kAssigneeColumn) : QString();
}

QString ScanNavigatorDock::reviewerText(std::size_t index) const {
  return index < items_.size() ? items_[index]->data(kAssigneeColumn, Qt::UserRole).toString()
                               : QString();
}

QString ScanNavigatorDock::sequenceProgressText(const std::string& sequence) const {
  const QProgressBar* bar = sequenceProgressBar(sequence);
  return bar ? bar->text() : QString();
}

}  // namespace lps
