#include "widgets/editing/DiskChangeQuestion.h"

#include <QMessageBox>
#include <QPushButton>

namespace lps {

QString askAboutDiskChange(QWidget* parent, const DiskChangeQuestion& question) {
  QMessageBox box(QMessageBox::Warning, question.title, question.text, QMessageBox::Cancel, parent);
  QPushButton* theirs = box.addButton(question.theirs_button, QMessageBox::DestructiveRole);
  QPushButton* overwrite = box.addButton(QMessageBox::tr("Overwrite"), QMessageBox::AcceptRole);
  QPushButton* copy = box.addButton(question.copy_button, QMessageBox::ActionRole);
  box.setDefaultButton(copy);
  box.exec();
  return box.clickedButton() == theirs      ? "theirs"
         : box.clickedButton() == overwrite ? "overwrite"
         : box.clickedButton() == copy      ? "copy"
                                            : "cancel";
}

}  // namespace lps
