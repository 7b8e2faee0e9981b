#include "widgets/assist/GroundLabelling.h"

#include <QAction>
#include <QMenu>

#include "model/assist/GroundLabelPlan.h"
#include "model/schema/LabelSchema.h"
#include "widgets/editing/AnnotationController.h"
#include "widgets/window/StudioHost.h"
#include "widgets/window/StudioStatusBar.h"

namespace lps {

GroundLabelling* GroundLabelling::install(StudioHost* window, QMenu* menu) {
  if (GroundLabelling* existing = of(window)) return existing;
  return new GroundLabelling(window, menu);
}

GroundLabelling* GroundLabelling::of(StudioHost* window) {
  return window->findChild<GroundLabelling*>("GroundLabelling", Qt::FindDirectChildrenOnly);
}

GroundLabelling::GroundLabelling(StudioHost* window, QMenu* menu)
    : QObject(window), window_(window) {
  setObjectName("GroundLabelling");
  label_ = new QAction(tr("Label &ground with the palette class"), window);
  label_->setShortcut(QKeySequence(tr("G")));
  split_ =
      new QAction(tr("Label ground as road / sidewalk / terrain / parking (&prediction)"), window);
  split_->setShortcut(QKeySequence(tr("Shift+G")));
  for (QAction* a : {label_, split_}) window->addAction(a);  // keys work in either pane
  menu->addActions({label_, split_});
  connect(label_, &QAction::triggered, this, &GroundLabelling::labelGround);
  connect(split_, &QAction::triggered, this, &GroundLabelling::labelGroundByPrediction);
}

const GroundSegmentation* GroundLabelling::currentGround() {
  const ViewedScanPtr& scan = window_->currentScan();
  if (!scan) return nullptr;
  if (scan != ground_of_) {
    ground_ = segmentGround(scan->scan);
    ground_of_ = scan;
  }
  return &ground_;
}

bool GroundLabelling::labelGround() { return apply(false); }
bool GroundLabelling::labelGroundByPrediction() { return apply(true); }

bool GroundLabelling::apply(bool by_prediction) {
  AnnotationController* editing = window_->editing();
  AnnotationDocument* doc = editing->document();
  const GroundSegmentation* ground = currentGround();
  StudioStatusBar* status = window_->studioStatusBar();
  if (!doc || !ground || ground->is_ground.size() != doc->size()) {
    status->setWarning(tr("no scan to label"));
    return false;
  }
  const LabelSchema& schema = doc->schema();
  const uint32_t chosen = editing->currentClass();
  if (schema.isThing(schema.toLearning(chosen))) {
    status->setWarning(tr("ground needs a stuff class: pick one in the palette, not %1")
                           .arg(QString::fromStdString(schema.rawName(chosen))));
    return false;
  }
  const ViewedScanPtr& scan = window_->currentScan();
  const PanopticLabels* prediction = nullptr;
  if (by_prediction) {
    if (!scan->hasPrediction()) {
      status->setWarning(tr("no prediction of this scan: predict it or use G"));
      return false;
    }
    prediction = &*scan->prediction;
  }
  const GroundLabelPlan plan =
      planGroundLabels(ground->is_ground, chosen, prediction, editing->editable());
  const uint64_t before = doc->revision();
  const std::string name = by_prediction ? "Label ground (prediction)" : "Label ground";
  if (!editing->check(doc->adoptLabels(plan.points, plan.labels, Provenance::kManual, name))) {
    return false;
  }
  if (doc->revision() == before) {
    status->setWarning(tr("the ground is labelled like that already"));
    return false;
  }
  return true;
}

}  // namespace lps
