// The statistics the notes, tests and benches report: order statistics (a median, a 99th percentile) and the
// worst of a set of errors.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace cglab {

// The q-quantile of v (q in [0, 1]), interpolated between the two nearest samples. v must not be empty.
double quantile(std::vector<double> v, double q);

// The worst of two errors, NaN propagating: std::max(worst, NaN) keeps worst and so hides a NaN error; a NaN
// worst then fails every comparison against a tolerance.
inline double nanMax(double worst, double x) {
  return std::isnan(worst) || std::isnan(x) ? std::numeric_limits<double>::quiet_NaN() : std::max(worst, x);
}

}  // namespace cglab
