#include "model/workflow/ScanConsistency.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "model/annotation/MovingClasses.h"
#include "model/annotation/PointComponents.h"
#include "model/core/Ratio.h"
#include "model/workflow/VoxelNeighbourhood.h"

namespace lps {
namespace {

using PointLists = std::map<uint32_t, std::vector<uint32_t>>;  // key -> point indices

// Role of every raw semantic id that occurs, looked up once per id rather than per point.
class RoleTable {
 public:
  RoleTable(const LabelSchema& schema, const PanopticLabels& labels) : roles_(0x10000, kUnset) {
    for (uint32_t value : labels.values()) {
      const uint32_t s = PanopticLabels::semanticOf(value);
      if (roles_[s] == kUnset) roles_[s] = static_cast<int8_t>(classRole(schema, s));
    }
    for (std::size_t s = 0; s < roles_.size(); ++s) {
      if (roles_[s] == kUnset || roles_[s] == static_cast<int8_t>(ClassRole::kUnknown)) continue;
      const int learning = schema.toLearning(static_cast<uint32_t>(s));
      if (learning < 0 || schema.isIgnored(learning)) ignored_.push_back(static_cast<uint32_t>(s));
    }
  }
  ClassRole of(uint32_t semantic) const { return static_cast<ClassRole>(roles_[semantic]); }
  // Learning-ignored classes (unlabelled, outlier) are not "labelled" for the isolation check.
  bool ignored(uint32_t semantic) const {
    return std::find(ignored_.begin(), ignored_.end(), semantic) != ignored_.end();
  }

 private:
  static constexpr int8_t kUnset = -1;
  std::vector<int8_t> roles_;
  std::vector<uint32_t> ignored_;
};

std::string className(const LabelSchema& schema, uint32_t semantic) {
  return schema.knowsRaw(semantic) ? schema.rawName(semantic)
                                   : "raw id " + std::to_string(semantic);
}

ConsistencyProblem problem(ProblemKind kind, const std::string& scan, std::vector<uint32_t> points,
                           uint32_t instance, std::optional<uint32_t> semantic,
                           std::string detail) {
  ConsistencyProblem p;
  p.kind = kind;
  p.scan = scan;
  std::sort(points.begin(), points.end());
  p.points = std::move(points);
  p.instance = instance;
  p.semantic = semantic;
  p.detail = std::move(detail);
  return p;
}

class ScanChecker {
 public:
  ScanChecker(const Scan& scan, const PanopticLabels& labels, const LabelSchema& schema,
              const ConsistencyOptions& options, const std::string& name)
      : scan_(scan),
        labels_(labels),
        schema_(schema),
        o_(options),
        name_(name),
        roles_(schema, labels) {}

  std::vector<ConsistencyProblem> run() {
    PointLists thing_without, unknown;
    std::map<std::pair<uint32_t, uint32_t>, std::vector<uint32_t>> stuff_with;  // (class, id)
    std::map<uint32_t, PointLists> instance_classes;  // id -> class -> points
    std::vector<uint32_t> unlabelled;
    for (std::size_t i = 0; i < labels_.size(); ++i) {
      const uint32_t p = static_cast<uint32_t>(i);
      const uint32_t s = labels_.semantic(i), id = labels_.instance(i);
      switch (roles_.of(s)) {
        case ClassRole::kUnknown:
          unknown[s].push_back(p);
          break;
        case ClassRole::kThing:
          if (id == 0)
            thing_without[s].push_back(p);
          else
            instance_classes[id][s].push_back(p);
          break;
        case ClassRole::kUnlabelled:
        case ClassRole::kStuff:
          if (id != 0) stuff_with[{s, id}].push_back(p);
          break;
      }
      if (s == 0) unlabelled.push_back(p);
    }
    thingsWithoutInstance(thing_without);
    for (auto& [key, points] : stuff_with) {
      add(ProblemKind::kStuffWithInstance, std::move(points), key.second, key.first,
          className(schema_, key.first) + " is a stuff class but carries instance id " +
              std::to_string(key.second));
    }
    instanceChecks(instance_classes);
    isolatedPoints();
    unlabelledShare(std::move(unlabelled));
    for (auto& [s, points] : unknown) {
      add(ProblemKind::kUnknownLabel, std::move(points), 0, s,
          "raw id " + std::to_string(s) + " is not in schema " + schema_.name());
    }
    std::stable_sort(out_.begin(), out_.end(), [](const auto& a, const auto& b) {
      return static_cast<int>(a.kind) < static_cast<int>(b.kind);
    });
    return std::move(out_);
  }

