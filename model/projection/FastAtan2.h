#pragma once
// atan2 in float from a polynomial, branch-free so that loops over many points vectorise.
// Callers that need std::atan2's exact decisions (which pixel a point lands in) use the error
// bound to detect the rare values close to a decision boundary and redo those exactly.

#include <algorithm>
#include <cmath>

namespace lps {

// |fastAtan2(y, x) - std::atan2(double(y), double(x))| stays below this for every finite
// input; the measured maximum is about 5e-7 rad (test_projection checks a dense sweep).
constexpr double kFastAtan2ErrorBound = 1e-5;

inline float fastAtan2(float y, float x) {
  constexpr float kHalfPi = 1.57079632679489662f;
  constexpr float kPi = 3.14159265358979324f;
  const float ax = std::fabs(x), ay = std::fabs(y);
  const float hi = std::max(ax, ay), lo = std::min(ax, ay);
  // lo / hi in [0, 1]; both zero gives 0 like std::atan2(0, 0). Dividing before selecting keeps
  // the loop free of branches (0 / 0 is a quiet NaN that the select drops).
  const float quotient = lo / hi;
  const float t = hi > 0.f ? quotient : 0.f;
  const float s = t * t;
  // atan(t) ~ t * P(t^2), least-squares fit over [0, 1] (max error 2.5e-7 in exact arithmetic).
  float p = 6.811337226e-03f;
  p = p * s - 3.360273873e-02f;
  p = p * s + 7.962181912e-02f;
  p = p * s - 1.323323067e-01f;
  p = p * s + 1.980778289e-01f;
  p = p * s - 3.331736391e-01f;
  p = p * s + 9.999961100e-01f;
  float r = t * p;
  r = ay > ax ? kHalfPi - r : r;
  r = std::signbit(x) ? kPi - r : r;  // signbit: atan2(+-0, -0) is +-pi
  return std::copysign(r, y);
}

}  // namespace lps
