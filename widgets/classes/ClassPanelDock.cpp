#include "widgets/classes/ClassPanelDock.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QPixmap>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace lps {

namespace {
constexpr int kRawRole = Qt::UserRole + 1;

QIcon swatch(const Rgb& c) {
  QPixmap pixmap(14, 14);
  pixmap.fill(QColor(c.r, c.g, c.b));
  return QIcon(pixmap);
}
}  // namespace

ClassPanelDock::ClassPanelDock(QWidget* parent) : QDockWidget(tr("Classes"), parent) {
  setObjectName("ClassPanelDock");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(4, 4, 4, 4);
  list_ = new QTreeWidget(body);
  list_->setRootIsDecorated(false);
  list_->setColumnCount(3);
  list_->setHeaderLabels({tr("Class"), tr("Id"), tr("Points")});
  list_->header()->setStretchLastSection(false);
  list_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  list_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  list_->header()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
  body->setMinimumWidth(260);
  layout->addWidget(list_);
  auto* row = new QHBoxLayout();
  hide_ground_ = new QCheckBox(tr("Hide ground"), body);
  auto* show_all = new QPushButton(tr("Show all"), body);
  row->addWidget(hide_ground_);
  row->addStretch();
  row->addWidget(show_all);
  layout->addLayout(row);
  setWidget(body);

  connect(list_, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item, int column) {
    if (column != 0) return;
    visibility_.setClassVisible(item->data(0, kRawRole).toUInt(),
                                item->checkState(0) == Qt::Checked);
    emit visibilityChanged();
  });
  connect(hide_ground_, &QCheckBox::toggled, this, [this](bool hidden) {
    visibility_.setGroundHidden(hidden);
    emit visibilityChanged();
  });
  connect(show_all, &QPushButton::clicked, this, &ClassPanelDock::showAll);
}

void ClassPanelDock::setSchema(const LabelSchema& schema) {
  const QSignalBlocker block(list_);
  list_->clear();
  items_.clear();
  visibility_ = ClassVisibility(groundRawClasses(schema));
  for (const auto& [raw, name] : schema.rawNames()) {
    auto* item =
        new QTreeWidgetItem(list_, {QString::fromStdString(name), QString::number(raw), QString()});
    item->setIcon(0, swatch(schema.rawColour(raw)));
    item->setData(0, kRawRole, raw);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(0, Qt::Checked);
    item->setTextAlignment(2, Qt::AlignRight | Qt::AlignVCenter);
    items_[raw] = item;
  }
}

void ClassPanelDock::setCounts(const std::map<uint32_t, std::size_t>& counts) {
  const QSignalBlocker block(list_);
  for (auto& [raw, item] : items_) {
    auto it = counts.find(raw);
    item->setText(2, it == counts.end() ? QString() : QString::number(qulonglong(it->second)));
    // Classes absent from the scan are greyed so the present ones stand out.
    item->setForeground(0, it == counts.end() ? palette().color(QPalette::Disabled, QPalette::Text)
                                              : palette().color(QPalette::Text));
  }
}

void ClassPanelDock::setClassVisible(uint32_t raw, bool visible) {
  auto it = items_.find(raw);
  if (it == items_.end()) return;
  it->second->setCheckState(0, visible ? Qt::Checked : Qt::Unchecked);  // emits through itemChanged
}

void ClassPanelDock::setGroundHidden(bool hidden) { hide_ground_->setChecked(hidden); }

void ClassPanelDock::showAll() {
  {
    const QSignalBlocker block_list(list_);
    const QSignalBlocker block_ground(hide_ground_);
    for (auto& [raw, item] : items_) item->setCheckState(0, Qt::Checked);
    hide_ground_->setChecked(false);
  }
  visibility_.showAll();
  emit visibilityChanged();
}

QString ClassPanelDock::countText(uint32_t raw) const {
  auto it = items_.find(raw);
  return it == items_.end() ? QString() : it->second->text(2);
}

}  // namespace lps
