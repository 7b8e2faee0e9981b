// The documents of the editing session: opening the scan on screen's, the unsaved-changes and
// changed-on-disk questions, saving (here, into another dataset, a copy), Export, the documents
// other windows share and save, and reloading a scan's labels from disk.

#include <QDir>
#include <QMessageBox>

#include "model/annotation/LabelFileStamp.h"
#include "model/io/LabelFile.h"
#include "widgets/editing/AnnotationController.h"
#include "widgets/editing/DiskChangeQuestion.h"
#include "widgets/editing/EditedScansExport.h"
#include "widgets/editing/EditingSession.h"
#include "widgets/loading/ScanLoader.h"
#include "widgets/window/ErrorReporter.h"
#include "widgets/window/StudioHost.h"
#include "widgets/window/StudioStatusBar.h"

namespace lps {

void EditingSession::openDocument() {
  ViewedScanPtr current = window_->currentScan();
  if (!current) return;
  if (!current->hasLabels() && !current->hasPrediction()) {
    // Nothing labelled yet: the views colour by the (empty) labels being made.
    auto unlabelled = std::make_shared<ViewedScan>(*current);
    unlabelled->labels = PanopticLabels(std::vector<uint32_t>(current->pointCount(), 0u));
    unlabelled->labels_blank = true;
    window_->replaceCurrentScan(unlabelled);
    current = unlabelled;
  }
  controller_->open(current, current->entry.label_path);
  if (const AnnotationDocument* doc = controller_->document();
      doc && !doc->provenanceNote().empty()) {
    window_->studioStatusBar()->setWarning(QString::fromStdString(doc->provenanceNote()));
  }
  refreshEditingPanels();
}

bool EditingSession::resolveUnsavedChanges() {
  if (!controller_->isDirty()) return true;
  const StudioOptions& options = window_->options();
  QString answer = options.unsaved_answer;
  if (answer.isEmpty() && !options.error_dialogs) answer = "cancel";  // nobody to ask: keep
  if (answer.isEmpty()) {
    const auto choice = QMessageBox::warning(
        window_, tr("Unsaved changes"),
        tr("%1 has unsaved edits.")
            .arg(QString::fromStdString(controller_->document()->labelPath())),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    answer = choice == QMessageBox::Save      ? "save"
             : choice == QMessageBox::Discard ? "discard"
                                              : "cancel";
  }
  if (answer == "save") return saveLabels();
  if (answer == "discard") {
    // Another window (aggregation) may show the same document: take the edits out of it, not
    // only out of this window, so that nobody shows or saves them any more.
    const Status reverted = controller_->document()->revertToSaved();
    if (!reverted)
      window_->studioStatusBar()->setWarning(QString::fromStdString(reverted.message()));
    const int index = window_->currentIndex();
    controller_->close(true);
    if (reverted || !registry_->find(window_->currentScan()->entry.label_path)) {
      window_->changeScanState(index, [](ScanState& state) { state.edited = false; });
    }
    return true;
  }
  return false;
}

QString EditingSession::askAboutDiskChange(const QString& label_path) {
  const StudioOptions& options = window_->options();
  QString answer = options.disk_change_answer;
  if (answer.isEmpty() && !options.error_dialogs) return "cancel";  // nobody to ask: keep all
  if (!answer.isEmpty()) return answer;
  return lps::askAboutDiskChange(
      window_, {tr("Label file changed on disk"),
                tr("%1 was changed on disk since it was read (by another window or program). "
                   "Saving now would replace those labels.")
                    .arg(label_path),
                tr("Keep theirs"), tr("Save a copy")});
}

void EditingSession::setReadOnly(const QString& reason) {
  save_blocked_ = reason;
  if (const ViewedScanPtr& current = window_->currentScan()) {
    controller_->setReadOnly(current->entry.label_path, reason);
  }
}

bool EditingSession::saveLabels() {
  StudioStatusBar* status = window_->studioStatusBar();
  AnnotationDocument* current_doc = controller_->document();
  if (!current_doc) return false;
  if (!save_blocked_.isEmpty()) {
    status->setWarning(save_blocked_);
    return false;
  }
  auto on_change = AnnotationDocument::OnDiskChange::kRefuse;
  if (Result<bool> changed = current_doc->labelFileChangedOnDisk(); changed && *changed) {
    const QString path = QString::fromStdString(current_doc->labelPath());
    const QString answer = askAboutDiskChange(path);
    if (answer == "theirs") {
      if (!keepLabelsOnDisk()) return false;
      status->setWarning(
          tr("reloaded %1 from disk; the edits were dropped (Undo brings them back)").arg(path));
      return true;
    }
    if (answer == "copy") {
      const QString copy = QString::fromStdString(mineCopyPath(path.toStdString()));
      // The document stays the scan's: its edits are still not in the scan's label file, so the
      // navigator keeps following it and the next save asks again.
      if (!controller_->saveCopy(copy.toStdString())) return false;
      status->setWarning(
          tr("%1 changed on disk: the edits were saved to %2 (not in the scan's label file)")
              .arg(path, copy));
      return true;
    }
    if (answer != "overwrite") {
      status->setWarning(tr("%1 changed on disk: not saved (the edits are kept)").arg(path));
      return false;
    }
    on_change = AnnotationDocument::OnDiskChange::kOverwrite;
  }
  if (!controller_->save(on_change)) return false;
  const AnnotationDocument* doc = controller_->document();
  cacheDocumentLabels();
  const int index = window_->currentIndex();
  if (index >= 0) {
    export_->noteSaved(index, doc->labelPath());
    window_->changeScanState(index, [](ScanState& state) { state.noteSaved(); });
  }
  status->setWarning(tr("saved %1").arg(QString::fromStdString(doc->labelPath())));
  return true;
}

bool EditingSession::saveLabelsToDataset(const QString& dataset_folder) {
  const ViewedScanPtr& current = window_->currentScan();
  if (!current || !controller_->hasDocument()) return false;
  const ScanEntry& entry = current->entry;
  const QString folder =
      QDir(dataset_folder)
          .filePath(QString("sequences/%1/labels").arg(QString::fromStdString(entry.sequence)));
  if (!QDir().mkpath(folder)) {
    window_->errors()->report(folder, tr("cannot create the folder; the edits are kept"));
    return false;
  }
  const std::string path =
      QDir(folder).filePath(QString::fromStdString(entry.frame) + ".label").toStdString();
  if (!controller_->saveAs(path)) return false;
  if (window_->currentIndex() >= 0) export_->noteSaved(window_->currentIndex(), path);
  window_->studioStatusBar()->setWarning(tr("saved %1").arg(QString::fromStdString(path)));
  return true;
}

bool EditingSession::exportRunning() const { return export_->running(); }

bool EditingSession::exportEditedScans(const QString& folder) {
  const ScanCatalogue* catalogue = window_->catalogue();
  if (exportRunning() || !catalogue || !window_->currentScan()) return false;
  QString why_not;
  if (!export_->start(*catalogue, window_->currentScan()->entry.sequence, folder, why_not)) {
    if (!why_not.isEmpty()) window_->errors()->report(folder, why_not);
    return false;
  }
  window_->studioStatusBar()->setLoading(tr("exporting to %1").arg(folder));
  return true;
}

int EditingSession::indexOfLabelFile(const std::string& label_path) const {
  const ScanCatalogue* catalogue = window_->catalogue();
  if (!catalogue) return -1;
  const std::string catalogue_id = catalogue->path() + "#" + std::to_string(catalogue->size());
  if (label_file_index_of_ != catalogue_id) {
    label_file_index_.clear();
    const auto& entries = catalogue->entries();
    for (std::size_t i = 0; i < entries.size(); ++i) {
      label_file_index_.emplace(AnnotationRegistry::keyOf(entries[i].label_path),
                                static_cast<int>(i));
    }
    label_file_index_of_ = catalogue_id;
  }
  auto it = label_file_index_.find(AnnotationRegistry::keyOf(label_path));
  return it == label_file_index_.end() ? -1 : it->second;
}

void EditingSession::onSharedDocumentChanged(const std::string& label_path,
                                             const DocumentChange& change) {
  if (!window_->catalogue()) return;
  // Every window's edits, undos, recoveries and saves of a scan pass here: "edited" follows
  // whether the document holds edits no save has written (an undo back to the saved labels
  // clears it).
  // A Save As wrote another dataset's file: this scan's own label file is what it was.
  const auto doc = registry_->find(label_path);
  const bool saved_elsewhere =
      doc && AnnotationRegistry::keyOf(doc->labelPath()) != AnnotationRegistry::keyOf(label_path);
  window_->changeScanState(indexOfLabelFile(label_path),
                           [&change, saved_elsewhere](ScanState& state) {
                             if (change.kind == DocumentChange::Kind::kSaved && !saved_elsewhere) {
                               state.noteSaved();
                             } else {
                               state.edited = change.dirty;
                               if (change.kind == DocumentChange::Kind::kSaved) state.saved = true;
                             }
                           });
}

void EditingSession::noteSavedLabelFiles(const QStringList& label_paths) {
  const ScanCatalogue* catalogue = window_->catalogue();
  if (!catalogue) return;
  for (const QString& saved : label_paths) {
    const int index = indexOfLabelFile(saved.toStdString());
    if (index < 0) continue;
    const auto i = static_cast<std::size_t>(index);
    export_->noteSaved(index, catalogue->entries()[i].label_path);
    window_->changeScanState(index, [](ScanState& state) { state.noteSaved(); });
    followLabelFile(index, saved.toStdString());
  }
}

void EditingSession::noteReloadedLabelFiles(const QStringList& label_paths) {
  if (!window_->catalogue()) return;
  for (const QString& reloaded : label_paths) {
    const int index = indexOfLabelFile(reloaded.toStdString());
    if (index < 0) continue;
    window_->changeScanState(index, [](ScanState& state) { state.labelled = true; });
    followLabelFile(index, reloaded.toStdString());
  }
}

void EditingSession::followLabelFile(int index, const std::string& label_path) {
  const AnnotationDocument* doc = controller_->document();
  if (index == window_->currentIndex() && doc &&
      AnnotationRegistry::keyOf(doc->labelPath()) == AnnotationRegistry::keyOf(label_path)) {
    // The scan on screen is that file's (shared) document: only the cache needs its labels.
    cacheDocumentLabels();
    return;
  }
  // A cached copy (or a document of another file) follows the file unless it has edits of
  // its own: then its next save finds the file changed and asks.
  if (index != window_->currentIndex() || !controller_->isDirty()) reloadLabelsFromDisk(index);
}

void EditingSession::cacheDocumentLabels() {
  const AnnotationDocument* doc = controller_->document();
  const ViewedScanPtr& current = window_->currentScan();
  if (!doc || !current) return;
  auto fresh = std::make_shared<ViewedScan>(*current);
  fresh->labels = doc->labels();
  fresh->labels_blank = false;
  window_->replaceCurrentScan(fresh);
}

bool EditingSession::keepLabelsOnDisk() {
  AnnotationDocument* doc = controller_->document();
  if (!doc || !window_->currentScan()) return false;
  // One undo step on the shared document: every window showing the scan follows it.
  if (!controller_->check(doc->keepLabelsOnDisk())) return false;
  cacheDocumentLabels();
  window_->changeScanState(window_->currentIndex(),
                           [](ScanState& state) { state.labelled = true; });
  refreshEditingPanels();
  return true;
}

void EditingSession::reloadLabelsFromDisk(int index) {
  const ScanCatalogue* catalogue = window_->catalogue();
  if (!catalogue || index < 0 || index >= static_cast<int>(catalogue->size())) return;
  const bool on_screen = index == window_->currentIndex();
  ViewedScanPtr base = on_screen ? window_->currentScan() : window_->loader()->cached(index);
  if (!base) return;  // not loaded: the next load reads the file anyway
  auto fresh = std::make_shared<ViewedScan>(*base);
  Result<PanopticLabels> read = readLabelFile(fresh->entry.label_path, fresh->pointCount());
  if (!read) {
    window_->errors()->report(QString::fromStdString(fresh->entry.label_path),
                              QString::fromStdString(read.message()));
    return;
  }
  fresh->labels = std::move(*read);
  fresh->labels_blank = false;
  window_->loader()->replace(index, fresh);
  window_->changeScanState(index, [](ScanState& state) { state.labelled = true; });
  if (!on_screen) return;
  controller_->close(true);
  window_->replaceCurrentScan(fresh);
  openDocument();
  const bool dirty = controller_->isDirty();  // another window may hold edits of this file
  window_->changeScanState(index, [dirty](ScanState& state) { state.edited = dirty; });
  window_->recolour();
}

}  // namespace lps
