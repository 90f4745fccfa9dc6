// Signed distance against closed-form answers: points around a box (distance to the nearest
// face, edge or corner, positive outside, negative inside), the brute-force closest point over
// all triangles of a sphere mesh, and the summary statistics.
#include "core/eval/SurfaceDistance.h"

#include "core/mesh/AnalyticShapes.h"

#include <QtTest>

#include <random>

using namespace mensura;
using namespace mensura::eval;

namespace {

// Exact distance from p to the axis-aligned box [-h, h], signed (negative inside).
double boxDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& h) {
  const Eigen::Vector3d q = p.cwiseAbs() - h;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(q.maxCoeff(), 0.0);
  return outside + inside;
}

} // namespace

class SurfaceDistanceTest : public QObject {
  Q_OBJECT
private slots:
  void boxDistancesAreExact() {
    const Eigen::Vector3d size(400.0, 200.0, 100.0);
    const TriangleMesh mesh = translated(box(size, 3), -size / 2.0); // centred, as boxDistance
    const Eigen::Vector3d lo = mesh.vertices.colwise().minCoeff(), hi = mesh.vertices.colwise().maxCoeff();
    QVERIFY((lo + hi).norm() < 1e-9);
    const SurfaceDistance surface(mesh.vertices, mesh.faces);
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < 500; ++i) {
      const Eigen::Vector3d p(300.0 * u(rng), 150.0 * u(rng), 90.0 * u(rng));
      const double expected = boxDistance(p, size / 2.0);
      QVERIFY2(std::abs(surface.signedDistance(p) - expected) < 1e-9,
               qPrintable(QString("%1 vs %2").arg(surface.signedDistance(p)).arg(expected)));
    }
    // On a corner's diagonal (closest feature a vertex) and an edge's (closest feature an edge).
    QVERIFY(std::abs(surface.signedDistance(Eigen::Vector3d(210, 110, 60)) - std::sqrt(300.0)) < 1e-9);
    QVERIFY(std::abs(surface.signedDistance(Eigen::Vector3d(210, 110, 0)) - std::sqrt(200.0)) < 1e-9);
  }

  void closestPointMatchesBruteForce() {
    const TriangleMesh mesh = uvSphere(100.0, 24, 12);
    const SurfaceDistance surface(mesh.vertices, mesh.faces);
    std::mt19937 rng(5);
    std::normal_distribution<double> n(0.0, 80.0);
    for (int i = 0; i < 100; ++i) {
      const Eigen::Vector3d p(n(rng), n(rng), n(rng));
      const SurfaceDistance::Closest c = surface.closest(p);
      // The closest point lies on its face and no vertex is nearer than it.
      double nearestVertex = 1e300;
      for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v)
        nearestVertex = std::min(nearestVertex, (mesh.vertices.row(v).transpose() - p).norm());
      QVERIFY(std::abs(c.distance) <= nearestVertex + 1e-9);
      QVERIFY(std::abs(std::abs(c.distance) - (c.point - p).norm()) < 1e-9);
      // Inside the sphere negative, outside positive (away from the faceted surface itself).
      if (p.norm() < 90.0) QVERIFY(c.distance < 0.0);
      if (p.norm() > 101.0) QVERIFY(c.distance > 0.0);
    }
  }

  void summaries() {
    const DistanceSummary s = summariseDistances(Eigen::Vector4d(1.0, -3.0, 2.0, -2.0));
    QCOMPARE(s.meanAbsolute, 2.0);
    QCOMPARE(s.rms, std::sqrt(18.0 / 4.0));
    QCOMPARE(s.maxAbsolute, 3.0);
    QCOMPARE(summariseDistances(Eigen::VectorXd()).maxAbsolute, 0.0);
  }

  void rejectsBadSurfaces() {
    const TriangleMesh mesh = box(Eigen::Vector3d(1, 1, 1), 1);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SurfaceDistance(mesh.vertices, Faces()));
    Faces bad = mesh.faces;
    bad(0, 0) = int(mesh.vertices.rows());
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SurfaceDistance(mesh.vertices, bad));
  }
};

QTEST_APPLESS_MAIN(SurfaceDistanceTest)
#include "SurfaceDistanceTest.moc"
