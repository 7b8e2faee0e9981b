#include "widgets/window/ErrorReporter.h"

#include <QMessageBox>

namespace lps {

ErrorReporter::ErrorReporter(QWidget* dialog_parent)
    : QObject(dialog_parent), dialog_parent_(dialog_parent) {}

void ErrorReporter::report(const QString& file, const QString& message) {
  last_file_ = file;
  last_message_ = message;
  ++count_;
  emit errorOccurred(file, message);
  if (!dialogs_enabled_) return;
  // One dialog at a time, reused: a burst of broken files should not pile up windows.
  if (!dialog_) {
    dialog_ = new QMessageBox(QMessageBox::Critical, tr("LPS Studio"), QString(), QMessageBox::Ok,
                              dialog_parent_);
    dialog_->setAttribute(Qt::WA_DeleteOnClose);
    dialog_->setWindowModality(Qt::NonModal);
  }
  dialog_->setText(tr("Could not open %1").arg(file));
  dialog_->setInformativeText(message);
  dialog_->show();
}

}  // namespace lps
