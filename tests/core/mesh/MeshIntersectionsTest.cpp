#include "core/mesh/MeshIntersections.h"

#include "core/mesh/AnalyticShapes.h"

#include <QtTest>

#include <array>
#include <cmath>
#include <set>

using namespace mensura;

namespace {
// The reference: every pair of triangles sharing no corner, an edge of one strictly crossing
// the other (Moller-Trumbore), by testing all pairs.
bool crosses(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& a,
             const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d d = q - p, e1 = b - a, e2 = c - a, h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-12) return false;
  const Eigen::Vector3d s = p - a, k = s.cross(e1);
  const double u = s.dot(h) / det, v = d.dot(k) / det, t = e2.dot(k) / det;
  return u > 0 && u < 1 && v > 0 && u + v < 1 && t > 0 && t < 1;
}

std::set<std::array<int, 2>> allPairsCrossing(const TriangleMesh& m) {
  std::set<std::array<int, 2>> out;
  const auto corner = [&](int t, int k) { return Eigen::Vector3d(m.vertices.row(m.faces(t, k))); };
  for (int s = 0; s < m.faceCount(); ++s)
    for (int t = s + 1; t < m.faceCount(); ++t) {
      bool shares = false;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) shares = shares || m.faces(s, a) == m.faces(t, b);
      if (shares) continue;
      bool cross = false;
      for (int e = 0; e < 3 && !cross; ++e)
        cross = crosses(corner(s, e), corner(s, (e + 1) % 3), corner(t, 0), corner(t, 1), corner(t, 2)) ||
                crosses(corner(t, e), corner(t, (e + 1) % 3), corner(s, 0), corner(s, 1), corner(s, 2));
      if (cross) out.insert({s, t});
    }
  return out;
}
} // namespace

class MeshIntersectionsTest : public QObject {
  Q_OBJECT
private slots:
  void closedSurfacesApartDoNotIntersect() {
    const TriangleMesh ball = uvSphere(50, 24, 12);
    QVERIFY(intersectingTriangles(ball.vertices, ball.faces).empty());
    const TriangleMesh two = merged(ball, translated(ball, {101, 0, 0}));
    QVERIFY(intersectingTriangles(two.vertices, two.faces).empty());
  }

  void overlappingSurfacesIntersectAlongTheirCrossing() {
    const TriangleMesh ball = uvSphere(50, 24, 12);
    const TriangleMesh two = merged(ball, translated(ball, {60, 0, 0}));
    const auto hits = intersectingTriangles(two.vertices, two.faces, {}, 1000);
    QVERIFY(hits.size() > 10);
    for (const auto& [s, t] : hits) {
      QVERIFY(s < t);
      // Every pair is one triangle of each sphere: neither sphere cuts itself.
      QVERIFY(s < ball.faceCount() && t >= ball.faceCount());
    }
    // `consider` filters pairs, maxPairs stops the search.
    QVERIFY(intersectingTriangles(two.vertices, two.faces, [](int, int) { return false; }).empty());
    QCOMPARE(intersectingTriangles(two.vertices, two.faces, {}, 3).size(), std::size_t(3));
  }

  void findsEveryPairThatAllPairsTestingFinds() {
    // Three overlapping spheres of different resolutions, one with its pole pushed through
    // itself: the grid must miss no pair and report none twice.
    TriangleMesh folded = uvSphere(50, 24, 12);
    folded.vertices(folded.vertexCount() - 1, 1) = -60.0;
    const TriangleMesh mesh =
        merged(merged(folded, translated(uvSphere(45, 31, 17), {55, 10, 0})),
               translated(uvSphere(30, 13, 9), {20, -40, 25}));
    const auto hits = intersectingTriangles(mesh.vertices, mesh.faces, {}, 1'000'000);
    std::set<std::array<int, 2>> grid(hits.begin(), hits.end());
    QCOMPARE(grid.size(), hits.size());
    const std::set<std::array<int, 2>> all = allPairsCrossing(mesh);
    QVERIFY(all.size() > 100);
    QCOMPARE(grid, all);
  }

  void aFarOutlierVertexDoesNotBlowUpTheGrid() {
    // A spike a kilometre out (a diverged fit): the grid coarsens instead of allocating cells
    // for the whole box, and the overlap is still found.
    TriangleMesh ball = uvSphere(50, 24, 12);
    const TriangleMesh two = merged(ball, translated(ball, {60, 0, 0}));
    TriangleMesh spiked = two;
    spiked.vertices(0, 0) = 1e6;
    QVERIFY(!intersectingTriangles(spiked.vertices, spiked.faces).empty());
  }

  void untangleOpensAFoldAndMovesNothingElse() {
    // A sphere whose north pole is pushed down through the body: its fan cuts the far side.
    TriangleMesh ball = uvSphere(50, 24, 12);
    const int pole = ball.vertexCount() - 1;
    QCOMPARE(ball.vertices(pole, 1), 50.0);
    const Vertices original = ball.vertices;
    ball.vertices(pole, 1) = -60.0;
    QVERIFY(!intersectingTriangles(ball.vertices, ball.faces).empty());
    const MeshTopology topology(ball.faces);
    QVERIFY(untangle(ball.vertices, ball.faces, topology));
    QVERIFY(intersectingTriangles(ball.vertices, ball.faces).empty());
    // Vertices away from the fold (it runs along the axis, within 13 mm of it) have not moved.
    int still = 0;
    for (int v = 0; v < ball.vertexCount(); ++v)
      if (std::hypot(original(v, 0), original(v, 2)) > 40.0) {
        QCOMPARE(ball.vertices.row(v), original.row(v));
        ++still;
      }
    QVERIFY(still > ball.vertexCount() / 3);
  }
};

QTEST_APPLESS_MAIN(MeshIntersectionsTest)
#include "MeshIntersectionsTest.moc"
