#pragma once
// What a studio window is told when it is made: its settings, its dialogs, the answers scripts
// and tests give instead of a dialog, and the editing session's autosave timing. Here rather than
// beside the main window so that the features (widgets/editing, widgets/aggregation, ...) read
// them without knowing the window.

#include <QString>
#include <cstddef>

#include "model/core/ChainedSetter.h"

namespace lps {

// The autosave journal of the document being edited (AnnotationController).
struct EditingOptions {
  double autosave_sync_seconds = 2.0;  // the journal is fsynced at most this often
  int autosave_timer_ms = 500;
  LPS_SETTER(autosaveSyncSeconds, autosave_sync_seconds)
  LPS_SETTER(autosaveTimerMs, autosave_timer_ms)
};

struct StudioOptions {
  bool use_settings = true;   // restore and save window state and recent datasets
  bool error_dialogs = true;  // tests switch the dialogs off and watch errorOccurred
  std::size_t cache_capacity = 8;
  // Answers for the editing prompts, so that tests and scripts never block on a dialog:
  // unsaved changes ("save", "discard", "cancel"; empty = ask) and a found autosave journal
  // ("recover", "discard"; empty = ask). Without error dialogs an empty answer keeps everything
  // as it is (cancel the switch, leave the journal), so nothing blocks and nothing is lost.
  QString unsaved_answer;
  QString recovery_answer;
  // A save finds the label file changed on disk since it was read (another window or program
  // wrote it): "theirs" (reload it, dropping the edits), "overwrite", "copy" (save the edits
  // beside it as NNNNNN.mine.label), "cancel"; empty = ask (without dialogs: cancel).
  QString disk_change_answer;
  LPS_SETTER(diskChangeAnswer, disk_change_answer)
  EditingOptions editing;
  LPS_SETTER(unsavedAnswer, unsaved_answer)
  LPS_SETTER(recoveryAnswer, recovery_answer)
  LPS_SETTER(editingOptions, editing)
  LPS_SETTER(useSettings, use_settings)
  LPS_SETTER(errorDialogs, error_dialogs)
  LPS_SETTER(cacheCapacity, cache_capacity)
};

}  // namespace lps
