#include "widgets/editing/EditFilterDock.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QSignalBlocker>

namespace lps {

EditFilterDock::EditFilterDock(QWidget* parent) : QDockWidget(tr("Edit filters"), parent) {
  setObjectName("EditFilterDock");
  auto* body = new QWidget(this);
  auto* form = new QFormLayout(body);
  below_ = new QCheckBox(tr("Hide points below"), body);
  height_ = new QDoubleSpinBox(body);
  height_->setRange(-10.0, 10.0);
  height_->setSingleStep(0.1);
  height_->setSuffix(" m");
  range_ = new QDoubleSpinBox(body);
  range_->setRange(0.0, 200.0);
  range_->setSingleStep(5.0);
  range_->setSuffix(" m");
  range_->setSpecialValueText(tr("no limit"));
  unlabelled_ = new QCheckBox(tr("Only unlabelled points"), body);
  form->addRow(below_, height_);
  form->addRow(tr("Range limit"), range_);
  form->addRow(unlabelled_);
  setWidget(body);
  setFilters(filters_);
  connect(below_, &QCheckBox::toggled, this, &EditFilterDock::readControls);
  connect(unlabelled_, &QCheckBox::toggled, this, &EditFilterDock::readControls);
  connect(height_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
          &EditFilterDock::readControls);
  connect(range_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
          &EditFilterDock::readControls);
}

void EditFilterDock::setFilters(const EditFilters& filters) {
  {
    const QSignalBlocker b1(below_), b2(height_), b3(range_), b4(unlabelled_);
    below_->setChecked(filters.hide_below_height);
    height_->setValue(filters.ground_height_m);
    range_->setValue(filters.max_range_m);
    unlabelled_->setChecked(filters.only_unlabelled);
  }
  filters_ = filters;
  emit filtersChanged();
}

void EditFilterDock::readControls() {
  filters_ = EditFilters()
                 .hideBelowHeight(below_->isChecked())
                 .groundHeightM(static_cast<float>(height_->value()))
                 .maxRangeM(static_cast<float>(range_->value()))
                 .onlyUnlabelled(unlabelled_->isChecked());
  emit filtersChanged();
}

}  // namespace lps
