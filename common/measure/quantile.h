// The order statistics the notes, tests and benches report (a median, a 99th percentile).
#pragma once

#include <vector>

namespace cglab {

// The q-quantile of v (q in [0, 1]), interpolated between the two nearest samples. v must not be empty.
double quantile(std::vector<double> v, double q);

}  // namespace cglab
