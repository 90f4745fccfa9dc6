// Marching tetrahedra on analytic signed-distance functions with known answers: a sphere's mesh
// is closed, consistently oriented outwards, genus 0, its vertices on the sphere and its
// volume and area those of the ball, closer on a finer grid; a torus has genus 1; of two
// balls apart only the larger is kept.
#include "core/population/synthetic/ZeroLevelSetMesher.h"

#include "core/measure/EnclosedVolume.h"
#include "core/mesh/MeshValidation.h"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace mensura;
using namespace mensura::synth;

namespace {
constexpr double pi = std::numbers::pi;

Box cube(double half) {
  Box b;
  b.extend(Vec3::Constant(-half));
  b.extend(Vec3::Constant(half));
  return b;
}

double area(const TriangleMesh& m) {
  double a = 0;
  for (int t = 0; t < m.faceCount(); ++t) {
    const Vec3 p = m.vertices.row(m.faces(t, 0)), q = m.vertices.row(m.faces(t, 1)),
               r = m.vertices.row(m.faces(t, 2));
    a += 0.5 * (q - p).cross(r - p).norm();
  }
  return a;
}

// V - E + F; 2 - 2 genus on a closed surface (every edge in two faces, so E = 3F / 2).
long eulerCharacteristic(const TriangleMesh& m) {
  return long(m.vertexCount()) - 3L * m.faceCount() / 2 + m.faceCount();
}
} // namespace

class SynthZeroLevelSetMesherTest : public QObject {
  Q_OBJECT
private slots:
  void aSphereIsClosedOutwardAndOnTheSurface() {
    const double radius = 50.0, spacing = 2.5;
    const TriangleMesh m =
        meshZeroLevelSet([&](const Vec3& p) { return p.norm() - radius; }, cube(60), spacing);
    const MeshValidation v = validateMesh(m.vertices, m.faces);
    QVERIFY(v.closed());
    QVERIFY(v.consistentlyOriented());
    QCOMPARE(v.unusedVertices, 0);
    QCOMPARE(eulerCharacteristic(m), 2L);
    // Vertices are interpolated on grid edges: on the sphere to a small share of the spacing.
    for (int i = 0; i < m.vertexCount(); ++i)
      QVERIFY2(std::abs(m.vertices.row(i).norm() - radius) < 0.05 * spacing,
               qPrintable(QString::number(m.vertices.row(i).norm())));
    // Outward: the divergence theorem gives a positive volume.
    const double volume = enclosedVolume(m.faces, m.vertices);
    const double ball = 4.0 / 3.0 * pi * std::pow(radius, 3);
    QVERIFY2(std::abs(volume - ball) < 0.01 * ball, qPrintable(QString::number(volume / ball)));
    const double sphere = 4.0 * pi * radius * radius;
    QVERIFY2(std::abs(area(m) - sphere) < 0.02 * sphere,
             qPrintable(QString::number(area(m) / sphere)));
  }

  void finerGridsComeCloser() {
    const double radius = 30.0, ball = 4.0 / 3.0 * pi * std::pow(radius, 3);
    const auto sdf = [&](const Vec3& p) { return p.norm() - radius; };
    const auto error = [&](double spacing) {
      const TriangleMesh m = meshZeroLevelSet(sdf, cube(40), spacing);
      return std::abs(enclosedVolume(m.faces, m.vertices) - ball);
    };
    QVERIFY(error(1.5) < 0.5 * error(6.0));
  }

  void aTorusHasGenusOne() {
    const double major = 40.0, minor = 12.0;
    const auto torus = [&](const Vec3& p) {
      const double q = std::hypot(p.x(), p.z()) - major;
      return std::hypot(q, p.y()) - minor;
    };
    const TriangleMesh m = meshZeroLevelSet(torus, cube(60), 2.0);
    QVERIFY(validateMesh(m.vertices, m.faces).closed());
    QCOMPARE(eulerCharacteristic(m), 0L);
    const double volume = 2.0 * pi * pi * major * minor * minor;
    QVERIFY(std::abs(enclosedVolume(m.faces, m.vertices) - volume) < 0.02 * volume);
  }

  void onlyTheLargestPieceIsKept() {
    const Vec3 a(-30, 0, 0), b(30, 0, 0);
    const auto balls = [&](const Vec3& p) {
      return std::min((p - a).norm() - 20.0, (p - b).norm() - 10.0);
    };
    const TriangleMesh m = meshZeroLevelSet(balls, cube(55), 2.0);
    QCOMPARE(eulerCharacteristic(m), 2L); // one sphere
    for (int i = 0; i < m.vertexCount(); ++i)
      QVERIFY(std::abs((m.vertices.row(i).transpose() - a).norm() - 20.0) < 0.2);
  }
};

QTEST_APPLESS_MAIN(SynthZeroLevelSetMesherTest)
#include "SynthZeroLevelSetMesherTest.moc"
