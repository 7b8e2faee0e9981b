#pragma once
// Click-to-segment in the aggregation window (K): the same clicks as in the main window
// (widgets/assist/ClickSegmenting.h) on the drawn points of the window, one per 0.15 m voxel.
// The graph joins the drawn points (built on a worker thread when the tool is switched on or
// the scans arrive, a few seconds for 20 scans), with each scan's ground (segmentGround) as the
// region prior. Click: add; Ctrl+click: remove; Enter: one new instance with a sequence id (the
// voxels expand to all their points, one undo step over the scans, as a Shift+stroke does); Esc
// discards the clicks (it closes the window only while the tool is off). Another tool
// discards them too. There is no Shift+Enter: the window does not extend instances across
// scans.

#include <QObject>

#include "widgets/cloudview/PointCloudView.h"

class QAction;

namespace lps {

class AggregateWindow;
class ClickSelection;

class AggregateClickSegmenting : public QObject {
  Q_OBJECT
 public:
  static AggregateClickSegmenting* install(AggregateWindow* window);
  static AggregateClickSegmenting* of(AggregateWindow* window);

  void setActive(bool on);
  bool isActive() const { return active_; }
  bool isReady() const;
  // A click on drawn point `display_point`.
  void click(uint32_t display_point, bool positive);
  ClickSelection* session() const { return session_; }
  bool commit();   // Enter
  void discard();  // Esc
  QAction* toolAction() const { return tool_; }

 private:
  explicit AggregateClickSegmenting(AggregateWindow* window);
  void prepare();
  void showSelection();

  AggregateWindow* window_;
  ClickSelection* session_;
  bool active_ = false;
  QAction* tool_ = nullptr;
  QAction* commit_ = nullptr;
  QAction* discard_ = nullptr;
};

}  // namespace lps
