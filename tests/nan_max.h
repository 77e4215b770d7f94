// The max of max-error checks: NaN propagates (std::max(worst, NaN) keeps worst and so hides the NaN error;
// a NaN worst then fails every comparison against a tolerance).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace cglab::test {

inline double nanMax(double worst, double x) {
  return std::isnan(worst) || std::isnan(x) ? std::numeric_limits<double>::quiet_NaN() : std::max(worst, x);
}

}  // namespace cglab::test
