#pragma once
// The editing half of the main window: the annotation controller of the scan on screen, the
// palette, instance and filter docks, the tools and their settings, saving (with the
// unsaved-changes, changed-on-disk and recovery questions), the documents shared with other
// windows, and Export. The window lays out the views and shows scans; it asks the session to open
// a scan's document, to resolve unsaved edits before it leaves one, and colours the views by the
// document's labels. EditingSession.cpp: tools, panels, actions; EditingSessionDocuments.cpp:
// opening, saving, reloading and the shared documents.

#include <QObject>
#include <QString>
#include <QStringList>
#include <map>
#include <memory>
#include <string>

#include "model/annotation/AnnotationDocument.h"
#include "model/annotation/AnnotationRegistry.h"
#include "widgets/editing/EditTool.h"

class QTimer;

namespace lps {

class AnnotationController;
class ClassPaletteDock;
class EditedScansExport;
class EditFilterDock;
class InstancePanelDock;
class StudioHost;
class ToolStrokes;

class EditingSession : public QObject {
  Q_OBJECT
 public:
  // Adds the docks and wires the tools of `window` (once per window).
  static EditingSession* install(StudioHost* window);

  AnnotationController* controller() const { return controller_; }
  ClassPaletteDock* palette() const { return palette_; }
  InstancePanelDock* instancePanel() const { return instance_panel_; }
  EditFilterDock* editFilters() const { return edit_filters_; }
  // The documents of the scans the window and the aggregation windows it opens show.
  const std::shared_ptr<AnnotationRegistry>& registry() const { return registry_; }
  // True while the instance list and class counts wait for their debounced refresh after an
  // edit (tests wait for false instead of sleeping).
  bool panelsPending() const;

  void setEditTool(EditTool tool);
  EditTool editTool() const { return edit_tool_; }
  void setBrushRadius(float pixels);  // range-image pixels; the 3D brush uses 4x screen pixels
  float brushRadius() const { return tools_.brush_radius; }
  // 3D tools: only the points the rendered depth shows (true) or every point under the shape.
  void setVisibleOnly(bool on);
  bool visibleOnly() const { return tools_.visible_only; }
  // Range-image tools: also the points hidden behind a pixel within the range tolerance.
  void setIncludeHidden(bool on);
  bool includeHidden() const { return tools_.include_hidden; }

  // --- EditingSessionDocuments.cpp ------------------------------------------------------------
  // A document for the window's current scan (its labels, else its prediction, else blank).
  void openDocument();
  bool resolveUnsavedChanges();  // false: the user cancelled (or saving failed)
  bool saveLabels();
  // While `reason` is not empty, the open scan is read-only: every edit (through its document)
  // and every save of it is refused with `reason` in the status bar (another process holds the
  // scan's lock: widgets/workflow/ProjectReview).
  void setReadOnly(const QString& reason);
  const QString& readOnlyReason() const { return save_blocked_; }
  // Saves into another dataset folder (DATASET/sequences/NN/labels/NNNNNN.label).
  bool saveLabelsToDataset(const QString& dataset_folder);
  // Writes the scans edited in this session (of the current scan's sequence) in SemanticKITTI
  // layout under `folder`, off the UI thread; exportFinished follows.
  bool exportEditedScans(const QString& folder);
  bool exportRunning() const;
  // Label files of dataset scans saved by another window (the aggregation window): they are
  // edited scans for Export. Paths that are no scan's label file are ignored.
  void noteSavedLabelFiles(const QStringList& label_paths);
  // Label files another window reloaded into their shared documents (keep theirs there): the
  // cache follows them, as after noteSavedLabelFiles, without counting them as saved edits.
  void noteReloadedLabelFiles(const QStringList& label_paths);
  // "Keep theirs" on the scan on screen: its document takes the labels in its label file
  // (AnnotationDocument::keepLabelsOnDisk, one undo step; other windows sharing the document
  // follow) and the cache holds them. Also after a lock taken again (ProjectReview::retryLock).
  // False when refused (reported).
  bool keepLabelsOnDisk();
  // Re-reads scan `index`'s label file into the cache, and into the views and a fresh document
  // when it is the scan on screen (its unsaved edits and journal are dropped).
  void reloadLabelsFromDisk(int index);

  // The instance list, class counts and boxes from the document (now, not debounced).
  void refreshEditingPanels();
  // Undo/Redo names, Save enabled, the window's modified mark (after the window's actions exist).
  void updateHistoryActions();

 signals:
  void editToolChanged(lps::EditTool tool);
  void exportFinished(bool ok, QString message);

 private:
  explicit EditingSession(StudioHost* window);
  void createEditing();
  void connectInstancePanel();
  void updateToolInfo();  // the status bar's active tool and brush radius
  void frameInstance(const InstanceRef& instance);
  void runInstanceOperation(const Status& status);
  // EditingSessionDocuments.cpp
  // The answer to a label file that changed on disk (StudioOptions::disk_change_answer).
  QString askAboutDiskChange(const QString& label_path);
  // Another window edited a shared document: the navigator marks its scan edited.
  void onSharedDocumentChanged(const std::string& label_path, const DocumentChange& change);
  int indexOfLabelFile(const std::string& label_path) const;
  // Scan `index` follows its label file `label_path` after another window wrote or reloaded it:
  // the scan on screen's cache takes its document's labels, other cached scans re-read it.
  void followLabelFile(int index, const std::string& label_path);
  // The cache of the scan on screen takes its document's labels (shown when the user comes
  // back to it).
  void cacheDocumentLabels();

  StudioHost* window_;
  std::shared_ptr<AnnotationRegistry> registry_ = std::make_shared<AnnotationRegistry>();
  AnnotationController* controller_ = nullptr;
  ClassPaletteDock* palette_ = nullptr;
  InstancePanelDock* instance_panel_ = nullptr;
  EditFilterDock* edit_filters_ = nullptr;
  ToolStrokes* strokes_ = nullptr;
  EditedScansExport* export_ = nullptr;
  QTimer* panel_refresh_ = nullptr;
  EditTool edit_tool_ = EditTool::kNavigate;
  ToolSettings tools_;
  QString save_blocked_;
  // Label file key (AnnotationRegistry::keyOf) -> catalogue index, built on first use for the
  // catalogue of that path and size: canonical paths cost a file-system call each.
  mutable std::map<std::string, int> label_file_index_;
  mutable std::string label_file_index_of_;
};

}  // namespace lps
