#pragma once
// The consistency checks of one scan's labels against its points and the label schema: thing /
// stuff vs. instance ids, instances over several classes, in distant pieces or too small,
// isolated labelled points, the unlabelled share, unknown raw ids. Problems come out in the
// order of ProblemKind, then by class and instance.

#include <string>
#include <vector>

#include "model/core/PanopticLabels.h"
#include "model/core/Scan.h"
#include "model/schema/LabelSchema.h"
#include "model/workflow/ConsistencyOptions.h"
#include "model/workflow/ConsistencyProblem.h"

namespace lps {

// A label count that differs from the scan's is the only problem reported then: the labels of
// such a file cannot be matched to points.
std::vector<ConsistencyProblem> checkScanLabels(const Scan& scan, const PanopticLabels& labels,
                                                const LabelSchema& schema,
                                                const ConsistencyOptions& options = {},
                                                const std::string& scan_name = "");

ConsistencyProblem pointCountMismatch(const std::string& scan_name, std::size_t scan_points,
                                      std::size_t label_points);

// Raw class roles the checks need: SemanticKITTI things include the moving classes 252-259
// (their learning ids are the thing classes).
enum class ClassRole { kUnknown, kUnlabelled, kStuff, kThing };
ClassRole classRole(const LabelSchema& schema, uint32_t semantic);

}  // namespace lps
