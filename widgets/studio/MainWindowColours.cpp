// The colours of the views: by the colour mode, the document's labels (patched per edit), the
// pre-labelling overlay, the class panel and the edit filters, and the Colour-by actions.

#include "model/viewing/ClassVisibility.h"
#include "model/viewing/ColourPatch.h"
#include "model/viewing/EditFilters.h"
#include "widgets/classes/ClassPanelDock.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/editing/EditFilterDock.h"
#include "widgets/editing/EditingSession.h"
#include "widgets/rangeview/RangeImageView.h"
#include "widgets/studio/LegendContent.h"
#include "widgets/studio/MainWindow.h"
#include "widgets/studio/RangeImagePanel.h"

namespace lps {

void MainWindow::recolour() {
  if (!current_) return;
  // While editing, the document's labels are the ones on screen.
  const AnnotationDocument* doc = editing()->document();
  const PanopticLabels* labels = doc ? &doc->labels() : current_->displayedLabels();
  const bool override_labels = display_labels_ &&
                               display_labels_->size() == current_->pointCount() &&
                               (mode_ == ColourMode::kSemantic || mode_ == ColourMode::kInstance);
  point_colours_ = colourPoints(mode_, *current_, override_labels ? display_labels_.get() : labels,
                                schema_, colouring_);
  editable_ = editablePoints(current_->scan, labels, class_panel_->visibility(),
                             session_->editFilters()->filters());
  if (display_mask_.size() == editable_.size()) {
    for (std::size_t i = 0; i < editable_.size(); ++i) editable_[i] &= display_mask_[i];
  }
  editing()->setEditable(editable_);
  const RangeImage& image = current_->image;
  range_panel_->view()->setImage(pixelColours(image, point_colours_, editable_), image.height(),
                                 image.width());
  fillLegend(*range_panel_->legend(), mode_, *current_, schema_, colouring_);
  cloud_view_->setPointColours(point_colours_);
  cloud_view_->setVisiblePoints(editable_);
  cloud_view_->requestRender();
  updateCursorInfo();  // the hovered point's colour, labels or visibility may have changed
}

void MainWindow::setColourMode(ColourMode mode) {
  if (current_ && !colourModeAvailable(mode, *current_)) return;
  mode_ = mode;
  if (mode_actions_.count(mode)) mode_actions_[mode]->setChecked(true);
  recolour();
  emit colourModeChosen(mode);
}

bool MainWindow::isColourModeEnabled(ColourMode mode) const {
  auto it = mode_actions_.find(mode);
  return it != mode_actions_.end() && it->second->isEnabled();
}

void MainWindow::updateModeActions() {
  for (auto& [mode, action] : mode_actions_) {
    const bool available = current_ && colourModeAvailable(mode, *current_);
    action->setEnabled(available);
    // "(needs a model)" only while it does.
    action->setText(colourModeActionText(mode, available));
    if (mode == mode_) action->setChecked(true);
  }
}

void MainWindow::setDisplayOverride(std::shared_ptr<const PanopticLabels> labels,
                                    std::vector<uint8_t> mask) {
  display_labels_ = std::move(labels);
  display_mask_ = std::move(mask);
  recolour();
}

void MainWindow::onLabelsChanged(const std::vector<uint32_t>& points) {
  const AnnotationDocument* doc = editing()->document();
  if (!current_ || !doc || point_colours_.size() != current_->pointCount()) return;
  if (display_labels_ || !display_mask_.empty()) {
    recolour();  // an overlay (prediction preview) decides the colours: redraw it whole
    return;
  }
  const ColourPatch patch = patchColours(
      mode_, *current_, doc->labels(), points, schema_, colouring_, class_panel_->visibility(),
      session_->editFilters()->filters(), point_colours_, editable_);
  cloud_view_->updatePointColours(patch.points, patch.point_colours);
  if (patch.visibility_changed) {
    cloud_view_->setVisiblePoints(editable_);
    editing()->setEditable(editable_);
  }
  rangeView()->setPixelColours(patch.pixels, patch.pixel_colours);
  cloud_view_->requestRender();
  updateCursorInfo();  // the hovered pixel may have just changed class
}

}  // namespace lps
