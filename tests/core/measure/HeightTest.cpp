#include "core/measure/Height.h"

#include "core/mesh/AnalyticShapes.h"

#include <QtTest>

using namespace mensura;

class HeightTest : public QObject {
  Q_OBJECT
private slots:
  void lowestVertexAlongTheUpAxis() {
    Vertices v(4, 3);
    v << 0, 5, 0, 1, -2, 3, 2, 7, -9, 3, -2, 1;
    QCOMPARE(lowestVertex(v, Eigen::Vector3d::UnitY()), 1); // the first of equals
    QCOMPARE(lowestVertex(v, Eigen::Vector3d::UnitZ()), 2);
    QCOMPARE(lowestVertex(Vertices(0, 3), Eigen::Vector3d::UnitY()), -1);
  }

  void toTheFloorAndBetweenLandmarks() {
    const TriangleMesh c = translated(cappedCylinder(50, 800, 16, 5), {0, 35, 0});
    const int top = 16 * 5 + 1;
    const Linearisation stature =
        heightLinearisation(c.vertices, Eigen::Vector3d::UnitY(), top, -1);
    QVERIFY(std::abs(stature.value - 800) < 1e-12); // the floor is the lowest vertex, not y = 0
    QCOMPARE(stature.segments.size(), std::size_t(1));
    QCOMPARE(stature.segments[0].to.a, top);
    QCOMPARE(c.vertices(stature.segments[0].from.a, 1), 35.0);
    // Between ring 3 (y = 600 + 35) and ring 1 point 8 on the far side: only the vertical part.
    const Linearisation between =
        heightLinearisation(c.vertices, Eigen::Vector3d::UnitY(), 3 * 16, 1 * 16 + 8);
    QVERIFY(std::abs(between.value - 400) < 1e-12);
    // Upside down the order does not matter: the length is |up . d|.
    QVERIFY(std::abs(heightLinearisation(c.vertices, Eigen::Vector3d::UnitY(), 16 + 8, 48).value -
                     400) < 1e-12);
  }

  void alongATiltedUpAxis() {
    Vertices v(2, 3);
    v << 0, 0, 0, 3, 4, 12;
    const Eigen::Vector3d up = Eigen::Vector3d(0, 3, 4).normalized();
    QVERIFY(std::abs(heightLinearisation(v, up, 1, 0).value - (12 + 48) / 5.0) < 1e-12);
  }
};

QTEST_APPLESS_MAIN(HeightTest)
#include "HeightTest.moc"
