#pragma once
// Export of the scans edited in this session: which scans were saved where (in this window or
// by another one), and the export of one sequence's saved scans in SemanticKITTI layout off the
// UI thread, with a progress dialog that can cancel it.

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <atomic>
#include <map>
#include <memory>
#include <string>

#include "model/core/Result.h"
#include "model/viewing/ScanCatalogue.h"

class QWidget;

namespace lps {

class EditedScansExport : public QObject {
  Q_OBJECT
 public:
  // The progress dialog is a child of `dialog_parent`.
  explicit EditedScansExport(QWidget* dialog_parent);

  // Scan `index` of the catalogue was saved to `label_path`: Export writes it.
  void noteSaved(int index, const std::string& label_path) { edited_[index] = label_path; }
  // Starts writing the saved scans of `sequence` under `folder`; finished follows. The message
  // of a false return says why nothing started (empty: an export runs already).
  bool start(const ScanCatalogue& catalogue, const std::string& sequence, const QString& folder,
             QString& why_not);
  bool running() const { return watcher_->isRunning(); }

 signals:
  // `message` names what was written or, when !ok, what failed.
  void finished(bool ok, QString message);

 private:
  QWidget* dialog_parent_;
  std::map<int, std::string> edited_;  // index -> saved label file
  QFutureWatcher<Status>* watcher_;
  std::shared_ptr<std::atomic<std::size_t>> exported_count_;  // written by the export worker
  QString folder_;
};

}  // namespace lps
