#include "app/studio/StudioFeatures.h"

#include <QMenu>

#include "widgets/aggregation/AggregationMenu.h"
#include "widgets/assist/ClickSegmenting.h"
#include "widgets/assist/ClusterPicking.h"
#include "widgets/assist/GroundLabelling.h"
#include "widgets/assist/LabelCarrying.h"
#include "widgets/curation/CurationDock.h"
#include "widgets/review/ReviewDock.h"
#include "widgets/workflow/ProblemsDock.h"
#include "widgets/workflow/ProjectReview.h"
#ifdef LPS_WITH_INFERENCE
#include "widgets/prelabel/Prelabelling.h"
#endif

namespace lps {

void installStudioFeatures(MainWindow& window) {
  ProblemsDock::install(&window, window.editMenu());     // consistency checks, with quick fixes
  installAggregationAction(&window, window.viewMenu());  // the aggregated view of a window of scans

  QMenu* review = window.addFeatureMenu(MainWindow::tr("Re&view"), "ReviewMenu");
  ReviewDock::install(&window, review);     // failure review of a model's predictions
  CurationDock::install(&window, review);   // pseudo-label curation
  ProjectReview::install(&window, review);  // review state, scan locks: the project database
#ifdef LPS_WITH_INFERENCE
  Prelabelling::install(&window, window.modelMenu());  // predict, show, filter, accept labels
#endif

  QMenu* assist = window.addFeatureMenu(MainWindow::tr("A&ssist"));
  GroundLabelling::install(&window, assist);  // label the scan's ground in one step
  ClusterPicking::install(&window, assist);   // one click: an object cluster becomes an instance
  ClickSegmenting::install(&window, assist);  // positive / negative clicks select an object
  LabelCarrying::install(&window, assist);    // the previous scan's labels onto this one
}

}  // namespace lps
