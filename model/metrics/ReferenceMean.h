#pragma once
// The mean of a few doubles summed in the order numpy's np.mean sums them (pairwise summation
// with eight accumulators), so headline figures equal the semantic-kitti-api script's to the
// last bit, not just to the printed digits.

#include <cstddef>
#include <vector>

namespace lps {

double numpyPairwiseSum(const double* values, std::size_t count);

// 0 for an empty list (numpy would give NaN; an empty class list has no meaningful mean).
double numpyMean(const std::vector<double>& values);

}  // namespace lps
