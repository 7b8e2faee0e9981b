#include "model/annotation/InstanceConfidence.h"

#include <cstdint>
#include <limits>
#include <map>
#include <utility>

#include "model/annotation/MovingClasses.h"

namespace lps {

std::vector<double> meanInstanceConfidence(const PanopticLabels& labels,
                                           const std::vector<InstanceSummary>& instances,
                                           const std::vector<float>& confidence) {
  if (confidence.size() != labels.size()) return {};
  // An instance is an id within an id space (isInstanceMember): look the pair up, not each one.
  std::map<std::pair<uint32_t, uint32_t>, std::size_t> index_of;
  for (std::size_t k = 0; k < instances.size(); ++k) {
    const InstanceRef& ref = instances[k].ref;
    if (ref.id != 0) index_of.emplace(std::make_pair(instanceSpaceOf(ref.semantic), ref.id), k);
  }
  std::vector<double> sum(instances.size(), 0.0);
  std::vector<std::size_t> count(instances.size(), 0);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const uint32_t id = labels.instance(i);
    if (id == 0) continue;
    const auto it = index_of.find({instanceSpaceOf(labels.semantic(i)), id});
    if (it == index_of.end()) continue;
    sum[it->second] += confidence[i];
    ++count[it->second];
  }
  std::vector<double> mean(instances.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < instances.size(); ++k) {
    if (count[k] > 0) mean[k] = sum[k] / static_cast<double>(count[k]);
  }
  return mean;
}

}  // namespace lps
