#pragma once
// "Carry labels from the previous scan" in the window (Assist menu, Ctrl+Shift+C): the labels of
// the scan before the one on screen in its sequence (the document another window holds for it,
// else its label file) are carried onto this scan by model/assist/LabelCarryOver.h, registered
// by the sequence's poses where it has them and by ICP otherwise, as `lps propagate` does. Moving
// objects are not carried. Points something was carried to change in one undo step; points that
// already have a class keep it (the "replacing" action overwrites them), uncarried points keep
// what they have. Loading, registration and the carry run off the UI thread.

#include <QObject>
#include <QString>
#include <memory>

class QAction;
class QMenu;
template <typename T>
class QFutureWatcher;

namespace lps {

class StudioHost;

class LabelCarrying : public QObject {
  Q_OBJECT
 public:
  // Adds the actions to `menu` (once per window).
  static LabelCarrying* install(StudioHost* window, QMenu* menu);
  static LabelCarrying* of(StudioHost* window);  // the installed one, or null

  // Starts the carry onto the scan on screen; false (and the reason in the status bar) when it
  // cannot start: no dataset scan, no previous scan in the sequence, or one already running.
  // `finished` follows a start.
  bool carryFromPrevious(bool replace_labelled = false);
  bool isRunning() const;

  QAction* carryAction() const { return carry_; }
  QAction* replaceAction() const { return replace_; }

 signals:
  // `applied`: the labels changed (one undo step); `message` is what the status bar shows.
  void finished(bool applied, QString message);

 public:
  struct Outcome;  // what the worker hands back

 private:
  LabelCarrying(StudioHost* window, QMenu* menu);
  void onCarried();
  void finish(bool applied, const QString& message);

  StudioHost* window_;
  QFutureWatcher<std::shared_ptr<Outcome>>* watcher_ = nullptr;
  QAction* carry_ = nullptr;
  QAction* replace_ = nullptr;
  bool replace_labelled_ = false;  // of the carry running
};

}  // namespace lps
