#pragma once
// Where a scan stands in the annotation workflow. The marks hold together: a labelled scan can be
// predicted, saved in this session and edited again since. The files on disk tell `labelled`;
// the editing and model workflows set the others during a session.

#include <string>

namespace lps {

struct ScanState {
  bool labelled = false;   // a label file exists (found when the dataset opened, or saved since)
  bool predicted = false;  // a model's prediction of it came in this session
  bool edited = false;     // it has edits no save holds yet (made here, elsewhere or recovered)
  bool saved = false;      // saved in this session

  // A save wrote every edit to the label file.
  void noteSaved() {
    labelled = saved = true;
    edited = false;
  }
  bool operator==(const ScanState& o) const {
    return labelled == o.labelled && predicted == o.predicted && edited == o.edited &&
           saved == o.saved;
  }
  bool operator!=(const ScanState& o) const { return !(*this == o); }
};

// The marks in words, in the order labelled (or unlabelled), predicted, edited, saved:
// "labelled, predicted, edited (unsaved)".
std::string scanStateWords(const ScanState& state);

}  // namespace lps
