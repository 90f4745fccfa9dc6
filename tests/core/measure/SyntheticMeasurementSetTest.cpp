#include "core/measure/SyntheticMeasurementSet.h"

#include "core/measure/Measurer.h"
#include "core/mesh/AnalyticShapes.h"

#include <QtTest>

#include <cmath>
#include <numbers>
#include <set>

using namespace mensura;

class SyntheticMeasurementSetTest : public QObject {
  Q_OBJECT
private slots:
  void hasTheMixOfABodySet() {
    const TriangleMesh mesh = bodySizedTestMesh(3000);
    const MeasurementSet set = syntheticMeasurementSet(mesh);
    QCOMPARE(set.measurements.size(), std::size_t(30));
    std::map<MeasurementKind, int> kinds;
    for (const auto& m : set.measurements)
      ++kinds[m.kind()];
    QCOMPARE(kinds[MeasurementKind::Height], 3);
    QCOMPARE(kinds[MeasurementKind::Euclidean], 14);
    QCOMPARE(kinds[MeasurementKind::Geodesic], 4);
    QCOMPARE(kinds[MeasurementKind::Circumference], 7);
    QCOMPARE(kinds[MeasurementKind::Composite], 2);
    QCOMPARE(set.parts.size(), std::size_t(4));
    for (const BodyPart& p : set.parts)
      QVERIFY(!p.faces.empty());
    std::set<std::string> names;
    for (const auto& m : set.measurements)
      names.insert(m.name);
    QCOMPARE(names.size(), set.measurements.size());
    // Valid for the Measurer, and every value is a positive length.
    const Measurer measurer(mesh.faces, set);
    const Eigen::VectorXd v = measurer.measureAll(mesh.vertices);
    QVERIFY((v.array() > 0).all());
  }

  void onACylinderTheValuesAreKnown() {
    const int n = 48, rings = 21;
    const double r = 150, h = 1700;
    const TriangleMesh c = cappedCylinder(r, h, n, rings);
    const MeasurementSet set = syntheticMeasurementSet(c);
    const Measurer measurer(c.faces, set);
    const Eigen::VectorXd v = measurer.measureAll(c.vertices);
    QVERIFY(std::abs(v[set.indexOf("stature")] - h) < 1e-9);
    const double polygon = 2 * n * r * std::sin(std::numbers::pi / n);
    for (const char* name : {"circumference_20", "circumference_50", "circumference_72",
                             "composite_30", "composite_55"})
      QVERIFY2(std::abs(v[set.indexOf(name)] - polygon) < 1e-6, name);
    // Opposite points of a ring: a diameter.
    QVERIFY(std::abs(v[set.indexOf("length_10_10_90")] - 2 * r) < 1e-9);
  }

  void emptyMeshIsRefused() {
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, syntheticMeasurementSet(TriangleMesh{}));
  }
};

QTEST_APPLESS_MAIN(SyntheticMeasurementSetTest)
#include "SyntheticMeasurementSetTest.moc"
