// How values are shown: lengths in the chosen unit, and signed errors that never read "-0.0".
#include "ui/DisplayValue.h"

#include <QtTest>

using namespace mensura;
using namespace mensura::ui;

namespace {
MeasurementDefinition length() {
  MeasurementDefinition d;
  d.shape = EuclideanDefinition{0, 1};
  return d;
}
} // namespace

class DisplayValueTest : public QObject {
  Q_OBJECT
private slots:
  void lengthsInTheChosenUnit() {
    QCOMPARE(formatValue(length(), 982.0, LengthUnit::Centimetre), QString("98.20 cm"));
    QCOMPARE(formatValue(length(), 982.0, LengthUnit::Millimetre), QString("982.0 mm"));
    QCOMPARE(formatValue(length(), 254.0, LengthUnit::Inch, false), QString("10.00"));
  }

  // A body mass is in kg, and in lb where lengths are in inches; its errors likewise.
  void aMassInKilogramsOrPounds() {
    MeasurementDefinition mass;
    mass.shape = MassDefinition{1000.0};
    QCOMPARE(formatValue(mass, 72.24, LengthUnit::Millimetre), QString("72.2 kg"));
    QCOMPARE(formatValue(mass, 72.26, LengthUnit::Centimetre), QString("72.3 kg"));
    QCOMPARE(formatValue(mass, 45.359237, LengthUnit::Inch), QString("100.0 lb"));
    QCOMPARE(formatSignedValue(mass, -0.45359237, LengthUnit::Inch), QString::fromUtf8("\u22121.0 lb"));
  }

  void bodyMassIndexAndItsClass() {
    QCOMPARE(formatBodyMassIndex(81.0, 1800.0), QString("BMI 25.0 (overweight)"));
    QCOMPARE(formatBodyMassIndex(80.95, 1800.0), QString("BMI 25.0 (overweight)")); // as shown
    QCOMPARE(formatBodyMassIndex(80.8, 1800.0), QString("BMI 24.9 (normal)"));
    QCOMPARE(formatBodyMassIndex(50.0, 1700.0), QString("BMI 17.3 (underweight)"));
    QCOMPARE(formatBodyMassIndex(100.0, 1700.0), QString("BMI 34.6 (obese)"));
    QCOMPARE(formatBodyMassIndex(70.0, 0.0), QString());
  }

  void signedValuesNeverShowMinusZero() {
    QCOMPARE(formatSigned(-0.004, 2), QString("0.00"));
    QCOMPARE(formatSigned(-0.04, 1), QString("0.0"));
    QCOMPARE(formatSigned(0.0, 1), QString("0.0"));
    QCOMPARE(formatSigned(0.06, 1), QString("+0.1"));
    QCOMPARE(formatSigned(-1.25, 2), QString::fromUtf8("\u22121.25"));
    // An error of -0.003 mm in cm, with one extra decimal: 0.000 cm, no sign.
    QCOMPARE(formatSignedValue(length(), -0.003, LengthUnit::Centimetre, 1),
             QString("0.000 cm"));
    QCOMPARE(formatSignedValue(length(), -3.0, LengthUnit::Centimetre),
             QString::fromUtf8("\u22120.30 cm"));
  }
};

QTEST_APPLESS_MAIN(DisplayValueTest)
#include "DisplayValueTest.moc"
