// The edit operations of AnnotationDocument: validation and the label rules of each edit (see
// the header). Each builds a LabelDiff and hands it to commit().

#include <algorithm>
#include <cmath>

#include "model/annotation/AnnotationDocument.h"
#include "model/annotation/MovingClasses.h"
#include "model/annotation/PointComponents.h"

namespace lps {
namespace {

std::vector<uint32_t> sortedUnique(std::vector<uint32_t> points) {
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

Provenance provenanceOfEdit(uint32_t label) {
  return PanopticLabels::semanticOf(label) == 0 ? Provenance::kUnlabelled : Provenance::kManual;
}

}  // namespace

// --- validation ----------------------------------------------------------------------------

bool AnnotationDocument::isThing(uint32_t semantic) const {
  return schema_.isThing(schema_.toLearning(semantic));
}

Status AnnotationDocument::checkWritable() const {
  return read_only_reason_.empty() ? Status::ok() : badInput(read_only_reason_);
}

Status AnnotationDocument::checkPoints(const PointSet& points) const {
  for (uint32_t p : points) {
    if (p >= labels_.size()) {
      return badInput("point " + std::to_string(p) + " does not exist (the scan has " +
                      std::to_string(labels_.size()) + " points)");
    }
  }
  return Status::ok();
}

Status AnnotationDocument::checkClass(uint32_t semantic) const {
  if (semantic > 0xFFFFu || !schema_.knowsRaw(semantic)) {
    return badInput("class " + std::to_string(semantic) + " is not in the label schema " +
                    schema_.name());
  }
  return Status::ok();
}

Status AnnotationDocument::checkInstanceExists(const InstanceRef& instance) const {
  for (uint32_t value : labels_.values()) {
    if (isInstanceMember(value, instance)) return Status::ok();
  }
  return badInput("instance " + std::to_string(instance.id) + " of class " +
                  schema_.rawName(instance.semantic) + " has no points in this scan");
}

uint32_t AnnotationDocument::assignedLabel(uint32_t old_label, uint32_t semantic) const {
  if (!isThing(semantic)) return PanopticLabels::compose(semantic, 0);
  const bool same_space =
      instanceSpaceOf(PanopticLabels::semanticOf(old_label)) == instanceSpaceOf(semantic);
  return PanopticLabels::compose(semantic, same_space ? PanopticLabels::instanceOf(old_label) : 0);
}

template <class NewLabel>
LabelDiff AnnotationDocument::diffOver(const std::vector<uint32_t>& sorted_points,
                                       NewLabel new_label) const {
  LabelDiff diff;
  for (uint32_t p : sorted_points) {
    const uint32_t before = labels_.raw(p);
    const uint32_t after = new_label(before);
    diff.add({p, before, after, provenance_[p], provenanceOfEdit(after)});
  }
  return diff;
}

// --- edits ---------------------------------------------------------------------------------

Status AnnotationDocument::assignClass(const PointSet& points, uint32_t semantic) {
  if (auto s = checkWritable(); !s) return s;
  if (auto s = checkPoints(points); !s) return s;
  if (auto s = checkClass(semantic); !s) return s;
  commit("Assign " + schema_.rawName(semantic), diffOver(sortedUnique(points), [&](uint32_t old) {
           return assignedLabel(old, semantic);
         }));
  return Status::ok();
}

Result<uint32_t> AnnotationDocument::createInstance(const PointSet& points,
                                                    uint32_t thing_semantic) {
  if (auto s = checkWritable(); !s) return s.error();
  if (auto s = checkPoints(points); !s) return s.error();
  if (auto s = checkClass(thing_semantic); !s) return s.error();
  if (!isThing(thing_semantic)) {
    return badInput(schema_.rawName(thing_semantic) +
                    " is a stuff class; instances are made of thing classes");
  }
  if (points.empty()) return badInput("a new instance needs at least one point");
  const auto id = freeInstanceId(labels_, thing_semantic);
  if (!id) return badInput("all instance ids of " + schema_.rawName(thing_semantic) + " are used");
  const uint32_t label = PanopticLabels::compose(thing_semantic, *id);
  commit("New " + schema_.rawName(thing_semantic) + " instance",
         diffOver(sortedUnique(points), [&](uint32_t) { return label; }));
  return *id;
}

Status AnnotationDocument::addToInstance(const PointSet& points, const InstanceRef& instance) {
  if (auto s = checkWritable(); !s) return s;
  if (auto s = checkPoints(points); !s) return s;
  if (auto s = checkClass(instance.semantic); !s) return s;
  if (auto s = checkInstanceExists(instance); !s) return s;
  const uint32_t label = PanopticLabels::compose(instance.semantic, instance.id);
  commit("Add to " + schema_.rawName(instance.semantic) + " " + std::to_string(instance.id),
         diffOver(sortedUnique(points), [&](uint32_t) { return label; }));
  return Status::ok();
}

Status AnnotationDocument::removeFromInstance(const PointSet& points, const InstanceRef& instance) {
  if (auto s = checkWritable(); !s) return s;
  if (auto s = checkPoints(points); !s) return s;
  if (auto s = checkInstanceExists(instance); !s) return s;
  std::vector<uint32_t> members;
  for (uint32_t p : sortedUnique(points)) {
    if (isInstanceMember(labels_.raw(p), instance)) members.push_back(p);
  }
  commit("Remove from " + schema_.rawName(instance.semantic) + " " + std::to_string(instance.id),
         diffOver(members, [](uint32_t old) {
           return PanopticLabels::compose(PanopticLabels::semanticOf(old), 0);
         }));
  return Status::ok();
}

Status AnnotationDocument::setInstanceId(const PointSet& points, uint32_t id) {
  if (auto s = checkWritable(); !s) return s;
  if (auto s = checkPoints(points); !s) return s;
  if (id == 0 || id > kMaxInstanceId) {
    return badInput("instance id " + std::to_string(id) + " is outside 1.." +
                    std::to_string(kMaxInstanceId));
  }
  for (uint32_t p : points) {
    if (!isThing(labels_.semantic(p))) {
      return badInput("point " + std::to_string(p) + " has the stuff class " +
                      schema_.rawName(labels_.semantic(p)) + "; only things have instance ids");
    }
  }
  commit("Set instance " + std::to_string(id), diffOver(sortedUnique(points), [&](uint32_t old) {
           return PanopticLabels::compose(PanopticLabels::semanticOf(old), id);
         }));
  return Status::ok();
}

Status AnnotationDocument::adoptLabels(const PointSet& points, const std::vector<uint32_t>& labels,
                                       Provenance provenance, const std::string& name) {
  if (auto s = checkWritable(); !s) return s;
  if (points.size() != labels.size()) {
    return badInput(std::to_string(labels.size()) + " labels for " + std::to_string(points.size()) +
                    " points");
  }
  if (auto s = checkPoints(points); !s) return s;
  std::vector<std::pair<uint32_t, uint32_t>> changes(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (auto s = checkClass(PanopticLabels::semanticOf(labels[i])); !s) return s;
    changes[i] = {points[i], labels[i]};
  }
  std::sort(changes.begin(), changes.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  LabelDiff diff;
  for (std::size_t i = 0; i < changes.size(); ++i) {
    if (i > 0 && changes[i].first == changes[i - 1].first) {
      if (changes[i].second != changes[i - 1].second) {
        return badInput("point " + std::to_string(changes[i].first) + " is given two labels");
      }
      continue;
    }
    const auto [p, after] = changes[i];
    const Provenance source =
        PanopticLabels::semanticOf(after) == 0 ? Provenance::kUnlabelled : provenance;
    diff.add({p, labels_.raw(p), after, provenance_[p], source});
  }
  commit(name, std::move(diff));
  return Status::ok();
}

Status AnnotationDocument::mergeInstances(const std::vector<InstanceRef>& instances) {
  if (auto s = checkWritable(); !s) return s;
  if (instances.size() < 2) return badInput("merging needs at least two instances");
  for (const auto& instance : instances) {
    if (auto s = checkInstanceExists(instance); !s) return s;
  }
  const InstanceRef& target = instances.front();
  if (auto s = checkClass(target.semantic); !s) return s;
  const uint32_t label = PanopticLabels::compose(target.semantic, target.id);
  std::vector<uint32_t> absorbed;
  for (std::size_t i = 0; i < labels_.size(); ++i) {
    const uint32_t value = labels_.raw(i);
    if (isInstanceMember(value, target)) continue;
    for (std::size_t k = 1; k < instances.size(); ++k) {
      if (isInstanceMember(value, instances[k])) {
        absorbed.push_back(static_cast<uint32_t>(i));
        break;
      }
    }
  }
  commit("Merge into " + schema_.rawName(target.semantic) + " " + std::to_string(target.id),
         diffOver(absorbed, [&](uint32_t) { return label; }));
  return Status::ok();
}

Result<std::vector<uint32_t>> AnnotationDocument::splitInstanceByConnectivity(
    const InstanceRef& instance, float distance, const MinimumInstanceSize& size) {
  if (auto s = checkWritable(); !s) return s.error();
  if (!(distance > 0.f) || !std::isfinite(distance)) {
    return badInput("split distance must be a positive number of metres");
  }
  if (auto s = checkInstanceExists(instance); !s) return s.error();
  const std::vector<uint32_t> members = instanceMembers(labels_, instance);
  const PointComponents parts = connectedComponents(scan_->points, members, distance);
  if (parts.count < 2) return std::vector<uint32_t>{};
  const std::vector<uint32_t> ids = freeInstanceIds(labels_, instance.semantic, parts.count - 1);
  if (ids.empty()) return badInput("not enough free instance ids to split this instance");
  // Component 0 (the largest) keeps its id, so the instance the user knows stays put.
  std::vector<uint32_t> id_of_part(parts.count, instance.id);
  for (uint32_t c = 1; c < parts.count; ++c) id_of_part[c] = ids[c - 1];
  PanopticLabels after = labels_;
  for (std::size_t k = 0; k < members.size(); ++k) {
    const uint32_t p = members[k];
    after.set(p, PanopticLabels::compose(labels_.semantic(p), id_of_part[parts.component_of[k]]));
  }
  // Small new parts join their nearest neighbour (or go): no 1- or 2-point instances.
  std::vector<InstanceRef> new_parts;
  for (uint32_t id : ids) new_parts.push_back({instance.semantic, id});
  for (const auto& [p, label] : smallInstanceRelabels(scan_->points, after, new_parts, size)) {
    after.set(p, label);
  }
  LabelDiff diff;
  std::vector<uint32_t> remaining;
  for (uint32_t p : members) {
    const uint32_t before = labels_.raw(p), now = after.raw(p);
    if (now != before) diff.add({p, before, now, provenance_[p], provenanceOfEdit(now)});
    if (isInstanceMember(now, instance) || !PanopticLabels::instanceOf(now)) continue;
    remaining.push_back(PanopticLabels::instanceOf(now));
  }
  std::vector<uint32_t> kept_ids;
  for (uint32_t id : ids) {
    if (std::find(remaining.begin(), remaining.end(), id) != remaining.end())
      kept_ids.push_back(id);
  }
  if (diff.empty()) return kept_ids;
  commit("Split " + schema_.rawName(instance.semantic) + " " + std::to_string(instance.id), diff);
  return kept_ids;
}

Result<uint32_t> AnnotationDocument::splitInstanceByPlane(const InstanceRef& instance,
                                                          const SplitPlane& plane) {
  if (auto s = checkWritable(); !s) return s.error();
  const float norm = std::sqrt(plane.nx * plane.nx + plane.ny * plane.ny + plane.nz * plane.nz);
  if (!(norm > 0.f) || !std::isfinite(norm) || !std::isfinite(plane.offset)) {
    return badInput("split plane needs a finite, non-zero normal");
  }
  if (auto s = checkInstanceExists(instance); !s) return s.error();
  std::vector<uint32_t> positive;
  std::size_t member_count = 0;
  for (uint32_t p : instanceMembers(labels_, instance)) {
    ++member_count;
    const LidarPoint& q = scan_->points[p];
    if (plane.nx * q.x + plane.ny * q.y + plane.nz * q.z + plane.offset > 0.f)
      positive.push_back(p);
  }
  if (positive.empty() || positive.size() == member_count) {
    return badInput("the plane does not cut instance " + std::to_string(instance.id));
  }
  const auto id = freeInstanceId(labels_, instance.semantic);
  if (!id) return badInput("no free instance id to split this instance");
  commit("Split " + schema_.rawName(instance.semantic) + " " + std::to_string(instance.id),
         diffOver(positive, [&](uint32_t old) {
           return PanopticLabels::compose(PanopticLabels::semanticOf(old), *id);
         }));
  return *id;
}

Status AnnotationDocument::deleteInstance(const InstanceRef& instance, uint32_t replacement) {
  if (auto s = checkWritable(); !s) return s;
  if (auto s = checkClass(replacement); !s) return s;
  if (isThing(replacement)) {
    return badInput("a deleted instance becomes unlabelled or a stuff class, not " +
                    schema_.rawName(replacement));
  }
  if (auto s = checkInstanceExists(instance); !s) return s;
  const uint32_t label = PanopticLabels::compose(replacement, 0);
  commit("Delete " + schema_.rawName(instance.semantic) + " " + std::to_string(instance.id),
         diffOver(instanceMembers(labels_, instance), [&](uint32_t) { return label; }));
  return Status::ok();
}

Status AnnotationDocument::relabelClass(uint32_t from_semantic, uint32_t to_semantic) {
  if (auto s = checkWritable(); !s) return s;
  if (auto s = checkClass(to_semantic); !s) return s;
  std::vector<uint32_t> points;
  for (std::size_t i = 0; i < labels_.size(); ++i) {
    if (labels_.semantic(i) == from_semantic) points.push_back(static_cast<uint32_t>(i));
  }
  commit("Relabel " + schema_.rawName(from_semantic) + " as " + schema_.rawName(to_semantic),
         diffOver(points, [&](uint32_t old) { return assignedLabel(old, to_semantic); }));
  return Status::ok();
}

Status AnnotationDocument::setMoving(const PointSet& points, bool moving) {
  if (auto s = checkWritable(); !s) return s;
  if (auto s = checkPoints(points); !s) return s;
  commit(moving ? "Mark moving" : "Mark static", diffOver(sortedUnique(points), [&](uint32_t old) {
           const uint32_t semantic = PanopticLabels::semanticOf(old);
           const auto target = moving ? movingVariantOf(semantic) : staticVariantOf(semantic);
           return target ? PanopticLabels::compose(*target, PanopticLabels::instanceOf(old)) : old;
         }));
  return Status::ok();
}

}  // namespace lps
