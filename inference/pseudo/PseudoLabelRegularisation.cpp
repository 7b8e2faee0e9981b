#include "inference/pseudo/PseudoLabelRegularisation.h"

#include <algorithm>
#include <limits>
#include <map>

namespace lps::inference {

const char* candidateStatusName(CandidateStatus status) {
  switch (status) {
    case CandidateStatus::kKept:
      return "kept";
    case CandidateStatus::kBelowPLimit:
      return "below_p_limit";
    case CandidateStatus::kBelowSoftmax:
      return "below_softmax";
  }
  return "unknown";
}

void PseudoLabelCounts::add(const PseudoLabelCounts& o) {
  scans += o.scans;
  points += o.points;
  points_labelled += o.points_labelled;
  points_unlabelled_by_network += o.points_unlabelled_by_network;
  points_below_softmax += o.points_below_softmax;
  points_in_small_instances += o.points_in_small_instances;
  points_off_their_ground += o.points_off_their_ground;
  instances_kept += o.instances_kept;
  instances_below_p_limit += o.instances_below_p_limit;
  instances_below_softmax += o.instances_below_softmax;
}

RegularisedLabels regularisePseudoLabels(const RegularisationInput& in, double softmax_threshold,
                                         std::size_t p_limit) {
  const std::size_t n = in.labels->size();
  RegularisedLabels out;
  out.labels = *in.labels;
  out.counts.scans = 1;
  out.counts.points = static_cast<int64_t>(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (out.labels.raw(i) == 0) {
      ++out.counts.points_unlabelled_by_network;
    } else if ((*in.confidence)[i] < softmax_threshold) {
      out.labels.set(i, 0u);
      ++out.counts.points_below_softmax;
    }
  }

  std::map<uint32_t, std::size_t> index_of_id;
  for (const PredictedInstance& p : *in.instances) {
    PseudoLabelCandidate c;
    c.instance_id = p.id;
    c.raw_class = p.raw_class;
    c.learning_class = p.learning_class;
    c.score = p.score;
    c.box_min.fill(std::numeric_limits<float>::max());
    c.box_max.fill(std::numeric_limits<float>::lowest());
    index_of_id[p.id] = out.candidates.size();
    out.candidates.push_back(c);
  }
  std::vector<double> confidence_sum(out.candidates.size(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const uint32_t id = out.labels.instance(i);
    if (id == 0) continue;
    auto it = index_of_id.find(id);
    if (it == index_of_id.end()) continue;
    PseudoLabelCandidate& c = out.candidates[it->second];
    if (out.labels.semantic(i) != c.raw_class) continue;
    ++c.points;
    confidence_sum[it->second] += (*in.confidence)[i];
    const LidarPoint& q = in.scan->points[i];
    const float xyz[3] = {q.x, q.y, q.z};
    for (int a = 0; a < 3; ++a) {
      c.box_min[a] = std::min(c.box_min[a], xyz[a]);
      c.box_max[a] = std::max(c.box_max[a], xyz[a]);
    }
    const int32_t pixel = (*in.pixel_of_point)[i];
    if (pixel < 0) continue;
    const int row = pixel / in.image_width, col = pixel % in.image_width;
    if (c.box_2d[0] < 0) c.box_2d = {row, col, row, col};
    c.box_2d = {std::min(c.box_2d[0], row), std::min(c.box_2d[1], col), std::max(c.box_2d[2], row),
                std::max(c.box_2d[3], col)};
  }
  for (std::size_t k = 0; k < out.candidates.size(); ++k) {
    PseudoLabelCandidate& c = out.candidates[k];
    if (c.points == 0) {
      c.status = CandidateStatus::kBelowSoftmax;
      c.box_min.fill(0.f);
      c.box_max.fill(0.f);
      ++out.counts.instances_below_softmax;
      continue;
    }
    c.mean_confidence = confidence_sum[k] / static_cast<double>(c.points);
    if (c.points < p_limit) {
      c.status = CandidateStatus::kBelowPLimit;
      ++out.counts.instances_below_p_limit;
    } else {
      ++out.counts.instances_kept;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const uint32_t id = out.labels.instance(i);
    if (id == 0) continue;
    auto it = index_of_id.find(id);
    if (it == index_of_id.end()) continue;
    if (out.candidates[it->second].status == CandidateStatus::kBelowPLimit &&
        out.labels.semantic(i) == out.candidates[it->second].raw_class) {
      out.labels.set(i, 0u);
      ++out.counts.points_in_small_instances;
    }
  }
  for (std::size_t i = 0; i < n; ++i) out.counts.points_labelled += out.labels.raw(i) != 0;
  return out;
}

}  // namespace lps::inference
