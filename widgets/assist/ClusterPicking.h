#pragma once
// The cluster tool (Assist menu, C): while it is on, the object cluster under the cursor in the
// range image (model/assist/ObjectClusters.h, over the scan's non-ground points) is highlighted
// in the 3D view, and a click on a point makes its cluster a new instance of the palette class;
// Shift+click adds it to the active instance. Each click is one undo step. Clusters are
// computed once per scan shown, on the UI thread (tens of ms).

#include <QObject>
#include <vector>

#include "model/assist/ObjectClusters.h"
#include "model/viewing/ViewedScan.h"

class QAction;
class QMenu;

namespace lps {

class StudioHost;

class ClusterPicking : public QObject {
  Q_OBJECT
 public:
  static ClusterPicking* install(StudioHost* window, QMenu* menu);
  static ClusterPicking* of(StudioHost* window);

  void setActive(bool on);
  bool isActive() const { return active_; }
  // The points of the cluster `point` belongs to (empty for ground and noise points).
  std::vector<uint32_t> clusterOf(int32_t point);
  // What a click on `point` does; false when it is no cluster's or the edit was refused.
  bool pick(int32_t point, bool add_to_active);
  // The cluster shown under the cursor (empty when none).
  const std::vector<uint32_t>& preview() const { return preview_; }
  QAction* toolAction() const { return tool_; }

 private:
  ClusterPicking(StudioHost* window, QMenu* menu);
  const ObjectClusters* currentClusters();
  void onHover();
  void onPixelClicked(int pixel);

  StudioHost* window_;
  bool active_ = false;
  ViewedScanPtr clusters_of_;
  ObjectClusters clusters_;
  std::vector<std::vector<uint32_t>> members_;  // per cluster id - 1
  std::vector<uint32_t> preview_;
  QAction* tool_ = nullptr;
};

}  // namespace lps
