#include "widgets/assist/LabelCarrying.h"

#include <QAction>
#include <QFutureWatcher>
#include <QLocale>
#include <QMenu>
#include <QtConcurrent/QtConcurrent>
#include <filesystem>
#include <optional>

#include "model/assist/CarryOverPlan.h"
#include "model/assist/LabelCarryOver.h"
#include "model/assist/ScanIcp.h"
#include "model/io/SemanticKittiDataset.h"
#include "widgets/editing/AnnotationController.h"
#include "widgets/editing/EditingSession.h"
#include "widgets/window/StudioHost.h"
#include "widgets/window/StudioStatusBar.h"

namespace lps {

struct LabelCarrying::Outcome {
  ViewedScanPtr target;  // the scan carried onto
  std::string source_name;
  CarriedLabels carried;
  bool by_poses = false;
  QString error;  // non-empty: nothing was carried
};

namespace {

struct SourceScan {
  Scan scan;
  PanopticLabels labels;
};

std::string scanName(const ScanEntry& entry) { return entry.sequence + "/" + entry.frame; }

// Off the UI thread. `shared` is the document a window holds for the source, else null (its
// label file is read).
std::shared_ptr<LabelCarrying::Outcome> carryOnto(const std::string& root,
                                                  const ScanEntry& source_entry,
                                                  ViewedScanPtr target,
                                                  std::shared_ptr<const SourceScan> shared,
                                                  std::shared_ptr<LabelCarrying::Outcome> out) {
  out->target = target;
  out->source_name = scanName(source_entry);
  auto failed = [&out](const std::string& message) {
    out->error = QString::fromStdString(message);
    return out;
  };
  const ScanEntry& target_entry = target->entry;
  auto dataset = SemanticKittiDataset::open(root, {target_entry.sequence});
  if (!dataset) return failed(dataset.message());
  const SequenceInfo* info = dataset->sequence(target_entry.sequence);
  if (!info) return failed("sequence " + target_entry.sequence + " is not in " + root);
  auto indexOf = [info](const std::string& frame) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < info->scans.size(); ++i) {
      if (info->scans[i].frame == frame) return i;
    }
    return std::nullopt;
  };
  const auto source_index = indexOf(source_entry.frame);
  const auto target_index = indexOf(target_entry.frame);
  if (!source_index || !target_index) {
    return failed(info->folder + " no longer lists " + out->source_name + " or " +
                  scanName(target_entry));
  }

  std::shared_ptr<const SourceScan> source = shared;
  if (!source) {
    std::error_code ec;
    if (!std::filesystem::exists(source_entry.label_path, ec)) {
      return failed(out->source_name + " has no labels (" + source_entry.label_path +
                    "): label and save it first");
    }
    auto scan = SemanticKittiDataset::loadScan(source_entry);
    if (!scan) return failed(scan.message());
    auto labels = SemanticKittiDataset::loadLabels(source_entry, scan->size());
    if (!labels) return failed(labels.message());
    source = std::make_shared<const SourceScan>(SourceScan{std::move(*scan), std::move(*labels)});
  }

  auto from_poses =
      sourceToTargetInSequence(*dataset, target_entry.sequence, *source_index, *target_index);
  if (!from_poses) return failed(from_poses.message());
  out->by_poses = from_poses->has_value();
  const Eigen::Matrix4d source_to_target =
      out->by_poses ? **from_poses : registerScans(source->scan, target->scan).source_to_target;
  out->carried = carryLabels(source->scan, source->labels, target->scan, source_to_target);
  return out;
}

}  // namespace

LabelCarrying* LabelCarrying::install(StudioHost* window, QMenu* menu) {
  if (LabelCarrying* existing = of(window)) return existing;
  return new LabelCarrying(window, menu);
}

LabelCarrying* LabelCarrying::of(StudioHost* window) {
  return window->findChild<LabelCarrying*>("LabelCarrying", Qt::FindDirectChildrenOnly);
}

