#include "model/metrics/ReferenceMean.h"

namespace lps {

double numpyPairwiseSum(const double* a, std::size_t n) {
  constexpr std::size_t kBlock = 128;  // numpy's PW_BLOCKSIZE
  if (n < 8) {
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) sum += a[i];
    return sum;
  }
  if (n <= kBlock) {
    double r[8];
    for (int j = 0; j < 8; ++j) r[j] = a[j];
    std::size_t i = 8;
    for (; i < n - (n % 8); i += 8) {
      for (int j = 0; j < 8; ++j) r[j] += a[i + j];
    }
    double sum = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
    for (; i < n; ++i) sum += a[i];
    return sum;
  }
  std::size_t half = n / 2;
  half -= half % 8;
  return numpyPairwiseSum(a, half) + numpyPairwiseSum(a + half, n - half);
}

double numpyMean(const std::vector<double>& values) {
  if (values.empty()) return 0.0;
  return numpyPairwiseSum(values.data(), values.size()) / static_cast<double>(values.size());
}

}  // namespace lps
