#include "core/measure/EnclosedVolume.h"

#include "core/mesh/AnalyticShapes.h"
#include "tests/support/CentralDifference.h"

#include <array>
#include <cmath>
#include <numbers>

#include <QtTest>

using namespace mensura;

class EnclosedVolumeTest : public QObject {
  Q_OBJECT
private slots:
  void aBoxIsItsSidesMultiplied() {
    const TriangleMesh b = box({30, 170, 20}, 4);
    QVERIFY(std::abs(enclosedVolume(b.faces, b.vertices) - 30.0 * 170 * 20) < 1e-6);
    // Wherever it stands.
    const TriangleMesh far = translated(b, {1e5, -3e4, 7e3});
    QVERIFY(std::abs(enclosedVolume(far.faces, far.vertices) - 30.0 * 170 * 20) < 1e-3);
  }

  // The UV sphere of 4 segments and 2 stacks is the regular octahedron: V = 4/3 r^3 exactly.
  void anOctahedronAndASphere() {
    const TriangleMesh octahedron = uvSphere(50, 4, 2);
    QCOMPARE(octahedron.vertexCount(), 6);
    QVERIFY(std::abs(enclosedVolume(octahedron.faces, octahedron.vertices) - 4.0 / 3 * 125000) <
            1e-6);
    // A fine sphere is inscribed: a little below 4/3 pi r^3, and within 0.05 % of it.
    const TriangleMesh sphere = uvSphere(100, 256, 128);
    const double exact = 4.0 / 3 * std::numbers::pi * 1e6;
    const double v = enclosedVolume(sphere.faces, sphere.vertices);
    QVERIFY2(v < exact && v > exact * (1 - 5e-4), qPrintable(QString::number(v / exact, 'g', 9)));
  }

  void turningTheFacesInsideOutNegatesIt() {
    TriangleMesh b = box({10, 20, 30}, 2);
    b.faces.col(1).swap(b.faces.col(2));
    QVERIFY(std::abs(enclosedVolume(b.faces, b.vertices) + 6000) < 1e-6);
  }

  // The gradient against central differences, on a closed bumpy mesh and on an open one (a
  // cylinder without its top fan), where the reference point's motion matters.
  void gradientAgreesWithFiniteDifferences() {
    const TriangleMesh closed = bodySizedTestMesh(1000);
    TriangleMesh open = cappedCylinder(40, 300, 12, 6);
    const int top = open.vertexCount() - 1; // the top fan's centre: drop its faces
    Faces kept(open.faceCount(), 3);
    Eigen::Index n = 0;
    for (int f = 0; f < open.faceCount(); ++f)
      if ((open.faces.row(f).array() != top).all()) kept.row(n++) = open.faces.row(f);
    open.faces = kept.topRows(n);
    open.vertices.col(0).array() += 0.3 * open.vertices.col(1).array().sin();
    for (const TriangleMesh* mesh : std::array<const TriangleMesh*, 2>{&closed, &open}) {
      Vertices x = mesh->vertices;
      Vertices gradient;
      const double value = enclosedVolumeGradient(mesh->faces, x, gradient);
      QVERIFY(std::abs(value - enclosedVolume(mesh->faces, x)) < 1e-9 * std::abs(value));
      const auto volume = [&](const Vertices& v) { return enclosedVolume(mesh->faces, v); };
      double worst = 0.0, largest = 0.0;
      for (Eigen::Index v = 0; v < x.rows(); v += 7)
        for (int c = 0; c < 3; ++c) {
          const double fd = test::centralDifference(volume, x, v, c, 1e-3);
          worst = std::max(worst, std::abs(fd - gradient(v, c)));
          largest = std::max(largest, std::abs(gradient(v, c)));
        }
      QVERIFY2(worst < 1e-6 * largest, qPrintable(QString::number(worst / largest)));
    }
  }

  void nothingHasNoVolume() {
    Vertices gradient;
    enclosedVolumeGradient(Faces(0, 3), Vertices(0, 3), gradient);
    QCOMPARE(gradient.rows(), Eigen::Index(0));
    QCOMPARE(enclosedVolume(Faces(0, 3), Vertices(0, 3)), 0.0);
  }
};

QTEST_APPLESS_MAIN(EnclosedVolumeTest)
#include "EnclosedVolumeTest.moc"
