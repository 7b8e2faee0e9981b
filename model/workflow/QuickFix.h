#pragma once
// The quick fix of a consistency problem where one is obvious, as one edit (one undo step) of
// the scan's AnnotationDocument:
// - thing_without_instance: the points join the instance of their class they touch (within the
//   split distance), else become a new instance with an id no class of the scan uses;
// - stuff_with_instance: the points keep their class and lose the instance id;
// - isolated_points: the stray label is dropped (the points become unlabelled);
// - small_instance: the instance is merged into the instance of its class it touches;
// - instance_split: the distant pieces become instances of their own (ids no class uses).
// Other kinds need a person's judgement (which class is right) and have none.

#include <functional>
#include <optional>
#include <string>

#include "model/annotation/AnnotationDocument.h"
#include "model/workflow/ConsistencyOptions.h"
#include "model/workflow/ConsistencyProblem.h"

namespace lps {

struct QuickFix {
  std::string name;  // for a button or menu: "Give the points an instance"
  std::function<Status(AnnotationDocument&)> apply;
};

// None when the kind has no obvious fix, or (small_instance) no instance to merge into is near.
std::optional<QuickFix> quickFixFor(const AnnotationDocument& document,
                                    const ConsistencyProblem& problem,
                                    const ConsistencyOptions& options = {});

// The instance of `semantic`'s id space (other than `except_id`) with the most points within
// `distance` of `points`; none when no such point is near.
std::optional<InstanceRef> nearestInstance(const Scan& scan, const PanopticLabels& labels,
                                           const std::vector<uint32_t>& points, uint32_t semantic,
                                           uint32_t except_id, float distance);

}  // namespace lps
