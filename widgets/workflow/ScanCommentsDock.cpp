#include "widgets/workflow/ScanCommentsDock.h"

#include <QDateTime>
#include <QLabel>
#include <QListWidget>
#include <QVBoxLayout>

namespace lps {
namespace {

QString describe(const ScanComment& c) {
  QStringList kept;
  if (c.points.size() == 1) kept << QObject::tr("1 point");
  if (c.points.size() > 1) kept << QObject::tr("%1 points").arg(c.points.size());
  if (c.camera) kept << QObject::tr("view");
  const QString when = QDateTime::fromMSecsSinceEpoch(c.created_ms).toString("yyyy-MM-dd hh:mm");
  QString text =
      QString("%1, %2: %3")
          .arg(QString::fromStdString(c.author), when,
               c.text.empty() ? QObject::tr("(no text)") : QString::fromStdString(c.text));
  if (!kept.isEmpty()) text += QString(" [%1]").arg(kept.join(", "));
  return text;
}

}  // namespace

ScanCommentsDock::ScanCommentsDock(QWidget* parent) : QDockWidget(tr("Review comments"), parent) {
  setObjectName("ScanCommentsDock");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  heading_ = new QLabel(tr("No comments"), body);
  heading_->setWordWrap(true);
  list_ = new QListWidget(body);
  list_->setWordWrap(true);
  layout->addWidget(heading_);
  layout->addWidget(list_, 1);
  setWidget(body);
  connect(list_, &QListWidget::itemClicked, this,
          [this](QListWidgetItem* item) { activate(list_->row(item)); });
  connect(list_, &QListWidget::itemActivated, this,
          [this](QListWidgetItem* item) { activate(list_->row(item)); });
}

void ScanCommentsDock::setComments(const QString& scan, std::vector<ScanComment> comments) {
  comments_ = std::move(comments);
  list_->clear();
  for (const ScanComment& c : comments_) list_->addItem(describe(c));
  heading_->setText(comments_.empty()
                        ? tr("No comments on %1").arg(scan)
                        : tr("Comments on %1 (%2); a click shows what was selected and the view")
                              .arg(scan)
                              .arg(comments_.size()));
}

QString ScanCommentsDock::rowText(int row) const {
  return row >= 0 && row < list_->count() ? list_->item(row)->text() : QString();
}

void ScanCommentsDock::activate(int row) {
  if (row < 0 || row >= commentCount()) return;
  list_->setCurrentRow(row);
  emit commentActivated(comments_[static_cast<std::size_t>(row)]);
}

}  // namespace lps
