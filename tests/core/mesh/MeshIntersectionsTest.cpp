#include "core/mesh/MeshIntersections.h"

#include "core/mesh/AnalyticShapes.h"

#include <QtTest>

#include <cmath>

using namespace mensura;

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
