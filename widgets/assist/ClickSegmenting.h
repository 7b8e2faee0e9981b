#pragma once
// The click-to-segment tool (Assist menu, K): while it is on, a click on a point in the range
// image or the 3D view is a positive click (the object there joins the selection), Ctrl+click a
// negative one (what is around it leaves the selection); after every click the selection
// (model/assist/ClickSegmentation.h) is shown as the window's selection in both views. Enter
// makes it a new instance of the palette class, Shift+Enter adds it to the active instance (one
// undo step either way); Esc, another scan or another tool discards the clicks.
//
// The point graph (model/assist/ScanPointGraph.h, about 1.5 s of CPU per real scan) is built on
// a worker thread when the tool is switched on or the scan changes while it is on; clicks made
// meanwhile wait and are answered when it is ready (the status bar says it is preparing). Where
// the scan has a prediction, its classes are regions of the graph beside the ground.

#include <QObject>
#include <memory>
#include <vector>

#include "model/viewing/ViewedScan.h"
#include "widgets/assist/ClickSelection.h"

class QAction;
class QMenu;

namespace lps {

class StudioHost;

class ClickSegmenting : public QObject {
  Q_OBJECT
 public:
  static ClickSegmenting* install(StudioHost* window, QMenu* menu);
  static ClickSegmenting* of(StudioHost* window);

  void setActive(bool on);
  bool isActive() const { return active_; }
  // True when the graph of the scan on screen is built (clicks are answered at once).
  bool isReady() const { return session_->isReady(); }
  // A click on `point`; positive adds, negative removes. Waits while the graph is built.
  void click(int32_t point, bool positive);
  const std::vector<Click>& clicks() const { return session_->clicks(); }
  // The points the clicks select (ascending); empty while the graph is being built.
  const std::vector<uint32_t>& selection() const { return session_->selection(); }
  // Enter / Shift+Enter: the selection becomes a new instance of the palette class or joins the
  // active instance, in one undo step; the clicks are then cleared. False when nothing changed.
  bool commit(bool add_to_active);
  void discard();  // Esc
  QAction* toolAction() const { return tool_; }

 private:
  ClickSegmenting(StudioHost* window, QMenu* menu);
  void prepare();  // the graph of the scan on screen
  void onViewClick(int32_t point);
  void showSelection();
  void showStatus();

  StudioHost* window_;
  ClickSelection* session_;
  bool active_ = false;
  QAction* tool_ = nullptr;
  QAction* commit_ = nullptr;
  QAction* commit_to_active_ = nullptr;
  // The scan (with or without a prediction) whose graph was last asked for: a click on the same
  // one needs no new graph key (a key holds one class per point).
  std::weak_ptr<const ViewedScan> prepared_for_;
};

}  // namespace lps
