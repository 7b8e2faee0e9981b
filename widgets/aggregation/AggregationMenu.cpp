#include "widgets/aggregation/AggregationMenu.h"

#include <QAction>
#include <QInputDialog>
#include <QMenu>
#include <QMessageBox>

#include "model/schema/LabelSchema.h"
#include "widgets/aggregation/AggregateWindow.h"
#include "widgets/editing/ClassPaletteDock.h"
#include "widgets/editing/EditingSession.h"
#include "widgets/window/StudioHost.h"
#include "widgets/workflow/ProjectReview.h"

namespace lps {
namespace {

constexpr int kDefaultWindowSize = 20;

void openAggregate(StudioHost* window) {
  const ScanCatalogue* catalogue = window->catalogue();
  if (!catalogue || !catalogue->isDataset() || window->currentIndex() < 0) {
    QMessageBox::information(window, QObject::tr("Aggregate scans"),
                             QObject::tr("Open a dataset with poses.txt and show a scan first."));
    return;
  }
  const ScanEntry& current = catalogue->entry(static_cast<std::size_t>(window->currentIndex()));
  std::size_t index = 0, count = 0;
  for (const ScanEntry& entry : catalogue->entries()) {
    if (entry.sequence != current.sequence) continue;
    if (entry.frame < current.frame) ++index;
    ++count;
  }
  bool ok = false;
  const int size = QInputDialog::getInt(
      window, QObject::tr("Aggregate scans"),
      QObject::tr("Scans from %1/%2 on (the sequence has %3):")
          .arg(QString::fromStdString(current.sequence), QString::fromStdString(current.frame))
          .arg(count),
      std::min<int>(kDefaultWindowSize, static_cast<int>(count)), 1, static_cast<int>(count), 1,
      &ok);
  if (!ok) return;
  const ScanRange range = windowStartingAt(index, static_cast<std::size_t>(size), count);
  // The main window's documents and scan locks are shared (one lock row per scan of this
  // process, counted per window), strokes start with its palette's class, and the
  // unsaved-changes and changed-on-disk questions get the main window's scripted answers.
  ProjectReview* review = ProjectReview::of(window);
  const StudioOptions& studio = window->options();
  // Without dialogs nobody can be asked: keep the edits, write nothing.
  const auto scripted = [&studio](const QString& answer) {
    return answer.isEmpty() && !studio.error_dialogs ? QString("cancel") : answer;
  };
  auto* aggregate =
      new AggregateWindow(window->schema(),
                          AggregateWindowOptions()
                              .registryToShare(window->session()->registry())
                              .scanLocks(review ? review->scanLocks() : nullptr)
                              .startClass(window->session()->palette()->currentClass())
                              .unsavedAnswer(scripted(studio.unsaved_answer))
                              .diskChangeAnswer(scripted(studio.disk_change_answer)),
                          window);
  aggregate->setObjectName("AggregateWindow");
  aggregate->setWindowFlag(Qt::Window);
  aggregate->setAttribute(Qt::WA_DeleteOnClose);
  // Scans saved here are edited scans of the dataset: Export includes them.
  QObject::connect(aggregate, &AggregateWindow::labelFilesSaved, window->session(),
                   &EditingSession::noteSavedLabelFiles);
  QObject::connect(aggregate, &AggregateWindow::labelFilesReloaded, window->session(),
                   &EditingSession::noteReloadedLabelFiles);
  aggregate->show();
  aggregate->openWindow(QString::fromStdString(catalogue->path()),
                        QString::fromStdString(current.sequence), range.first, range.last);
}

}  // namespace

QAction* installAggregationAction(StudioHost* window, QMenu* view_menu) {
  auto* action = new QAction(QObject::tr("&Aggregate scans..."), window);
  action->setObjectName("AggregateScansAction");
  action->setShortcut(QKeySequence(QObject::tr("Ctrl+Shift+A")));
  action->setToolTip(QObject::tr("Label a window of registered scans at once"));
  QObject::connect(action, &QAction::triggered, window, [window] { openAggregate(window); });
  view_menu->addSeparator();
  view_menu->addAction(action);
  return action;
}

}  // namespace lps