 private:
  void add(ProblemKind kind, std::vector<uint32_t> points, uint32_t instance,
           std::optional<uint32_t> semantic, std::string detail) {
    out_.push_back(problem(kind, name_, std::move(points), instance, semantic, std::move(detail)));
  }

  // One problem per connected piece, so that each can get its own instance.
  void thingsWithoutInstance(const PointLists& by_class) {
    for (const auto& [s, points] : by_class) {
      const PointComponents parts = connectedComponents(scan_.points, points, o_.split_distance);
      std::vector<std::vector<uint32_t>> pieces(parts.count);
      for (std::size_t k = 0; k < points.size(); ++k)
        pieces[parts.component_of[k]].push_back(points[k]);
      for (auto& piece : pieces) {
        const std::size_t n = piece.size();
        add(ProblemKind::kThingWithoutInstance, std::move(piece), 0, s,
            std::to_string(n) + " " + className(schema_, s) + " points without an instance id");
      }
    }
  }

  void instanceChecks(const std::map<uint32_t, PointLists>& instance_classes) {
    for (const auto& [id, by_class] : instance_classes) {
      // Several raw classes: the minority points are the offending ones.
      uint32_t majority = by_class.begin()->first;
      for (const auto& [s, points] : by_class) {
        if (points.size() > by_class.at(majority).size()) majority = s;
      }
      if (by_class.size() > 1) {
        std::vector<uint32_t> minority;
        std::string others;
        for (const auto& [s, points] : by_class) {
          if (s == majority) continue;
          minority.insert(minority.end(), points.begin(), points.end());
          others += (others.empty() ? "" : ", ") + className(schema_, s);
        }
        add(ProblemKind::kInstanceMultipleClasses, std::move(minority), id, majority,
            "instance " + std::to_string(id) + " is mostly " + className(schema_, majority) +
                " but also " + others);
        out_.back().other_semantic = firstOther(by_class, majority);
      }
      // Size and pieces per id space (car and moving car are one instance).
      std::map<uint32_t, std::vector<uint32_t>> by_space;
      std::map<uint32_t, uint32_t> space_majority;
      for (const auto& [s, points] : by_class) {
        auto& members = by_space[instanceSpaceOf(s)];
        members.insert(members.end(), points.begin(), points.end());
        auto it = space_majority.find(instanceSpaceOf(s));
        if (it == space_majority.end() || by_class.at(it->second).size() < points.size())
          space_majority[instanceSpaceOf(s)] = s;
      }
      for (auto& [space, members] : by_space) {
        std::sort(members.begin(), members.end());
        sizeAndPieces(id, space_majority[space], members);
      }
    }
  }

  static uint32_t firstOther(const PointLists& by_class, uint32_t majority) {
    for (const auto& [s, points] : by_class) {
      if (s != majority) return s;
    }
    return majority;
  }

