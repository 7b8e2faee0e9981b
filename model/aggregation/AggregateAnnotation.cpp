#include "model/aggregation/AggregateAnnotation.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "model/annotation/MovingClasses.h"
#include "model/io/LabelFile.h"

namespace lps {

Result<AggregateAnnotation> AggregateAnnotation::open(const SequenceAggregate& aggregate,
                                                      LabelSchema schema) {
  AggregateAnnotation group;
  group.aggregate_ = &aggregate;
  group.schema_ = schema;
  group.documents_.reserve(aggregate.scanCount());
  for (std::size_t s = 0; s < aggregate.scanCount(); ++s) {
    const ScanEntry& entry = aggregate.entry(s);
    const std::size_t n = aggregate.scan(s).size();
    PanopticLabels labels(n, 0);
    std::error_code ec;
    if (!entry.label_path.empty() && std::filesystem::exists(entry.label_path, ec)) {
      auto read = readLabelFile(entry.label_path, n);
      if (!read) return read.error();
      labels = std::move(*read);
    }
    const PanopticLabels read = labels;
    auto doc = AnnotationDocument::create(aggregate.sharedScan(s), std::move(labels), schema,
                                          entry.label_path);
    if (!doc) return doc.error();
    // The file may have been saved again between reading it and stamping it in create: the
    // stamp must be of what was read, so that the save's on-disk check sees that write.
    if (!entry.label_path.empty()) doc->noteLabelsWereRead(read);
    group.documents_.push_back(std::make_shared<AnnotationDocument>(std::move(*doc)));
  }
  group.read_only_.assign(group.documents_.size(), std::string());
  return group;
}

bool AggregateAnnotation::isThing(uint32_t semantic) const {
  return schema_.isThing(schema_.toLearning(semantic));
}

uint32_t AggregateAnnotation::labelOf(uint32_t aggregate_index) const {
  const ScanPointRef ref = aggregate_->locate(aggregate_index);
  return documents_[ref.scan]->labels().raw(ref.point);
}

std::vector<uint32_t> AggregateAnnotation::aggregateLabels() const {
  std::vector<uint32_t> labels;
  labels.reserve(aggregate_->size());
  for (const auto& doc : documents_) {
    labels.insert(labels.end(), doc->labels().values().begin(), doc->labels().values().end());
  }
  return labels;
}

Status AggregateAnnotation::shareDocuments(AnnotationRegistry& registry) {
  if (!steps_.empty()) return badInput("share the scans' documents before editing them");
  std::vector<std::shared_ptr<AnnotationDocument>> shared;
  shared.reserve(documents_.size());
  for (const auto& doc : documents_) {
    auto held = registry.adopt(doc);
    if (!held) return held.error();
    shared.push_back(std::move(*held));
  }
  documents_ = std::move(shared);
  return Status::ok();
}

void AggregateAnnotation::setScanReadOnly(std::size_t scan, std::string reason) {
  read_only_[scan] = std::move(reason);
}

std::vector<std::size_t> AggregateAnnotation::readOnlyScans() const {
  std::vector<std::size_t> scans;
  for (std::size_t s = 0; s < read_only_.size(); ++s) {
    if (isScanReadOnly(s)) scans.push_back(s);
  }
  return scans;
}

// --- group steps ---------------------------------------------------------------------------

Status AggregateAnnotation::applyToScans(const std::string& name,
                                         const std::vector<std::vector<uint32_t>>& by_scan,
                                         const ScanEdit& edit) {
  GroupStep step{name, {}};
  auto roll_back = [&]() {
    for (auto it = step.scans.rbegin(); it != step.scans.rend(); ++it) {
      documents_[it->scan]->undo();
    }
  };
  std::optional<std::size_t> skipped;  // the first read-only scan the edit had points in
  bool editable_points = false;
  for (std::size_t s = 0; s < by_scan.size() && s < documents_.size(); ++s) {
    if (by_scan[s].empty()) continue;
    if (isScanReadOnly(s)) {
      if (!skipped) skipped = s;
      continue;
    }
    editable_points = true;
    AnnotationDocument& doc = *documents_[s];
    const std::size_t before = doc.history().position();
    doc.beginStroke();
    const Status status = edit(doc, s, by_scan[s]);
    doc.endStroke();
    const bool stepped = doc.history().position() != before;
    // A document step drops that document's redo tail, so the group's redo tail is gone too.
    if (stepped) steps_.resize(position_);
    if (!status) {
      if (stepped) doc.undo();
      roll_back();
      return badInput("scan " + aggregate_->entry(s).frame + ": " + status.message());
    }
    if (stepped) step.scans.push_back({s, doc.history().position()});
  }
  if (!editable_points && skipped) {
    return badInput("scan " + aggregate_->entry(*skipped).frame +
                    " is read-only in this window: " + read_only_[*skipped]);
  }
  if (step.scans.empty()) return Status::ok();
  steps_.resize(position_);
  steps_.push_back(std::move(step));
  ++position_;
  ++revision_;
  return Status::ok();
}

Status AggregateAnnotation::undo() {
  if (!canUndo()) return badInput("nothing to undo");
  const GroupStep& step = steps_[position_ - 1];
  for (const ScanStep& s : step.scans) {
    if (documents_[s.scan]->history().position() != s.position_after) {
      return badInput("scan " + aggregate_->entry(s.scan).frame +
                      " was edited outside the aggregate; '" + step.name + "' cannot be undone");
    }
  }
  for (auto it = step.scans.rbegin(); it != step.scans.rend(); ++it) documents_[it->scan]->undo();
  --position_;
  ++revision_;
  return Status::ok();
}

Status AggregateAnnotation::redo() {
  if (!canRedo()) return badInput("nothing to redo");
  const GroupStep& step = steps_[position_];
  for (const ScanStep& s : step.scans) {
    const AnnotationDocument& doc = *documents_[s.scan];
    if (doc.history().position() + 1 != s.position_after || !doc.canRedo()) {
      return badInput("scan " + aggregate_->entry(s.scan).frame +
                      " was edited outside the aggregate; '" + step.name + "' cannot be redone");
    }
  }
  for (const ScanStep& s : step.scans) documents_[s.scan]->redo();
  ++position_;
  ++revision_;
  return Status::ok();
}

// --- edits ---------------------------------------------------------------------------------

Status AggregateAnnotation::assignClass(const std::vector<uint32_t>& points, uint32_t semantic) {
  return applyToScans("Assign " + schema_.rawName(semantic), aggregate_->splitByScan(points),
                      [&](AnnotationDocument& doc, std::size_t, const std::vector<uint32_t>& p) {
                        return doc.assignClass(p, semantic);
                      });
}

Result<uint32_t> AggregateAnnotation::createInstance(const std::vector<uint32_t>& points,
                                                     uint32_t thing_semantic) {
  if (!schema_.knowsRaw(thing_semantic) || !isThing(thing_semantic)) {
    return badInput(schema_.rawName(thing_semantic) + " (" + std::to_string(thing_semantic) +
                    ") is not a thing class; instances are made of thing classes");
  }
  const auto by_scan = aggregate_->splitByScan(points);
  if (std::all_of(by_scan.begin(), by_scan.end(), [](const auto& p) { return p.empty(); })) {
    return badInput("a new instance needs at least one point of the aggregate");
  }
  const auto id = freeSequenceId();
  if (!id) return badInput("all instance ids are used in this window");
  const Status status =
      applyToScans("New " + schema_.rawName(thing_semantic) + " " + std::to_string(*id), by_scan,
                   [&](AnnotationDocument& doc, std::size_t, const std::vector<uint32_t>& p) {
                     if (auto s = doc.assignClass(p, thing_semantic); !s) return s;
                     return doc.setInstanceId(p, *id);
                   });
  if (!status) return status.error();
  return *id;
}

Status AggregateAnnotation::setMoving(const std::vector<uint32_t>& points, bool moving) {
  return applyToScans(moving ? "Mark moving" : "Mark static", aggregate_->splitByScan(points),
                      [&](AnnotationDocument& doc, std::size_t, const std::vector<uint32_t>& p) {
                        return doc.setMoving(p, moving);
                      });
}

std::vector<std::vector<uint32_t>> AggregateAnnotation::instancePoints(uint32_t sequence_id) const {
  std::vector<std::vector<uint32_t>> by_scan(documents_.size());
  for (std::size_t s = 0; s < documents_.size(); ++s) {
    const PanopticLabels& labels = documents_[s]->labels();
    for (std::size_t i = 0; i < labels.size(); ++i) {
      if (labels.instance(i) == sequence_id && isThing(labels.semantic(i))) {
        by_scan[s].push_back(static_cast<uint32_t>(i));
      }
    }
  }
  return by_scan;
}

std::vector<std::size_t> AggregateAnnotation::scansWithInstance(uint32_t sequence_id) const {
  std::vector<std::size_t> scans;
  const auto by_scan = instancePoints(sequence_id);
  for (std::size_t s = 0; s < by_scan.size(); ++s) {
    if (!by_scan[s].empty()) scans.push_back(s);
  }
  return scans;
}

Status AggregateAnnotation::markInstanceMoving(uint32_t sequence_id, bool moving,
                                               const std::vector<std::size_t>& scans) {
  auto by_scan = instancePoints(sequence_id);
  if (!scans.empty()) {
    const std::set<std::size_t> wanted(scans.begin(), scans.end());
    for (std::size_t s = 0; s < by_scan.size(); ++s) {
      if (!wanted.count(s)) by_scan[s].clear();
    }
  }
  if (std::all_of(by_scan.begin(), by_scan.end(), [](const auto& p) { return p.empty(); })) {
    return badInput("instance " + std::to_string(sequence_id) + " has no points in these scans");
  }
  return applyToScans(
      (moving ? "Mark instance moving " : "Mark instance static ") + std::to_string(sequence_id),
      by_scan, [&](AnnotationDocument& doc, std::size_t, const std::vector<uint32_t>& p) {
        return doc.setMoving(p, moving);
      });
}

Status AggregateAnnotation::propagateInstanceClass(uint32_t sequence_id, uint32_t semantic) {
  if (!schema_.knowsRaw(semantic) || !isThing(semantic)) {
    return badInput(schema_.rawName(semantic) + " (" + std::to_string(semantic) +
                    ") is not a thing class; only things have instances");
  }
  const auto by_scan = instancePoints(sequence_id);
  if (std::all_of(by_scan.begin(), by_scan.end(), [](const auto& p) { return p.empty(); })) {
    return badInput("instance " + std::to_string(sequence_id) + " has no points in this window");
  }
  const uint32_t static_class = staticVariantOf(semantic).value_or(semantic);
  const uint32_t moving_class = movingVariantOf(static_class).value_or(static_class);
  return applyToScans(
      "Propagate " + schema_.rawName(semantic) + " to instance " + std::to_string(sequence_id),
      by_scan, [&](AnnotationDocument& doc, std::size_t, const std::vector<uint32_t>& p) {
        std::vector<uint32_t> still, moving;
        for (uint32_t i : p)
          (isMovingClass(doc.labels().semantic(i)) ? moving : still).push_back(i);
        if (auto s = doc.assignClass(still, static_class); !s) return s;
        if (auto s = doc.assignClass(moving, moving_class); !s) return s;
        // A class of another id space drops the id in assignClass; the track keeps it.
        return doc.setInstanceId(p, sequence_id);
      });
}

Result<std::size_t> AggregateAnnotation::linkInstances(const InstanceLinkingOptions& options) {
  std::vector<const PanopticLabels*> labels;
  for (const auto& doc : documents_) labels.push_back(&doc->labels());
  const InstanceLinks links = lps::linkInstances(*aggregate_, labels, schema_, options);
  // Per scan, the renames worked out on the labels before any of them is applied, so that
  // swapping two ids does not mix their points.
  std::vector<std::vector<std::pair<std::vector<uint32_t>, uint32_t>>> renames(documents_.size());
  std::vector<std::vector<uint32_t>> touched(documents_.size());
  std::size_t changed = 0;
  for (std::size_t s = 0; s < documents_.size(); ++s) {
    const PanopticLabels& scan_labels = documents_[s]->labels();
    std::map<ScanInstanceKey, std::vector<uint32_t>> members;
    for (std::size_t i = 0; i < scan_labels.size(); ++i) {
      const uint32_t semantic = scan_labels.semantic(i);
      const ScanInstanceKey key{instanceSpaceOf(semantic), scan_labels.instance(i)};
      const auto it = links.sequence_id[s].find(key);
      if (it != links.sequence_id[s].end() && it->second != key.second) {
        members[key].push_back(static_cast<uint32_t>(i));
      }
    }
    for (auto& [key, points] : members) {
      touched[s].insert(touched[s].end(), points.begin(), points.end());
      renames[s].emplace_back(std::move(points), links.sequence_id[s].at(key));
      ++changed;
    }
  }
  if (changed == 0) return std::size_t{0};
  const Status status =
      applyToScans("Link instances", touched,
                   [&](AnnotationDocument& doc, std::size_t s, const std::vector<uint32_t>&) {
                     for (const auto& [points, id] : renames[s]) {
                       if (auto st = doc.setInstanceId(points, id); !st) return st;
                     }
                     return Status::ok();
                   });
  if (!status) return status.error();
  return changed;
}

std::optional<uint32_t> AggregateAnnotation::freeSequenceId() const {
  std::vector<bool> used(kMaxInstanceId + 1, false);
  uint32_t largest = 0;
  for (const auto& doc : documents_) {
    for (uint32_t value : doc->labels().values()) {
      const uint32_t id = PanopticLabels::instanceOf(value);
      used[id] = true;
      largest = std::max(largest, id);
    }
  }
  if (largest < kMaxInstanceId) return largest + 1;
  for (uint32_t id = 1; id <= kMaxInstanceId; ++id) {
    if (!used[id]) return id;
  }
  return std::nullopt;
}

// --- saving --------------------------------------------------------------------------------

bool AggregateAnnotation::isDirty() const {
  return std::any_of(documents_.begin(), documents_.end(),
                     [](const auto& d) { return d->isDirty(); });
}

std::vector<std::size_t> AggregateAnnotation::dirtyScans() const {
  std::vector<std::size_t> scans;
  for (std::size_t s = 0; s < documents_.size(); ++s) {
    if (documents_[s]->isDirty()) scans.push_back(s);
  }
  return scans;
}

Status AggregateAnnotation::revertToSaved() {
  std::string problems;
  for (std::size_t s : dirtyScans()) {
    if (auto status = documents_[s]->revertToSaved(); !status) {
      problems += (problems.empty() ? "" : "; ") + status.message();
    }
  }
  if (!problems.empty()) return badInput("not discarded: " + problems);
  return Status::ok();
}

Result<std::size_t> AggregateAnnotation::save(const std::vector<std::size_t>& overwrite) {
  std::size_t saved = 0;
  std::string problems;
  for (std::size_t s : dirtyScans()) {
    const bool replace = std::find(overwrite.begin(), overwrite.end(), s) != overwrite.end();
    if (isScanReadOnly(s)) {
      problems += (problems.empty() ? "" : "; ") + documents_[s]->labelPath() +
                  " is read-only in this window (" + read_only_[s] + ")";
    } else if (auto status =
                   documents_[s]->save(replace ? AnnotationDocument::OnDiskChange::kOverwrite
                                               : AnnotationDocument::OnDiskChange::kRefuse);
               !status) {
      problems += (problems.empty() ? "" : "; ") + status.message();
    } else {
      ++saved;
    }
  }
  if (!problems.empty()) {
    return badInput("saved " + std::to_string(saved) + " scans, not saved: " + problems);
  }
  return saved;
}

Result<std::vector<std::size_t>> AggregateAnnotation::scansChangedOnDisk() const {
  std::vector<std::size_t> changed;
  for (std::size_t s : dirtyScans()) {
    if (isScanReadOnly(s)) continue;
    auto differs = documents_[s]->labelFileChangedOnDisk();
    if (!differs) return differs.error();
    if (*differs) changed.push_back(s);
  }
  return changed;
}

Status AggregateAnnotation::keepLabelsOnDisk(const std::vector<std::size_t>& scans) {
  GroupStep step{kKeepLabelsOnDiskStep, {}};
  std::string problems;
  for (std::size_t s : scans) {
    AnnotationDocument& doc = *documents_[s];
    const std::size_t before = doc.history().position();
    const Status status =
        isScanReadOnly(s)
            ? badInput(doc.labelPath() + " is read-only in this window (" + read_only_[s] + ")")
            : doc.keepLabelsOnDisk();
    if (!status) {
      // Unlike an edit, no roll back: the scans reloaded already stay in the group step, which
      // one Undo takes back.
      problems += (problems.empty() ? "" : "; ") + status.message();
    } else if (doc.history().position() != before) {
      step.scans.push_back({s, doc.history().position()});
    }
  }
  if (!step.scans.empty()) {
    steps_.resize(position_);  // a document step drops that document's redo tail
    steps_.push_back(std::move(step));
    ++position_;
    ++revision_;
  }
  if (!problems.empty()) return badInput("not reloaded: " + problems);
  return Status::ok();
}

Result<std::string> AggregateAnnotation::saveCopy(std::size_t scan) const {
  const std::string path = mineCopyPath(documents_[scan]->labelPath());
  if (auto s = writeLabelFile(path, documents_[scan]->labels()); !s) return s.error();
  return path;
}

}  // namespace lps
