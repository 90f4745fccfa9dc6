#include "core/mesh/AnalyticShapes.h"

#include "core/mesh/MeshTopology.h"

#include <Eigen/Geometry>
#include <QtTest>

#include <cmath>
#include <map>
#include <numbers>

using namespace mensura;

namespace {
// Closed, manifold and consistently oriented: every directed edge appears exactly once and its
// reverse exactly once.
bool isWatertightAndOriented(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> directed;
  for (int f = 0; f < m.faceCount(); ++f)
    for (int k = 0; k < 3; ++k)
      ++directed[{m.faces(f, k), m.faces(f, (k + 1) % 3)}];
  for (const auto& [edge, count] : directed) {
    if (count != 1) return false;
    const auto reverse = directed.find({edge.second, edge.first});
    if (reverse == directed.end() || reverse->second != 1) return false;
  }
  return true;
}

// Divergence theorem: positive for outward faces.
double signedVolume(const TriangleMesh& m) {
  double six = 0;
  for (int f = 0; f < m.faceCount(); ++f) {
    const Eigen::Vector3d a = m.vertices.row(m.faces(f, 0)), b = m.vertices.row(m.faces(f, 1)),
                          c = m.vertices.row(m.faces(f, 2));
    six += a.dot(b.cross(c));
  }
  return six / 6.0;
}

int eulerCharacteristic(const TriangleMesh& m) {
  return m.vertexCount() - MeshTopology(m.faces, m.vertexCount()).edgeCount() + m.faceCount();
}

void checkClosed(const TriangleMesh& m, double volume, double tolerance) {
  QVERIFY(isWatertightAndOriented(m));
  QCOMPARE(eulerCharacteristic(m), 2);
  QVERIFY2(std::abs(signedVolume(m) - volume) <= tolerance * volume,
           qPrintable(QString("volume %1, expected %2").arg(signedVolume(m)).arg(volume)));
}
} // namespace

class AnalyticShapesTest : public QObject {
  Q_OBJECT
private slots:
  void cylinderIsAClosedPrismOverARegularPolygon() {
    const int n = 24, rings = 5;
    const double r = 50, h = 120;
    const TriangleMesh m = cappedCylinder(r, h, n, rings);
    QCOMPARE(m.vertexCount(), n * rings + 2);
    const double polygonArea = 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n);
    checkClosed(m, polygonArea * h, 1e-12);
    // Documented layout: vertex (k, j) at height h k / (rings - 1), angle 2 pi j / n.
    const Eigen::Vector3d v = m.vertices.row(3 * n + 5);
    const double a = 2 * std::numbers::pi * 5 / n;
    QVERIFY((v - Eigen::Vector3d(r * std::cos(a), h * 3 / 4, -r * std::sin(a))).norm() < 1e-12);
  }

  void sphereIsClosedWithTheVolumeOfABall() {
    const TriangleMesh m = uvSphere(10, 128, 64);
    QCOMPARE(m.vertexCount(), 128 * 63 + 2);
    for (int v = 0; v < m.vertexCount(); ++v)
      QVERIFY(std::abs(m.vertices.row(v).norm() - 10) < 1e-12);
    checkClosed(m, 4.0 / 3.0 * std::numbers::pi * 1000, 2e-3); // inscribed: slightly smaller
    QVERIFY(signedVolume(m) < 4.0 / 3.0 * std::numbers::pi * 1000);
  }

  void starPrismIsClosedWithTheStarArea() {
    const int points = 5;
    const double inner = 20, outer = 50, h = 30;
    const TriangleMesh m = starPrism(points, inner, outer, h, 3);
    // 2 * points triangles from the centre, each with sides outer and inner at angle pi/points.
    const double area = 2 * points * 0.5 * inner * outer * std::sin(std::numbers::pi / points);
    checkClosed(m, area * h, 1e-12);
  }

  void boxIsClosedWithItsVolume() {
    const TriangleMesh m = box({2, 3, 4}, 3);
    QCOMPARE(m.vertexCount(), 4 * 4 * 4 - 2 * 2 * 2); // the lattice surface
    QCOMPARE(m.faceCount(), 6 * 9 * 2);
    checkClosed(m, 24, 1e-12);
  }

  void gridIsFlatAndFacesUp() {
    const TriangleMesh m = flatGrid(4, 3, 2.5);
    QCOMPARE(m.vertexCount(), 5 * 4);
    QCOMPARE(m.faceCount(), 2 * 4 * 3);
    QCOMPARE(m.vertices(3 * 5 + 4, 0), 10.0);
    QCOMPARE(m.vertices(3 * 5 + 4, 1), 7.5);
    for (int f = 0; f < m.faceCount(); ++f) {
      const Eigen::Vector3d a = m.vertices.row(m.faces(f, 0)), b = m.vertices.row(m.faces(f, 1)),
                            c = m.vertices.row(m.faces(f, 2));
      const Eigen::Vector3d normal = (b - a).cross(c - a);
      QCOMPARE(normal.z(), 2.5 * 2.5);
    }
  }

  void mergedKeepsBothShapesApart() {
    const TriangleMesh a = cappedCylinder(10, 20, 8, 2);
    const TriangleMesh both = merged(a, translated(a, {100, 0, 0}));
    QCOMPARE(both.vertexCount(), 2 * a.vertexCount());
    QVERIFY(isWatertightAndOriented(both));
    QCOMPARE(eulerCharacteristic(both), 4); // two spheres
    QCOMPARE(both.vertices(a.vertexCount() + 3, 0), a.vertices(3, 0) + 100);
  }

  void bodySizedTestMeshHasAbout30kVerticesAndIsClosed() {
    const TriangleMesh m = bodySizedTestMesh();
    QVERIFY2(std::abs(m.vertexCount() - 30000) < 300, qPrintable(QString::number(m.vertexCount())));
    QVERIFY(isWatertightAndOriented(m));
    QCOMPARE(eulerCharacteristic(m), 2);
    QVERIFY(signedVolume(m) > 0);
    QCOMPARE(m.vertices.col(1).minCoeff(), 0.0);
    QCOMPARE(m.vertices.col(1).maxCoeff(), 1700.0);
    QCOMPARE((m.vertexCount() - 2) % bodySizedTestMeshSegments(), 0);
  }

  void badParametersAreRefused() {
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, cappedCylinder(1, 1, 2, 2));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, cappedCylinder(-1, 1, 8, 2));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, starPrism(5, 3, 2, 1, 2));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, flatGrid(0, 3, 1));
  }
};

QTEST_APPLESS_MAIN(AnalyticShapesTest)
#include "AnalyticShapesTest.moc"
