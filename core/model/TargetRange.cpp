#include "core/model/TargetRange.h"

#include <algorithm>
#include <sstream>

namespace mensura {

namespace {

std::string withUnit(double v, const char* unit) {
  std::ostringstream out;
  out.precision(6);
  out << v << " " << unit;
  return out.str();
}

} // namespace

TargetRange acceptedTargetRange(const MeasurementStatistics& statistics, int i) {
  return {0.5 * statistics.min(i), std::min(2.0 * statistics.max(i), maxBodyMeasurementMm)};
}

std::string targetRangeProblem(double value, int i, const MeasurementStatistics* statistics,
                               bool mass) {
  const char* unit = mass ? "kg" : "mm";
  if (!(value > 0.0)) return "must be positive";
  if (!mass && value > maxBodyMeasurementMm)
    return "is absurd for a body measurement (" + withUnit(value, unit) + ", more than 3 m)";
  if (mass && value > maxBodyMassKg)
    return "is absurd for a body mass (" + withUnit(value, unit) + ", more than 1000 kg)";
  if (statistics) {
    const TargetRange range = acceptedTargetRange(*statistics, i);
    if (value < range.low || value > range.high)
      return "is absurd for this model (" + withUnit(value, unit) +
             "; its training subjects range " + withUnit(statistics->min(i), unit) + " to " +
             withUnit(statistics->max(i), unit) + ", and Mensura accepts " +
             withUnit(range.low, unit) + " to " + withUnit(range.high, unit) + ")";
  }
  return "";
}

} // namespace mensura
