#include "core/common/SampleQuantile.h"

#include <algorithm>
#include <cmath>

namespace mensura {

double sampleQuantile(std::vector<double> values, double p, double whenEmpty) {
  if (values.empty()) return whenEmpty;
  std::sort(values.begin(), values.end());
  const double h = std::clamp(p, 0.0, 1.0) * double(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(h));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (h - double(below)) * (values[above] - values[below]);
}

} // namespace mensura
