#pragma once
// "Label ground" in the window (Assist menu): the scan's ground points (model/assist/
// GroundSegmentation.h) get the palette class in one undo step (G), or, where the scan has a
// prediction, road / sidewalk / terrain / parking as the network says and the palette class
// elsewhere (Shift+G). Only points the edit filters leave editable change. The ground is
// computed once per scan shown (about 15 ms on one core), on the UI thread.

#include <QObject>
#include <memory>

#include "model/assist/GroundSegmentation.h"
#include "model/viewing/ViewedScan.h"

class QAction;
class QMenu;

namespace lps {

class StudioHost;

class GroundLabelling : public QObject {
  Q_OBJECT
 public:
  // Adds the actions to `menu` (once per window).
  static GroundLabelling* install(StudioHost* window, QMenu* menu);
  static GroundLabelling* of(StudioHost* window);  // the installed one, or null

  // One undo step on the current scan's document; false (and the reason in the status bar)
  // without a document, with a thing class in the palette, or when nothing would change.
  bool labelGround();
  bool labelGroundByPrediction();
  // The ground of the scan on screen; null when none is shown.
  const GroundSegmentation* currentGround();

  QAction* labelAction() const { return label_; }
  QAction* splitAction() const { return split_; }

 private:
  GroundLabelling(StudioHost* window, QMenu* menu);
  bool apply(bool by_prediction);

  StudioHost* window_;
  ViewedScanPtr ground_of_;  // the scan `ground_` belongs to
  GroundSegmentation ground_;
  QAction* label_ = nullptr;
  QAction* split_ = nullptr;
};

}  // namespace lps