LabelCarrying::LabelCarrying(StudioHost* window, QMenu* menu) : QObject(window), window_(window) {
  setObjectName("LabelCarrying");
  carry_ = new QAction(tr("&Carry labels from the previous scan"), window);
  carry_->setShortcut(QKeySequence(tr("Ctrl+Shift+C")));
  replace_ = new QAction(tr("Carry labels from the previous scan, &replacing this scan's"), window);
  window->addAction(carry_);  // the key works in either pane
  menu->addSeparator();
  menu->addActions({carry_, replace_});
  connect(carry_, &QAction::triggered, this, [this] { carryFromPrevious(false); });
  connect(replace_, &QAction::triggered, this, [this] { carryFromPrevious(true); });
  watcher_ = new QFutureWatcher<std::shared_ptr<Outcome>>(this);
  connect(watcher_, &QFutureWatcherBase::finished, this, &LabelCarrying::onCarried);
}

bool LabelCarrying::isRunning() const { return watcher_->isRunning(); }

bool LabelCarrying::carryFromPrevious(bool replace_labelled) {
  StudioStatusBar* status = window_->studioStatusBar();
  const ViewedScanPtr target = window_->editing()->scan();
  const ScanCatalogue* catalogue = window_->catalogue();
  const int index = window_->currentIndex();
  if (isRunning()) {
    status->setWarning(tr("labels are being carried already"));
    return false;
  }
  if (!target || !window_->editing()->document() || !catalogue || !catalogue->isDataset() ||
      index < 0) {
    status->setWarning(tr("carrying labels needs a scan of a dataset sequence"));
    return false;
  }
  if (index == 0 || catalogue->entry(index - 1).sequence != target->entry.sequence) {
    status->setWarning(tr("%1 is the first scan of its sequence: no labels to carry")
                           .arg(QString::fromStdString(scanName(target->entry))));
    return false;
  }
  const ScanEntry source_entry = catalogue->entry(index - 1);
  // A window's open document of the source has the latest edits, saved or not.
  std::shared_ptr<const SourceScan> shared;
  if (auto doc = window_->session()->registry()->find(source_entry.label_path)) {
    shared = std::make_shared<const SourceScan>(SourceScan{doc->scan(), doc->labels()});
  }
  auto outcome = std::make_shared<Outcome>();
  replace_labelled_ = replace_labelled;
  status->showMessage(
      tr("Carrying labels from %1...").arg(QString::fromStdString(scanName(source_entry))));
  watcher_->setFuture(
      QtConcurrent::run(carryOnto, catalogue->path(), source_entry, target, shared, outcome));
  return true;
}

void LabelCarrying::onCarried() {
  const std::shared_ptr<Outcome> outcome = watcher_->result();
  const QString source = QString::fromStdString(outcome->source_name);
  if (!outcome->error.isEmpty()) return finish(false, outcome->error);
  AnnotationController* editing = window_->editing();
  AnnotationDocument* doc = editing->document();
  if (!doc || editing->scan() != outcome->target) {
    return finish(false, tr("another scan is shown now: nothing carried"));
  }
  const CarryOverPlan plan =
      planCarryOver(outcome->carried.labels, doc->labels(), replace_labelled_, editing->editable());
  const QString how = outcome->by_poses ? tr("poses") : tr("ICP, the sequence has no poses");
  const QLocale locale;
  QString kept;
  if (plan.kept_labelled > 0) {
    kept =
        tr("; %1 points kept their own label").arg(locale.toString(qulonglong(plan.kept_labelled)));
  }
  if (plan.points.empty()) {
    return finish(false, tr("nothing to carry from %1 (%2)%3").arg(source, how, kept));
  }
  const std::string name = "Carry labels from " + outcome->source_name;
  if (!editing->check(doc->adoptLabels(plan.points, plan.labels, Provenance::kPseudo, name))) {
    return finish(false, tr("carrying from %1 failed").arg(source));
  }
  finish(true, tr("Carried labels from %1 to %2 points (%3); %4 points got none (no labelled "
                  "point close enough, or a moving object)%5")
                   .arg(source)
                   .arg(locale.toString(qulonglong(plan.points.size())))
                   .arg(how)
                   .arg(locale.toString(qulonglong(doc->size() - outcome->carried.carried_points)))
                   .arg(kept));
}

void LabelCarrying::finish(bool applied, const QString& message) {
  StudioStatusBar* status = window_->studioStatusBar();
  if (applied) {
    status->showMessage(message);
  } else {
    status->clearMessage();
    status->setWarning(message);
  }
  emit finished(applied, message);
}

}  // namespace lps
