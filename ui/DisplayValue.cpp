#include "ui/DisplayValue.h"

#include <QObject>

#include <cmath>

namespace mensura::ui {

DisplayScale displayScale(const MeasurementDefinition& measurement, LengthUnit unit) {
  if (measurement.isMass()) // the international avoirdupois pound, exactly 0.45359237 kg
    return unit == LengthUnit::Inch ? DisplayScale{1.0 / 0.45359237, "lb", 1}
                                    : DisplayScale{1.0, "kg", 1};
  return {1.0 / millimetresPer(unit), symbol(unit), displayDecimals(unit)};
}

QString formatBodyMassIndex(double kg, double statureMm) {
  if (!(kg > 0.0) || !(statureMm > 0.0)) return {};
  const double bmi = kg / std::pow(statureMm / 1000.0, 2);
  // WHO's adult classes, on the value as shown.
  const double shown = std::round(bmi * 10.0) / 10.0;
  const QString band = shown < 18.5   ? QObject::tr("underweight")
                       : shown < 25.0 ? QObject::tr("normal")
                       : shown < 30.0 ? QObject::tr("overweight")
                                      : QObject::tr("obese");
  return QString("BMI %1 (%2)").arg(bmi, 0, 'f', 1).arg(band);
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
