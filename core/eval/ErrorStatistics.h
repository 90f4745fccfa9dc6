#pragma once
// Mean, standard deviation and maximum of absolute errors, as the paper's Table 3 reports them
// per measurement (and Table 2 reports the mean over all of them).

#include <vector>

namespace mensura::eval {

struct ErrorStatistics {
  int count = 0;
  double mean = 0.0;
  double std = 0.0; // sample standard deviation (n - 1); 0 for fewer than two values
  double max = 0.0;
};

// values: in, absolute errors (>= 0); NaN entries mean "not measured" and are skipped.
ErrorStatistics errorStatistics(const std::vector<double>& values);

} // namespace mensura::eval
