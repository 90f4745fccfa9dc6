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
