// Length units: exact factors, round trips, and every spelling a user may type.
#include "core/common/LengthUnit.h"

#include <QtTest>

using namespace mensura;

class LengthUnitTest : public QObject {
  Q_OBJECT
private slots:
  void conversions() {
    QCOMPARE(fromMillimetres(254.0, LengthUnit::Inch), 10.0);
    QCOMPARE(fromMillimetres(1755.0, LengthUnit::Centimetre), 175.5);
    QCOMPARE(fromMillimetres(1.0, LengthUnit::Metre), 0.001); // a division: exact
    QCOMPARE(fromMillimetres(12.5, LengthUnit::Millimetre), 12.5);
    QCOMPARE(toMillimetres(1.75, LengthUnit::Metre), 1750.0);
    QCOMPARE(millimetresPer(LengthUnit::Inch), 25.4);
    for (const LengthUnit u : lengthUnits)
      QVERIFY(std::abs(toMillimetres(fromMillimetres(1234.5, u), u) - 1234.5) < 1e-9);
  }

  void names() {
    for (const LengthUnit u : lengthUnits) {
      QCOMPARE(lengthUnitFromString(symbol(u)), std::optional(u));
      QCOMPARE(lengthUnitFromString(unitName(u)), std::optional(u));
    }
    QCOMPARE(lengthUnitFromString("inch"), std::optional(LengthUnit::Inch));
    QCOMPARE(lengthUnitFromString("millimeter"), std::optional(LengthUnit::Millimetre));
    QCOMPARE(lengthUnitFromString("centimetre"), std::optional(LengthUnit::Centimetre));
    QCOMPARE(lengthUnitFromString("meters"), std::optional(LengthUnit::Metre));
    for (const char* wrong : {"furlong", "km", "", "MM", "inchs"})
      QVERIFY2(!lengthUnitFromString(wrong), wrong);
  }

  void theDesignerTakesTapeUnitsOnly() {
    QCOMPARE(tapeUnitFromString("cm"), std::optional(LengthUnit::Centimetre));
    QCOMPARE(tapeUnitFromString("inches"), std::optional(LengthUnit::Inch));
    QVERIFY(!tapeUnitFromString("m"));
    QVERIFY(!tapeUnitFromString("metre"));
  }
};

QTEST_APPLESS_MAIN(LengthUnitTest)
#include "LengthUnitTest.moc"
