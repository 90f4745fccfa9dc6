#include "render/Unit.h"

#include <QtTest>

using namespace mensura::render;

class UnitTest : public QObject {
  Q_OBJECT
private slots:
  void conversions() {
    QCOMPARE(fromMillimetres(254.0, LengthUnit::Inch), 10.0);
    QCOMPARE(fromMillimetres(1755.0, LengthUnit::Centimetre), 175.5);
    QCOMPARE(fromMillimetres(12.5, LengthUnit::Millimetre), 12.5);
    for (const LengthUnit u : {LengthUnit::Millimetre, LengthUnit::Centimetre, LengthUnit::Inch})
      QVERIFY(std::abs(toMillimetres(fromMillimetres(1234.5, u), u) - 1234.5) < 1e-9);
  }
  void names() {
    for (const LengthUnit u : {LengthUnit::Millimetre, LengthUnit::Centimetre, LengthUnit::Inch})
      QCOMPARE(lengthUnitFromString(symbol(u)), std::optional<LengthUnit>(u));
    QCOMPARE(lengthUnitFromString("inch"), std::optional<LengthUnit>(LengthUnit::Inch));
    QVERIFY(!lengthUnitFromString("furlong"));
  }
};

QTEST_APPLESS_MAIN(UnitTest)
#include "UnitTest.moc"
