#include "core/measure/Geodesic.h"

#include "MeasureTestSupport.h"
#include "core/mesh/AnalyticShapes.h"

#include <QtTest>

#include <cmath>
#include <numbers>
#include <queue>

using namespace mensura;

namespace {
// Textbook Dijkstra over the whole graph, no early exit, no estimate: the reference answer.
double plainDijkstra(const MeshTopology& t, const Vertices& v, int from, int to) {
  std::vector<double> d(std::size_t(t.vertexCount()), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  d[std::size_t(from)] = 0;
  queue.push({0, from});
  while (!queue.empty()) {
    const auto [du, u] = queue.top();
    queue.pop();
    if (du > d[std::size_t(u)]) continue;
    for (const int w : t.neighbours(u)) {
      const double dw = du + (v.row(w) - v.row(u)).norm();
      if (dw < d[std::size_t(w)]) {
        d[std::size_t(w)] = dw;
        queue.push({dw, w});
      }
    }
  }
  return d[std::size_t(to)];
}

void checkIsAnEdgePath(const EdgePath& p, const MeshTopology& t, const Vertices& v, int from,
                       int to) {
  QCOMPARE(p.vertices.front(), from);
  QCOMPARE(p.vertices.back(), to);
  QCOMPARE(p.edges.size() + 1, p.vertices.size());
  double length = 0;
  for (std::size_t i = 0; i < p.edges.size(); ++i) {
    QCOMPARE(t.findEdge(p.vertices[i], p.vertices[i + 1]), p.edges[i]);
    length += (v.row(p.vertices[i + 1]) - v.row(p.vertices[i])).norm();
  }
  QVERIFY(std::abs(length - p.length) < 1e-12 * std::max(1.0, length));
}
} // namespace

class GeodesicTest : public QObject {
  Q_OBJECT
private slots:
  void flatGridPathsHaveTheirCountedLength() {
    const double s = 2.0;
    const TriangleMesh grid = flatGrid(10, 7, s);
    const MeshTopology t(grid.faces);
    const auto at = [](int i, int j) { return j * 11 + i; };
    // Along the diagonals: 3 diagonal steps and 3 straight ones.
    const auto p = shortestEdgePath(t, grid.vertices, at(0, 0), at(6, 3));
    QVERIFY(p);
    QVERIFY(std::abs(p->length - s * (3 * std::sqrt(2.0) + 3)) < 1e-12);
    QCOMPARE(p->edges.size(), std::size_t(6));
    checkIsAnEdgePath(*p, t, grid.vertices, at(0, 0), at(6, 3));
    // Against the diagonals: no diagonal helps, 4 + 5 straight steps.
    const auto q = shortestEdgePath(t, grid.vertices, at(0, 5), at(4, 0));
    QVERIFY(q);
    QVERIFY(std::abs(q->length - s * 9) < 1e-12);
    checkIsAnEdgePath(*q, t, grid.vertices, at(0, 5), at(4, 0));
    // Longer than the straight line, as an edge path must be.
    QVERIFY(q->length > (grid.vertices.row(at(0, 5)) - grid.vertices.row(at(4, 0))).norm() + 1);
  }

  void samePointIsAnEmptyPath() {
    const TriangleMesh grid = flatGrid(3, 3, 1.0);
    const MeshTopology t(grid.faces);
    const auto p = shortestEdgePath(t, grid.vertices, 5, 5);
    QVERIFY(p);
    QCOMPARE(p->length, 0.0);
    QCOMPARE(p->vertices, std::vector<int>{5});
    QVERIFY(p->edges.empty());
  }

  void cylinderPathsFollowItsLinesAndRings() {
    const int n = 40, rings = 11;
    const double r = 60, h = 300;
    const TriangleMesh c = cappedCylinder(r, h, n, rings);
    const MeshTopology t(c.faces);
    // Straight up a generator line: exactly the height.
    const auto up = shortestEdgePath(t, c.vertices, 0 * n + 7, 10 * n + 7);
    QVERIFY(up);
    QVERIFY(std::abs(up->length - h) < 1e-9);
    QCOMPARE(up->edges.size(), std::size_t(10));
    // Around a ring, a quarter of the way: n / 4 chords (ring edges are the shortest way).
    const auto around = shortestEdgePath(t, c.vertices, 5 * n + 0, 5 * n + n / 4);
    QVERIFY(around);
    QVERIFY(std::abs(around->length - n / 4 * 2 * r * std::sin(std::numbers::pi / n)) < 1e-9);
    // The other way round is the same length (wrap-around edges exist).
    const auto back = shortestEdgePath(t, c.vertices, 5 * n + 0, 5 * n + n - n / 4);
    QVERIFY(back);
    QVERIFY(std::abs(back->length - around->length) < 1e-9);
  }

  void agreesWithPlainDijkstraOnAnIrregularMesh() {
    const TriangleMesh body = bodySizedTestMesh(3000);
    const Vertices v = test::perturbed(body.vertices, 2.0);
    const MeshTopology t(body.faces);
    std::mt19937 rng(3);
    for (int trial = 0; trial < 20; ++trial) {
      const int from = int(rng() % unsigned(v.rows())), to = int(rng() % unsigned(v.rows()));
      const auto p = shortestEdgePath(t, v, from, to);
      QVERIFY(p);
      checkIsAnEdgePath(*p, t, v, from, to);
      const double reference = plainDijkstra(t, v, from, to);
      QVERIFY2(std::abs(p->length - reference) <= 1e-9 * std::max(1.0, reference),
               qPrintable(QString("%1 vs %2").arg(p->length).arg(reference)));
    }
  }

  void unreachableGivesNothing() {
    const TriangleMesh a = cappedCylinder(10, 10, 8, 2);
    const TriangleMesh two = merged(a, translated(a, {50, 0, 0}));
    const MeshTopology t(two.faces);
    QVERIFY(!shortestEdgePath(t, two.vertices, 0, a.vertexCount() + 1));
    // The per-thread scratch is clean afterwards: the next search is right.
    const auto p = shortestEdgePath(t, two.vertices, 0, 8);
    QVERIFY(p);
    QVERIFY(std::abs(p->length - 10) < 1e-12);
  }
};

QTEST_APPLESS_MAIN(GeodesicTest)
#include "GeodesicTest.moc"
