#pragma once
// The one range of a measurement target that Mensura accepts, for the CLI, targets and design
// files and the designer's boxes alike: positive, from half the smallest to twice the largest
// value of the model's training bodies, and never above 3 m. Beyond it a value is a typo or
// another unit, not a body (a 50 m stature, a 10 cm waist). Within it but beyond the sliders'
// 4 SD the designer warns; nothing refuses a real person.

#include "core/model/Model.h"

#include <string>

namespace mensura {

// The largest value accepted for any body measurement, in mm, and for a body mass, in kg.
inline constexpr double maxBodyMeasurementMm = 3000.0;
inline constexpr double maxBodyMassKg = 1000.0;

struct TargetRange {
  double low = 0.0, high = maxBodyMeasurementMm; // mm
};

// statistics: in, the model's; measurement: in, its index.
TargetRange acceptedTargetRange(const MeasurementStatistics& statistics, int measurement);

// Why `value` is refused as a target of `measurement` ("must be positive", "is absurd for this
// model (...)"), or "" when it is accepted. statistics: in, optional; without it only the
// positive and 3 m limits apply. mass: in, the measurement is a body mass (kg, 1000 kg limit).
std::string targetRangeProblem(double value, int measurement, const MeasurementStatistics* statistics,
                               bool mass = false);

} // namespace mensura
