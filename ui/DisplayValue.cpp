#include "ui/DisplayValue.h"

#include <cmath>

namespace mensura::ui {

DisplayScale displayScale(const MeasurementDefinition& measurement, LengthUnit unit) {
  (void)measurement; // every measurement is a length so far
  return {1.0 / millimetresPer(unit), symbol(unit), displayDecimals(unit)};
}

QString formatValue(const MeasurementDefinition& measurement, double stored,
                    LengthUnit unit, bool withUnit) {
  const DisplayScale s = displayScale(measurement, unit);
  const QString number = QString::number(stored * s.perStored, 'f', s.decimals);
  return withUnit ? number + " " + s.symbol : number;
}

QString formatSigned(double value, int decimals) {
  const double rounded = std::round(value * std::pow(10.0, decimals));
  if (rounded == 0.0) return QString::number(0.0, 'f', decimals);
  return (value > 0 ? "+" : "\u2212") + QString::number(std::abs(value), 'f', decimals);
}

QString formatSignedValue(const MeasurementDefinition& measurement, double stored,
                          LengthUnit unit, int extraDecimals, bool withUnit) {
  const DisplayScale s = displayScale(measurement, unit);
  const QString number = formatSigned(stored * s.perStored, s.decimals + extraDecimals);
  return withUnit ? number + " " + s.symbol : number;
}

} // namespace mensura::ui
