#pragma once
// A count over a count as a double, 0 when the denominator is 0 (no points, an empty class):
// precision, recall, IoU and shares are all this. Counts stay far below 2^53, so turning them
// into doubles is exact.

#include <type_traits>

namespace lps {

template <typename Numerator, typename Denominator>
constexpr double ratioOrZero(Numerator numerator, Denominator denominator) {
  static_assert(std::is_arithmetic_v<Numerator> && std::is_arithmetic_v<Denominator>);
  return denominator != 0 ? static_cast<double>(numerator) / static_cast<double>(denominator) : 0.0;
}

}  // namespace lps
