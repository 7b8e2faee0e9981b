#include "model/assist/ClusterScore.h"

#include <algorithm>
#include <map>
#include <unordered_map>

namespace lps {

ClusterScore& ClusterScore::operator+=(const ClusterScore& o) {
  if (classes.empty()) {
    *this = o;
    return *this;
  }
  for (std::size_t k = 0; k < classes.size() && k < o.classes.size(); ++k) {
    classes[k].instances += o.classes[k].instances;
    classes[k].recovered += o.classes[k].recovered;
    classes[k].over_segmented += o.classes[k].over_segmented;
    classes[k].under_segmented += o.classes[k].under_segmented;
  }
  all.instances += o.all.instances;
  all.recovered += o.all.recovered;
  all.over_segmented += o.all.over_segmented;
  all.under_segmented += o.all.under_segmented;
  return *this;
}

Result<ClusterScore> scoreClusters(const std::vector<uint32_t>& clusters,
                                   const PanopticLabels& labels, const LabelSchema& schema,
                                   int min_points) {
  if (clusters.size() != labels.size()) {
    return badInput("clusters have " + std::to_string(clusters.size()) +
                    " points but the labels have " + std::to_string(labels.size()));
  }
  ClusterScore score;
  score.all.name = "all";
  std::map<int, std::size_t> slot_of_class;
  for (int c : schema.thingClasses()) {
    slot_of_class[c] = score.classes.size();
    ThingClassRecall r;
    r.learning = c;
    r.name = schema.learningName(c);
    score.classes.push_back(r);
  }

  // Instance key: learning class and id (moving and static cars share an id space).
  struct Instance {
    int learning = 0;
    uint32_t points = 0;
    std::unordered_map<uint32_t, uint32_t> by_cluster;  // cluster -> shared points
  };
  std::map<std::pair<int, uint32_t>, Instance> instances;
  std::unordered_map<uint32_t, uint32_t> cluster_size;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (clusters[i] != 0) ++cluster_size[clusters[i]];
    const uint32_t id = labels.instance(i);
    if (id == 0) continue;
    const int learning = schema.toLearning(labels.semantic(i));
    if (!slot_of_class.count(learning)) continue;
    Instance& inst = instances[{learning, id}];
    inst.learning = learning;
    ++inst.points;
    if (clusters[i] != 0) ++inst.by_cluster[clusters[i]];
  }

  for (const auto& [key, inst] : instances) {
    if (static_cast<int>(inst.points) < min_points) continue;
    uint32_t best = 0, shared = 0;
    for (const auto& [cluster, n] : inst.by_cluster) {
      if (n > shared) best = cluster, shared = n;
    }
    const double uni = best ? static_cast<double>(inst.points) + cluster_size[best] - shared : 1;
    const bool recovered = best && shared / uni > 0.5;
    const bool split = 2.0 * shared <= inst.points;
    ThingClassRecall& r = score.classes[slot_of_class[inst.learning]];
    for (ThingClassRecall* t : {&r, &score.all}) {
      ++t->instances;
      if (recovered)
        ++t->recovered;
      else if (split)
        ++t->over_segmented;
      else
        ++t->under_segmented;
    }
  }
  return score;
}

}  // namespace lps
