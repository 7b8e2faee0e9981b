#include "widgets/editing/EditedScansExport.h"

#include <QApplication>
#include <QPointer>
#include <QProgressDialog>
#include <QtConcurrent/QtConcurrentRun>
#include <vector>

#include "model/annotation/ScanExport.h"

namespace lps {

EditedScansExport::EditedScansExport(QWidget* dialog_parent)
    : QObject(dialog_parent),
      dialog_parent_(dialog_parent),
      watcher_(new QFutureWatcher<Status>(this)),
      exported_count_(std::make_shared<std::atomic<std::size_t>>(0)) {
  connect(watcher_, &QFutureWatcher<Status>::finished, this, [this] {
    const Status status = watcher_->result();
    const std::size_t count = exported_count_->load();
    const QString message = !status      ? QString::fromStdString(status.message())
                            : count == 1 ? tr("exported 1 scan to %1").arg(folder_)
                                         : tr("exported %1 scans to %2").arg(count).arg(folder_);
    emit finished(status.isOk(), message);
  });
}

bool EditedScansExport::start(const ScanCatalogue& catalogue, const std::string& sequence,
                              const QString& folder, QString& why_not) {
  why_not.clear();
  if (running()) return false;
  std::vector<ExportItem> items;
  for (const auto& [index, label_path] : edited_) {
    const ScanEntry& entry = catalogue.entries()[static_cast<std::size_t>(index)];
    if (entry.sequence != sequence) continue;
    items.push_back({entry.sequence, entry.frame, entry.scan_path, label_path});
  }
  if (items.empty()) {
    why_not = tr("no saved edits in sequence %1 to export").arg(QString::fromStdString(sequence));
    return false;
  }
  auto* progress =
      new QProgressDialog(tr("Exporting %1 scan(s)...").arg(items.size()), tr("Cancel"), 0,
                          static_cast<int>(items.size()), dialog_parent_);
  progress->setAttribute(Qt::WA_DeleteOnClose);
  progress->setMinimumDuration(500);
  auto cancelled = std::make_shared<std::atomic<bool>>(false);
  connect(progress, &QProgressDialog::canceled, this, [cancelled] { *cancelled = true; });
  connect(watcher_, &QFutureWatcher<Status>::finished, progress, &QProgressDialog::close);
  QPointer<QProgressDialog> bar(progress);
  folder_ = folder;
  *exported_count_ = 0;
  watcher_->setFuture(QtConcurrent::run(
      [items, out = folder.toStdString(), bar, cancelled, count = exported_count_] {
        const Result<std::size_t> exported =
            exportScans(items, out, [bar, cancelled](std::size_t done, std::size_t) {
              QMetaObject::invokeMethod(
                  qApp,
                  [bar, done] {
                    if (bar) bar->setValue(static_cast<int>(done));
                  },
                  Qt::QueuedConnection);
              return !*cancelled;
            });
        if (exported) *count = *exported;
        return exported.status();
      }));
  return true;
}

}  // namespace lps
