#include "core/eval/ErrorStatistics.h"

#include <algorithm>
#include <cmath>

namespace mensura::eval {

ErrorStatistics errorStatistics(const std::vector<double>& values) {
  ErrorStatistics s;
  double sum = 0.0;
  for (const double v : values)
    if (!std::isnan(v)) {
      ++s.count;
      sum += v;
      s.max = std::max(s.max, v);
    }
  if (s.count == 0) return s;
  s.mean = sum / s.count;
  if (s.count > 1) {
    double squares = 0.0;
    for (const double v : values)
      if (!std::isnan(v)) squares += (v - s.mean) * (v - s.mean);
    s.std = std::sqrt(squares / (s.count - 1));
  }
  return s;
}

} // namespace mensura::eval
