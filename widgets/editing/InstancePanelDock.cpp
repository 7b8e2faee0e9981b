#include "widgets/editing/InstancePanelDock.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "model/annotation/InstanceConfidence.h"

namespace lps {

namespace {
constexpr int kRowRole = Qt::UserRole + 1;
}

InstancePanelDock::InstancePanelDock(QWidget* parent) : QDockWidget(tr("Instances"), parent) {
  setObjectName("InstancePanelDock");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(4, 4, 4, 4);
  list_ = new QTreeWidget(body);
  list_->setRootIsDecorated(false);
  list_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  list_->setHeaderLabels({tr("Id"), tr("Class"), tr("Points"), tr("Provenance"), tr("Score")});
  list_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  layout->addWidget(list_);
  auto* buttons = new QGridLayout();
  auto* frame = new QPushButton(tr("Frame"), body);
  auto* merge = new QPushButton(tr("Merge"), body);
  auto* split = new QPushButton(tr("Split (gap)"), body);
  auto* plane = new QPushButton(tr("Split (plane)"), body);
  auto* remove = new QPushButton(tr("Delete"), body);
  distance_ = new QDoubleSpinBox(body);
  distance_->setRange(0.05, 5.0);
  distance_->setSingleStep(0.1);
  distance_->setValue(0.5);
  distance_->setSuffix(" m");
  distance_->setToolTip(tr("Points further apart than this end up in different parts"));
  buttons->addWidget(frame, 0, 0);
  buttons->addWidget(merge, 0, 1);
  buttons->addWidget(remove, 0, 2);
  buttons->addWidget(split, 1, 0);
  buttons->addWidget(distance_, 1, 1);
  buttons->addWidget(plane, 1, 2);
  // The minimum instance size, for Split (gap) and for accepting predictions.
  min_points_ = new QSpinBox(body);
  min_points_->setObjectName("MinInstancePoints");
  min_points_->setRange(0, 10000);
  min_points_->setValue(static_cast<int>(MinimumInstanceSize().min_points));
  min_points_->setPrefix(tr("min "));
  min_points_->setSuffix(tr(" points"));
  min_points_->setToolTip(
      tr("Instances made by Split (gap) or Accept with fewer points are not "
         "kept (0: keep every piece)"));
  small_rule_ = new QComboBox(body);
  small_rule_->setObjectName("SmallPieceRule");
  small_rule_->addItem(tr("smaller: join nearest"), static_cast<int>(SmallPieceRule::kJoinNearest));
  small_rule_->addItem(tr("smaller: unlabelled"), static_cast<int>(SmallPieceRule::kUnlabel));
  buttons->addWidget(min_points_, 2, 0, 1, 2);
  buttons->addWidget(small_rule_, 2, 2);
  layout->addLayout(buttons);
  setWidget(body);

  connect(list_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (item) emit instanceActivated(rows_[item->data(0, kRowRole).toInt()]);
  });
  connect(list_, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem* item) {
    emit frameRequested(rows_[item->data(0, kRowRole).toInt()]);
  });
  connect(frame, &QPushButton::clicked, this, [this] {
    const auto c = chosen();
    if (!c.empty()) emit frameRequested(c.front());
  });
  connect(merge, &QPushButton::clicked, this, [this] {
    const auto c = chosen();
    if (c.size() >= 2) emit mergeRequested(c);
  });
  connect(split, &QPushButton::clicked, this, [this] {
    const auto c = chosen();
    if (!c.empty()) emit splitRequested(c.front(), splitDistance());
  });
  connect(plane, &QPushButton::clicked, this, [this] {
    const auto c = chosen();
    if (!c.empty()) emit planeSplitRequested(c.front());
  });
  connect(remove, &QPushButton::clicked, this, [this] {
    const auto c = chosen();
    if (!c.empty()) emit deleteRequested(c.front());
  });
}

void InstancePanelDock::setInstances(const PanopticLabels& labels,
                                     const std::vector<Provenance>& provenance,
                                     const std::vector<float>& confidence) {
  const std::vector<InstanceRef> keep = selectedInstances();
  const std::vector<InstanceSummary> summaries = listInstances(labels, provenance);
  const std::vector<double> mean_confidence = meanInstanceConfidence(labels, summaries, confidence);
  QSignalBlocker block(list_);
  list_->clear();
  rows_.clear();
  for (std::size_t k = 0; k < summaries.size(); ++k) {
    const InstanceSummary& s = summaries[k];
    auto* item = new QTreeWidgetItem(list_);
    item->setData(0, kRowRole, static_cast<int>(rows_.size()));
    rows_.push_back(s.ref);
    item->setText(0, QString::number(s.ref.id));
    item->setText(1, QString::fromStdString(schema_.rawName(s.ref.semantic)));
    item->setText(2, QString::number(s.point_count));
    const std::string source = provenanceSummary(s);
    item->setText(3, source == "mixed"
                         ? tr("mixed (manual %1 / %2)").arg(s.manual_count).arg(s.point_count)
                         : QString::fromStdString(source));
    item->setText(4, !mean_confidence.empty() && !std::isnan(mean_confidence[k])
                         ? QString::number(mean_confidence[k], 'f', 2)
                         : QString());
  }
  selectInstances(keep);
}

void InstancePanelDock::clear() {
  QSignalBlocker block(list_);
  list_->clear();
  rows_.clear();
}

int InstancePanelDock::rowCount() const { return static_cast<int>(rows_.size()); }

InstanceRef InstancePanelDock::instanceAt(int row) const { return rows_.at(row); }

QString InstancePanelDock::cellText(int row, int column) const {
  const QTreeWidgetItem* item = list_->topLevelItem(row);
  return item ? item->text(column) : QString();
}

std::vector<InstanceRef> InstancePanelDock::selectedInstances() const {
  std::vector<InstanceRef> out;
  for (QTreeWidgetItem* item : list_->selectedItems()) {
    out.push_back(rows_[item->data(0, kRowRole).toInt()]);
  }
  return out;
}

void InstancePanelDock::selectInstances(const std::vector<InstanceRef>& instances) {
  QSignalBlocker block(list_);
  list_->clearSelection();
  for (int r = 0; r < list_->topLevelItemCount(); ++r) {
    if (std::find(instances.begin(), instances.end(), rows_[r]) != instances.end()) {
      list_->topLevelItem(r)->setSelected(true);
    }
  }
}

float InstancePanelDock::splitDistance() const { return static_cast<float>(distance_->value()); }

MinimumInstanceSize InstancePanelDock::minimumInstanceSize() const {
  return MinimumInstanceSize()
      .minPoints(static_cast<uint32_t>(min_points_->value()))
      .smallPieces(static_cast<SmallPieceRule>(small_rule_->currentData().toInt()));
}

void InstancePanelDock::setMinimumInstanceSize(const MinimumInstanceSize& size) {
  min_points_->setValue(static_cast<int>(size.min_points));
  small_rule_->setCurrentIndex(size.rule == SmallPieceRule::kUnlabel ? 1 : 0);
}

std::vector<InstanceRef> InstancePanelDock::chosen() const {
  std::vector<InstanceRef> out = selectedInstances();
  if (out.empty() && list_->currentItem()) {
    out.push_back(rows_[list_->currentItem()->data(0, kRowRole).toInt()]);
  }
  return out;
}

}  // namespace lps
