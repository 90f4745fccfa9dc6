#include "core/mesh/MeshTopology.h"

#include "core/mesh/AnalyticShapes.h"

#include <QtTest>

#include <algorithm>
#include <set>

using namespace mensura;

namespace {
Faces tetrahedron() {
  Faces f(4, 3);
  f << 0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2;
  return f;
}
} // namespace

class MeshTopologyTest : public QObject {
  Q_OBJECT
private slots:
  void tetrahedronHasSixEdgesEachOnTwoFaces() {
    const MeshTopology t(tetrahedron());
    QCOMPARE(t.vertexCount(), 4);
    QCOMPARE(t.faceCount(), 4);
    QCOMPARE(t.edgeCount(), 6);
    for (int e = 0; e < t.edgeCount(); ++e) {
      QVERIFY(t.edge(e)[0] < t.edge(e)[1]);
      QCOMPARE(int(t.edgeFaces(e).size()), 2);
      QVERIFY(!t.isBoundaryEdge(e));
    }
    for (int v = 0; v < 4; ++v) {
      QCOMPARE(int(t.neighbours(v).size()), 3);
      const std::set<int> others(t.neighbours(v).begin(), t.neighbours(v).end());
      QVERIFY(!others.count(v));
      QCOMPARE(int(others.size()), 3);
    }
  }

  void faceEdgesJoinTheFaceCorners() {
    const Faces faces = tetrahedron();
    const MeshTopology t(faces);
    for (int f = 0; f < faces.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        const auto& ends = t.edge(t.faceEdges(f)[static_cast<std::size_t>(k)]);
        const int a = faces(f, k), b = faces(f, (k + 1) % 3);
        QCOMPARE(ends[0], std::min(a, b));
        QCOMPARE(ends[1], std::max(a, b));
        const auto on = t.edgeFaces(t.faceEdges(f)[static_cast<std::size_t>(k)]);
        QVERIFY(std::find(on.begin(), on.end(), f) != on.end());
      }
  }

  void incidentEdgesMatchNeighbours() {
    const TriangleMesh grid = flatGrid(5, 4, 1.0);
    const MeshTopology t(grid.faces);
    int total = 0;
    for (int v = 0; v < t.vertexCount(); ++v) {
      const auto edges = t.incidentEdges(v);
      const auto others = t.neighbours(v);
      QCOMPARE(edges.size(), others.size());
      total += int(edges.size());
      for (std::size_t i = 0; i < edges.size(); ++i) {
        const auto& ends = t.edge(edges[i]);
        QVERIFY((ends[0] == v && ends[1] == others[i]) || (ends[1] == v && ends[0] == others[i]));
        QCOMPARE(t.findEdge(v, others[i]), edges[i]);
        QCOMPARE(t.findEdge(others[i], v), edges[i]);
      }
    }
    QCOMPARE(total, 2 * t.edgeCount());
    // A 5 x 4 grid split along diagonals: 5*5 horizontal + 6*4 vertical + 20 diagonal edges.
    QCOMPARE(t.edgeCount(), 25 + 24 + 20);
    QVERIFY(t.findEdge(0, 7) >= 0); // (0,0)-(1,1) is a diagonal
    QCOMPARE(t.findEdge(1, 6), -1); // the other diagonal of the first cell is not an edge
  }

  void gridBoundaryEdgesHaveOneFace() {
    const MeshTopology t(flatGrid(5, 4, 1.0).faces);
    int boundary = 0;
    for (int e = 0; e < t.edgeCount(); ++e)
      boundary += t.isBoundaryEdge(e);
    QCOMPARE(boundary, 2 * (5 + 4));
  }

  void isolatedVerticesGetEmptyLists() {
    const MeshTopology t(tetrahedron(), 6);
    QCOMPARE(t.vertexCount(), 6);
    QVERIFY(t.neighbours(5).empty());
    QCOMPARE(t.findEdge(4, 5), -1);
  }

  void outOfRangeIndicesAreRefused() {
    Faces f = tetrahedron();
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MeshTopology(f, 3));
    f(2, 1) = -1;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MeshTopology{f});
  }

  void emptyMeshHasNothing() {
    const MeshTopology t{Faces(0, 3)};
    QCOMPARE(t.vertexCount(), 0);
    QCOMPARE(t.edgeCount(), 0);
  }
};

QTEST_APPLESS_MAIN(MeshTopologyTest)
#include "MeshTopologyTest.moc"
