#include "widgets/review/ReviewMenu.h"

#include <QMenu>
#include <QMenuBar>

#include "widgets/curation/CurationDock.h"
#include "widgets/review/ReviewDock.h"
#include "widgets/studio/MainWindow.h"

namespace lps {

QMenu* reviewMenu(MainWindow* window) {
  if (auto* menu = window->menuBar()->findChild<QMenu*>("ReviewMenu")) return menu;
  QMenu* menu = window->menuBar()->addMenu(QObject::tr("Re&view"));
  menu->setObjectName("ReviewMenu");
  return menu;
}

void installModelWorkflowDocks(MainWindow* window) {
  ReviewDock::install(window);
  CurationDock::install(window);
}

}  // namespace lps
