#pragma once
// The review as CSV tables, each written atomically, numbers with 17 significant digits so they
// read back exactly: PATH gets the per-scan table (review order, with the baseline's figures and
// the difference when there is one), PATH_classes.csv the per-class table of the whole review,
// PATH_confusion.csv the confusion matrix (rows = prediction, columns = ground truth).

#include <string>
#include <vector>

#include "model/core/Result.h"
#include "model/review/ReviewSession.h"

namespace lps {

std::string reviewScanTable(const ReviewSession& session);
std::string reviewClassTable(const ReviewSession& session);
std::string reviewConfusionTable(const ReviewSession& session);

// The three files' paths for `path` ("review.csv" -> review.csv, review_classes.csv, ...).
std::vector<std::string> reviewCsvPaths(const std::string& path);

Status writeReviewCsv(const ReviewSession& session, const std::string& path);

}  // namespace lps
