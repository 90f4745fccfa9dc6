#include "core/measure/PlaneSlice.h"

#include "core/mesh/AnalyticShapes.h"

#include <QtTest>

#include <cmath>
#include <numbers>
#include <numeric>

using namespace mensura;

namespace {
std::vector<int> allFaces(const TriangleMesh& m) {
  std::vector<int> f(std::size_t(m.faceCount()));
  std::iota(f.begin(), f.end(), 0);
  return f;
}

std::vector<SliceChain> sliceAll(const TriangleMesh& m, const Plane& plane) {
  const MeshTopology t(m.faces);
  return slicePlane(SliceDomain(t, allFaces(m)), m.vertices, plane);
}

// Every point is a crossing of a real edge, on the plane.
void checkPointsAreEdgeCrossings(const std::vector<SliceChain>& chains, const TriangleMesh& m,
                                 const Plane& plane) {
  const MeshTopology t(m.faces);
  for (const SliceChain& c : chains)
    for (const SurfacePoint& p : c.points) {
      QVERIFY(p.a < p.b);
      QVERIFY(t.findEdge(p.a, p.b) >= 0);
      QVERIFY(p.t >= 0 && p.t <= 1);
      QVERIFY(std::abs(plane.signedDistance(p.position(m.vertices))) < 1e-9);
    }
}
} // namespace

class PlaneSliceTest : public QObject {
  Q_OBJECT
private slots:
  void cylinderBetweenRingsIsOneClosedLoop() {
    const int n = 16;
    const TriangleMesh c = cappedCylinder(100, 400, n, 5); // rings 100 apart
    const Plane plane{{0, 130, 0}, Eigen::Vector3d::UnitY()};
    const auto chains = sliceAll(c, plane);
    QCOMPARE(chains.size(), std::size_t(1));
    QVERIFY(chains[0].closed);
    QCOMPARE(chains[0].points.size(), std::size_t(2 * n)); // n vertical + n diagonal edges
    checkPointsAreEdgeCrossings(chains, c, plane);
    for (const SurfacePoint& p : chains[0].points) {
      const Eigen::Vector3d x = p.position(c.vertices);
      const double radius = std::hypot(x.x(), x.z());
      QVERIFY(radius <= 100 + 1e-9 && radius >= 100 * std::cos(std::numbers::pi / n) - 1e-9);
    }
    // Consecutive points are neighbours on the loop: no jumps across the cylinder.
    for (std::size_t i = 0; i < chains[0].points.size(); ++i) {
      const Eigen::Vector3d a = chains[0].points[i].position(c.vertices);
      const Eigen::Vector3d b = chains[0].points[(i + 1) % (2 * n)].position(c.vertices);
      QVERIFY((a - b).norm() < 2 * 100 * std::sin(std::numbers::pi / n) + 1e-9);
    }
  }

  void planeExactlyThroughARingNeitherBreaksNorDoubles() {
    const int n = 16;
    const TriangleMesh c = cappedCylinder(100, 400, n, 5);
    for (const double y : {100.0, 200.0, 400.0}) {
      const int ring = int(y / 100);
      const Plane plane{{0, y, 0}, Eigen::Vector3d::UnitY()};
      const auto chains = sliceAll(c, plane);
      QCOMPARE(chains.size(), std::size_t(1));
      QVERIFY(chains[0].closed);
      checkPointsAreEdgeCrossings(chains, c, plane);
      // Each point is one of the ring's vertices; each vertex is met (twice: its vertical edge
      // and its diagonal to the ring below).
      std::vector<int> seen(n, 0);
      for (const SurfacePoint& p : chains[0].points) {
        const Eigen::Vector3d x = p.position(c.vertices);
        int hits = 0;
        for (int j = 0; j < n; ++j)
          if ((x - c.vertices.row(ring * n + j).transpose()).norm() < 1e-9)
            ++seen[std::size_t(j)], ++hits;
        QCOMPARE(hits, 1);
      }
      QCOMPARE(seen, std::vector<int>(n, 2));
    }
  }

  void planeAlongTheBottomStillFindsTheLoop() {
    const TriangleMesh c = cappedCylinder(100, 400, 16, 5);
    const auto chains = sliceAll(c, {{0, 0, 0}, Eigen::Vector3d::UnitY()}); // nothing below
    QCOMPARE(chains.size(), std::size_t(1));
    QVERIFY(chains[0].closed);
    for (const SurfacePoint& p : chains[0].points)
      QVERIFY(std::abs(p.position(c.vertices).y()) < 1e-12);
  }

  void gridGivesAnOpenChainAcrossIt() {
    const TriangleMesh g = flatGrid(6, 4, 1.0);
    for (const double x : {2.5, 2.0}) {
      const Plane plane{{x, 0, 0}, Eigen::Vector3d::UnitX()};
      const auto chains = sliceAll(g, plane);
      QCOMPARE(chains.size(), std::size_t(1));
      QVERIFY(!chains[0].closed);
      checkPointsAreEdgeCrossings(chains, g, plane);
      const double y0 = chains[0].points.front().position(g.vertices).y();
      const double y1 = chains[0].points.back().position(g.vertices).y();
      QCOMPARE(std::min(y0, y1), 0.0); // from one border to the other
      QCOMPARE(std::max(y0, y1), 4.0);
    }
  }

  void onlyTheDomainsFacesAreSliced() {
    const TriangleMesh g = flatGrid(6, 4, 1.0);
    const MeshTopology t(g.faces);
    std::vector<int> left; // cells with i < 3
    for (int f = 0; f < g.faceCount(); ++f)
      if ((f / 2) % 6 < 3) left.push_back(f);
    const SliceDomain domain(t, left);
    QVERIFY(slicePlane(domain, g.vertices, {{4.5, 0, 0}, Eigen::Vector3d::UnitX()}).empty());
    QCOMPARE(slicePlane(domain, g.vertices, {{1.5, 0, 0}, Eigen::Vector3d::UnitX()}).size(),
             std::size_t(1));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SliceDomain(t, {0, g.faceCount()}));
  }

  void twoSeparateLoops() {
    const TriangleMesh leg = cappedCylinder(50, 300, 12, 4);
    const TriangleMesh legs = merged(translated(leg, {-100, 0, 0}), translated(leg, {100, 0, 0}));
    const auto chains = sliceAll(legs, {{0, 150, 0}, Eigen::Vector3d::UnitY()});
    QCOMPARE(chains.size(), std::size_t(2));
    QVERIFY(chains[0].closed && chains[1].closed);
    QVERIFY(sliceAll(legs, {{0, 350, 0}, Eigen::Vector3d::UnitY()}).empty()); // misses
  }

  void scaleOfTheNormalDoesNotMatter() {
    const TriangleMesh c = cappedCylinder(100, 400, 16, 5);
    const auto unit = sliceAll(c, {{0, 170, 0}, Eigen::Vector3d(0.2, 1, 0.1).normalized()});
    const auto big = sliceAll(c, {{0, 170, 0}, Eigen::Vector3d(2, 10, 1)});
    QCOMPARE(unit.size(), big.size());
    QCOMPARE(unit[0].points.size(), big[0].points.size());
    for (std::size_t i = 0; i < unit[0].points.size(); ++i)
      QVERIFY(std::abs(unit[0].points[i].t - big[0].points[i].t) < 1e-12);
  }
};

QTEST_APPLESS_MAIN(PlaneSliceTest)
#include "PlaneSliceTest.moc"
