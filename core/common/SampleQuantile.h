#pragma once
// The p-quantile of a sample, interpolated linearly between order statistics (Hyndman and
// Fan's type 7, as R's and NumPy's default): p = 0.5 is the median, the mean of the two middle
// values of an even count. The benchmarks and the latency probe quote medians and tails so.

#include <limits>
#include <utility>
#include <vector>

namespace mensura {

// values: in, any order (taken by value: sorted in the copy). p: in, [0, 1], clamped.
// whenEmpty: in, the result for an empty sample. Returns the quantile.
double sampleQuantile(std::vector<double> values, double p,
                      double whenEmpty = std::numeric_limits<double>::quiet_NaN());

inline double sampleMedian(std::vector<double> values,
                           double whenEmpty = std::numeric_limits<double>::quiet_NaN()) {
  return sampleQuantile(std::move(values), 0.5, whenEmpty);
}

} // namespace mensura