  void sizeAndPieces(uint32_t id, uint32_t semantic, const std::vector<uint32_t>& members) {
    const std::string what = className(schema_, semantic) + " " + std::to_string(id);
    if (members.size() < o_.min_instance_points) {
      add(ProblemKind::kSmallInstance, members, id, semantic,
          what + " has " + std::to_string(members.size()) + " points (fewer than " +
              std::to_string(o_.min_instance_points) + ")");
    }
    if (members.size() < 2) return;
    const PointComponents parts = connectedComponents(scan_.points, members, o_.split_distance);
    if (parts.count < 2) return;
    std::vector<uint32_t> strays;  // every piece but the largest
    for (std::size_t k = 0; k < members.size(); ++k) {
      if (parts.component_of[k] != 0) strays.push_back(members[k]);
    }
    std::ostringstream detail;
    detail << what << " lies in " << parts.count << " pieces more than " << o_.split_distance
           << " m apart; " << strays.size() << " points outside the largest";
    add(ProblemKind::kInstanceSplit, std::move(strays), id, semantic, detail.str());
  }

  void isolatedPoints() {
    const VoxelNeighbourhood grid(scan_.points, o_.isolation_radius);
    std::map<uint32_t, std::vector<uint32_t>> by_label;
    for (std::size_t i = 0; i < labels_.size(); ++i) {
      const uint32_t label = labels_.raw(i), s = PanopticLabels::semanticOf(label);
      const ClassRole role = roles_.of(s);
      if ((role != ClassRole::kThing && role != ClassRole::kStuff) || roles_.ignored(s)) continue;
      uint32_t others = 0;
      bool same_found = false;
      grid.forEachNeighbour(static_cast<uint32_t>(i), [&](uint32_t j) {
        if (labels_.raw(j) == label) {
          same_found = true;
          return false;
        }
        ++others;
        return true;
      });
      if (!same_found && others >= o_.isolation_min_neighbours)
        by_label[label].push_back(static_cast<uint32_t>(i));
    }
    for (auto& [label, points] : by_label) {
      const uint32_t s = PanopticLabels::semanticOf(label), id = PanopticLabels::instanceOf(label);
      std::ostringstream detail;
      detail << points.size() << " " << className(schema_, s)
             << (id ? " " + std::to_string(id) : std::string())
             << " points whose neighbours within " << o_.isolation_radius
             << " m all carry another label";
      add(ProblemKind::kIsolatedPoints, std::move(points), id, s, detail.str());
    }
  }

  void unlabelledShare(std::vector<uint32_t> unlabelled) {
    if (labels_.size() == 0) return;
    const double share = ratioOrZero(unlabelled.size(), labels_.size());
    if (share <= o_.max_unlabelled_share) return;
    std::ostringstream detail;
    detail.precision(3);
    detail << 100.0 * share << " % of the points are unlabelled (more than "
           << 100.0 * o_.max_unlabelled_share << " %)";
    add(ProblemKind::kUnlabelledShare, std::move(unlabelled), 0, 0u, detail.str());
    out_.back().share = share;
  }

  const Scan& scan_;
  const PanopticLabels& labels_;
  const LabelSchema& schema_;
  const ConsistencyOptions& o_;
  const std::string& name_;
  RoleTable roles_;
  std::vector<ConsistencyProblem> out_;
};

}  // namespace

ClassRole classRole(const LabelSchema& schema, uint32_t semantic) {
  if (!schema.knowsRaw(semantic)) return ClassRole::kUnknown;
  if (semantic == 0) return ClassRole::kUnlabelled;
  return schema.isThing(schema.toLearning(semantic)) ? ClassRole::kThing : ClassRole::kStuff;
}

ConsistencyProblem pointCountMismatch(const std::string& scan_name, std::size_t scan_points,
                                      std::size_t label_points) {
  return problem(ProblemKind::kPointCountMismatch, scan_name, {}, 0, std::nullopt,
                 "the label file holds " + std::to_string(label_points) + " labels, the scan " +
                     std::to_string(scan_points) + " points");
}

std::vector<ConsistencyProblem> checkScanLabels(const Scan& scan, const PanopticLabels& labels,
                                                const LabelSchema& schema,
                                                const ConsistencyOptions& options,
                                                const std::string& scan_name) {
  if (labels.size() != scan.size())
    return {pointCountMismatch(scan_name, scan.size(), labels.size())};
  return ScanChecker(scan, labels, schema, options, scan_name).run();
}

}  // namespace lps
