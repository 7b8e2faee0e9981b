#include "widgets/assist/ClusterPicking.h"

#include <QAction>
#include <QApplication>
#include <QMenu>

#include "widgets/assist/GroundLabelling.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/editing/AnnotationController.h"
#include "widgets/editing/EditTool.h"
#include "widgets/editing/EditingSession.h"
#include "widgets/rangeview/RangeImageView.h"
#include "widgets/selection/ViewSelectionModel.h"
#include "widgets/window/StudioHost.h"
#include "widgets/window/StudioStatusBar.h"

namespace lps {

ClusterPicking* ClusterPicking::install(StudioHost* window, QMenu* menu) {
  if (ClusterPicking* existing = of(window)) return existing;
  return new ClusterPicking(window, menu);
}

ClusterPicking* ClusterPicking::of(StudioHost* window) {
  return window->findChild<ClusterPicking*>("ClusterPicking", Qt::FindDirectChildrenOnly);
}

ClusterPicking::ClusterPicking(StudioHost* window, QMenu* menu) : QObject(window), window_(window) {
  setObjectName("ClusterPicking");
  tool_ = new QAction(tr("&Cluster tool: click an object to make it an instance"), window);
  tool_->setShortcut(QKeySequence(tr("C")));
  tool_->setCheckable(true);
  window->addAction(tool_);
  menu->addAction(tool_);
  connect(tool_, &QAction::toggled, this, &ClusterPicking::setActive);
  // Connected after the window's own handlers: the preview replaces the hovered pixel's points.
  connect(window->selection(), &ViewSelectionModel::hoverChanged, this, &ClusterPicking::onHover);
  connect(window->rangeView(), &RangeImageView::pixelClicked, this,
          &ClusterPicking::onPixelClicked);
  connect(window->cloudView(), &PointCloudView::pointPicked, this, [this](int point) {
    if (active_ && point >= 0) {
      pick(point, QApplication::keyboardModifiers() & Qt::ShiftModifier);
    }
  });
}

void ClusterPicking::setActive(bool on) {
  active_ = on;
  if (tool_->isChecked() != on) tool_->setChecked(on);
  // Clicks must reach the tool, not a brush or lasso.
  if (on) window_->session()->setEditTool(EditTool::kNavigate);
  if (!on) preview_.clear();
  onHover();
}

const ObjectClusters* ClusterPicking::currentClusters() {
  const ViewedScanPtr& scan = window_->currentScan();
  if (!scan) return nullptr;
  if (scan != clusters_of_) {
    GroundLabelling* ground = GroundLabelling::of(window_);
    const GroundSegmentation* g = ground ? ground->currentGround() : nullptr;
    clusters_ = clusterObjects(scan->scan, g ? g->is_ground : std::vector<uint8_t>());
    members_.assign(clusters_.count, {});
    for (std::size_t i = 0; i < clusters_.cluster_of_point.size(); ++i) {
      const uint32_t c = clusters_.cluster_of_point[i];
      if (c) members_[c - 1].push_back(static_cast<uint32_t>(i));
    }
    clusters_of_ = scan;
  }
  return &clusters_;
}

std::vector<uint32_t> ClusterPicking::clusterOf(int32_t point) {
  const ObjectClusters* c = currentClusters();
  if (!c || point < 0 || static_cast<std::size_t>(point) >= c->cluster_of_point.size()) return {};
  const uint32_t id = c->cluster_of_point[point];
  return id ? members_[id - 1] : std::vector<uint32_t>();
}

bool ClusterPicking::pick(int32_t point, bool add_to_active) {
  AnnotationController* editing = window_->editing();
  StudioStatusBar* status = window_->studioStatusBar();
  std::vector<uint32_t> points = clusterOf(point);
  if (!editing->document() || points.empty()) {
    status->setWarning(tr("no object cluster there (ground or a stray point)"));
    return false;
  }
  if (add_to_active && !editing->activeInstance()) {
    status->setWarning(tr("no active instance to add the cluster to"));
    return false;
  }
  const uint64_t before = editing->document()->revision();
  editing->applyToPoints(add_to_active ? StrokeMode::kExtendInstance : StrokeMode::kNewInstance,
                         std::move(points));
  return editing->document()->revision() != before;
}

void ClusterPicking::onHover() {
  if (!active_) return;
  const std::vector<int32_t>& hovered = window_->selection()->hoveredPoints();
  preview_ = hovered.empty() ? std::vector<uint32_t>() : clusterOf(hovered.front());
  window_->cloudView()->setHighlightedPoints(
      std::vector<int32_t>(preview_.begin(), preview_.end()));
  window_->cloudView()->requestRender();
}

void ClusterPicking::onPixelClicked(int pixel) {
  if (!active_ || pixel < 0) return;
  const ViewedScanPtr& scan = window_->currentScan();
  if (!scan || pixel >= scan->image.pixelCount()) return;
  const int32_t point = scan->image.closestPoint(pixel);
  if (point >= 0) pick(point, QApplication::keyboardModifiers() & Qt::ShiftModifier);
}

}  // namespace lps
