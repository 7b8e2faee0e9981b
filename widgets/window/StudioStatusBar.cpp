#include "widgets/window/StudioStatusBar.h"

#include <QLabel>
#include <QProgressBar>

namespace lps {

StudioStatusBar::StudioStatusBar(QWidget* parent) : QStatusBar(parent) {
  scan_ = new QLabel(this);
  points_ = new QLabel(this);
  cursor_ = new QLabel(this);
  tool_ = new QLabel(this);
  warning_ = new QLabel(this);
  warning_->setStyleSheet("color: #d04040;");
  // Long texts (file paths) are cut, not allowed to widen the window past the screen: the
  // tooltip keeps the whole warning.
  for (QLabel* label : {cursor_, warning_}) label->setMinimumWidth(1);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 0);  // busy indicator: loading has no meaningful percentage
  progress_->setMaximumWidth(160);
  progress_->setTextVisible(true);
  progress_->hide();
  addWidget(scan_);
  addWidget(points_);
  addWidget(cursor_, 1);
  addPermanentWidget(tool_);
  addPermanentWidget(warning_);
  addPermanentWidget(progress_);
}

void StudioStatusBar::setScan(const QString& name, qulonglong points) {
  scan_->setText(name);
  points_->setText(tr("%L1 points").arg(points));
}

void StudioStatusBar::setCursorInfo(const QString& text) { cursor_->setText(text); }
void StudioStatusBar::setToolInfo(const QString& text) { tool_->setText(text); }

void StudioStatusBar::setLoading(const QString& what) {
  progress_->setFormat(what);
  progress_->setVisible(!what.isEmpty());
}

void StudioStatusBar::setWarning(const QString& text) {
  warning_->setText(text);
  warning_->setToolTip(text);
}

QString StudioStatusBar::warningText() const { return warning_->text(); }
QString StudioStatusBar::scanText() const { return scan_->text(); }
QString StudioStatusBar::pointsText() const { return points_->text(); }
QString StudioStatusBar::cursorText() const { return cursor_->text(); }
QString StudioStatusBar::toolText() const { return tool_->text(); }
bool StudioStatusBar::isLoadingShown() const { return !progress_->isHidden(); }

}  // namespace lps
