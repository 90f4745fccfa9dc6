#include "core/measure/Height.h"

#include "core/measure/SegmentGradient.h"
#include "core/mesh/AnalyticShapes.h"

#include <algorithm>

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

  // The floor guard: every other vertex within kFloorBand of the lowest, none for a height
  // between landmarks.
  void floorGuardListsTheVerticesNearTheFloor() {
    TriangleMesh c = cappedCylinder(50, 800, 16, 5);
    c.vertices(3, 1) -= 1.0;  // vertex 3 of the bottom ring is now the floor
    c.vertices(20, 1) = 2.5;  // two of ring 1 dropped to 3.5 and 1.5 mm above the new floor
    c.vertices(21, 1) = 0.5;
    const int top = 16 * 5 + 1;
    const Linearisation stature = heightLinearisation(c.vertices, Eigen::Vector3d::UnitY(), top, -1);
    QCOMPARE(stature.segments[0].from.a, 3);
    std::vector<int> expected;
    for (int v = 0; v < c.vertexCount(); ++v)
      if (v != 3 && c.vertices(v, 1) - c.vertices(3, 1) < kFloorBand) expected.push_back(v);
    QCOMPARE(stature.floorGuard, expected);
    QVERIFY(std::find(expected.begin(), expected.end(), 20) == expected.end());
    QVERIFY(std::find(expected.begin(), expected.end(), 21) != expected.end());
    QVERIFY(heightLinearisation(c.vertices, Eigen::Vector3d::UnitY(), top, 20).floorGuard.empty());
  }

  // The gradient of a height to the floor moves to whichever vertex is lowest, and agrees
  // with finite differences of the measured value on either side of the switch.
  void floorGradientFollowsTheLowestVertex() {
    TriangleMesh c = cappedCylinder(50, 800, 16, 5);
    const Eigen::Vector3d up = Eigen::Vector3d(0.1, 1.0, -0.05).normalized();
    const int top = 16 * 5 + 1;
    const auto height = [&](const Vertices& v) {
      return heightLinearisation(v, up, top, -1).value;
    };
    for (const int floor : {5, 11}) {
      Vertices v = c.vertices;
      v.row(floor) -= 20.0 * up.transpose(); // this one is now lowest, the tilt notwithstanding
      const Linearisation lin = heightLinearisation(v, up, top, -1);
      QCOMPARE(lin.segments[0].from.a, floor);
      const VertexGradient analytic = segmentLengthGradient(lin, v);
      QCOMPARE(analytic.size(), std::size_t(2));
      for (const auto& [vertex, g] : analytic) {
        QVERIFY(vertex == floor || vertex == top);
        for (int k = 0; k < 3; ++k) {
          Vertices plus = v, minus = v;
          plus(vertex, k) += 1e-6;
          minus(vertex, k) -= 1e-6;
          QVERIFY(std::abs((height(plus) - height(minus)) / 2e-6 - g(k)) < 1e-6);
        }
        QVERIFY((g - (vertex == top ? up : Eigen::Vector3d(-up))).norm() < 1e-12);
      }
    }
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
