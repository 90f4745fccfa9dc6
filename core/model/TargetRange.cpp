#include "core/model/TargetRange.h"

#include <algorithm>
#include <sstream>

namespace mensura {

namespace {

std::string millimetres(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v << " mm";
  return out.str();
}

} // namespace

TargetRange acceptedTargetRange(const MeasurementStatistics& statistics, int i) {
  return {0.5 * statistics.min(i), std::min(2.0 * statistics.max(i), maxBodyMeasurementMm)};
}

std::string targetRangeProblem(double mm, int i, const MeasurementStatistics* statistics) {
  if (!(mm > 0.0)) return "must be positive";
  if (mm > maxBodyMeasurementMm)
    return "is absurd for a body measurement (" + millimetres(mm) + ", more than 3 m)";
  if (statistics) {
    const TargetRange range = acceptedTargetRange(*statistics, i);
    if (mm < range.low || mm > range.high)
      return "is absurd for this model (" + millimetres(mm) + "; its training subjects range " +
             millimetres(statistics->min(i)) + " to " + millimetres(statistics->max(i)) +
             ", and Mensura accepts " + millimetres(range.low) + " to " +
             millimetres(range.high) + ")";
  }
  return "";
}

} // namespace mensura
