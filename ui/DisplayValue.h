#pragma once
// How the designer shows a measurement's value: a length (stored in mm) in the chosen length
// unit, a body mass (stored in kg) in kg, or in lb when lengths are in inches; with the
// decimals worth showing. Signed values (errors) never show "-0.0": what rounds to zero is
// shown as 0.

#include "core/measure/MeasurementDefinition.h"
#include "core/common/LengthUnit.h"

#include <QString>

namespace mensura::ui {

struct DisplayScale {
  double perStored = 1.0; // display units per stored unit (mm, or kg for a mass)
  QString symbol;         // "mm", "cm", "in", "kg", "lb"
  int decimals = 1;
};

DisplayScale displayScale(const MeasurementDefinition& measurement, LengthUnit unit);

// "98.0 cm" (withUnit false: "98.0").
QString formatValue(const MeasurementDefinition& measurement, double stored,
                    LengthUnit unit, bool withUnit = true);
// An error or difference: "+1.2 cm", "-0.3 cm", "0.0 cm"; extraDecimals beyond the scale's.
QString formatSignedValue(const MeasurementDefinition& measurement, double stored,
                          LengthUnit unit, int extraDecimals = 0, bool withUnit = true);
// A number with a sign and `decimals` decimals, "0" for what rounds to zero.
QString formatSigned(double value, int decimals);

// The body mass index, kg / (stature in m)^2, and its WHO class: "BMI 24.2 (normal)"; "" when
// either value is not positive.
QString formatBodyMassIndex(double kg, double statureMm);

} // namespace mensura::ui
