// The measurement catalogue's plumbing: names of kinds and groups round trip, a set finds its
// measurements and the other side's, and a mass counts as the side of its volume's cube.
#include "core/measure/MeasurementDefinition.h"

#include <QtTest>

#include <cmath>

using namespace mensura;

namespace {
MeasurementDefinition named(const std::string& name, MeasurementShape shape = HeightDefinition{}) {
  MeasurementDefinition d;
  d.name = name;
  d.shape = std::move(shape);
  return d;
}
} // namespace

class MeasurementDefinitionTest : public QObject {
  Q_OBJECT
private slots:
  void kindAndGroupNamesRoundTrip() {
    for (int k = 0; k <= int(MeasurementKind::Mass); ++k) {
      const auto kind = static_cast<MeasurementKind>(k);
      QCOMPARE(measurementKindFromString(toString(kind)), std::optional(kind));
    }
    for (int g = 0; g <= int(MeasurementGroup::Mass); ++g) {
      const auto group = static_cast<MeasurementGroup>(g);
      QCOMPARE(measurementGroupFromString(toString(group)), std::optional(group));
    }
    QCOMPARE(measurementKindFromString("girth"), std::nullopt);
    QCOMPARE(measurementGroupFromString("Heights"), std::nullopt); // names are lower case
    QCOMPARE(named("w", MassDefinition{}).kind(), MeasurementKind::Mass);
    QVERIFY(named("w", MassDefinition{}).isMass() && !named("s").isMass());
  }

  void indexAndOtherSide() {
    MeasurementSet set;
    for (const char* n : {"stature", "knee_left", "knee_right", "foot_left", "arm_right"})
      set.measurements.push_back(named(n));
    QCOMPARE(set.indexOf("knee_right"), 2);
    QCOMPARE(set.indexOf("knee"), -1);
    QCOMPARE(set.otherSideOf(1), 2);
    QCOMPARE(set.otherSideOf(2), 1);
    QCOMPARE(set.otherSideOf(0), -1); // no side
    QCOMPARE(set.otherSideOf(3), -1); // its other side is not in the set
    QCOMPARE(set.otherSideOf(4), -1);
    QCOMPARE(set.otherSideOf(-1), -1);
    QCOMPARE(set.otherSideOf(5), -1);
  }

  void aMassCountsAsItsCubeSide() {
    // 64 kg at 1000 kg/m^3 is 0.064 m^3 = 6.4e7 mm^3, a cube of side 400 mm.
    const MeasurementDefinition mass = named("body_mass", MassDefinition{1000.0});
    QVERIFY(std::abs(lengthEquivalent(mass, 64.0) - 400.0) < 1e-9);
    // Twice the density, half the volume: side 400 / cbrt(2).
    QVERIFY(std::abs(lengthEquivalent(named("m", MassDefinition{2000.0}), 64.0) -
                     400.0 / std::cbrt(2.0)) < 1e-9);
    // 1 % more mass: a third of 1 % more side, to first order.
    const double grown = lengthEquivalent(mass, 64.64) / 400.0 - 1.0;
    QVERIFY(std::abs(grown - 0.01 / 3.0) < 2e-5);
    QCOMPARE(lengthEquivalent(mass, -5.0), 0.0); // no negative volume
    QCOMPARE(lengthEquivalent(named("stature"), 1700.0), 1700.0); // a length is itself
  }
};

QTEST_APPLESS_MAIN(MeasurementDefinitionTest)
#include "MeasurementDefinitionTest.moc"
