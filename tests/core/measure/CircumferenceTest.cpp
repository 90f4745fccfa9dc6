#include "core/measure/Circumference.h"

#include "MeasureTestSupport.h"
#include "core/mesh/AnalyticShapes.h"
#include "core/mesh/MeshTopology.h"

#include <Eigen/Geometry>
#include <QtTest>

#include <cmath>
#include <functional>
#include <numbers>
#include <numeric>

using namespace mensura;

namespace {
double polygon(int n, double r) {
  return 2 * n * r * std::sin(std::numbers::pi / n);
}

struct Sliceable {
  TriangleMesh mesh;
  MeshTopology topology;
  SliceDomain domain;
  explicit Sliceable(TriangleMesh m)
      : mesh(std::move(m)), topology(mesh.faces), domain(topology, everyFace(mesh)) {}
  static std::vector<int> everyFace(const TriangleMesh& m) {
    std::vector<int> f(std::size_t(m.faceCount()));
    std::iota(f.begin(), f.end(), 0);
    return f;
  }
  CircumferenceHull at(const VertexPlane& p, const Vertices& v) const {
    return circumferenceHull(domain, v, p.on(v), v.row(p.point).transpose());
  }
};
} // namespace

class CircumferenceTest : public QObject {
  Q_OBJECT
private slots:
  void cylinderGivesThePolygonPerimeter() {
    const int n = 20;
    const Sliceable c(cappedCylinder(80, 300, n, 4)); // rings at 0, 100, 200, 300
    // Through a vertex of ring 1 (the plane exactly through a ring) and between rings.
    const CircumferenceHull ring = c.at({1 * n + 3, Eigen::Vector3d::UnitY(), {}}, c.mesh.vertices);
    QVERIFY(std::abs(ring.perimeter - polygon(n, 80)) < 1e-9);
    QCOMPARE(ring.corners.size(), std::size_t(n));
    QVERIFY(ring.closedChain);
    const AdHocCircumference between =
        measureCircumference(c.mesh, {0, 150, 0}, Eigen::Vector3d::UnitY());
    QVERIFY(std::abs(between.perimeter - polygon(n, 80)) < 1e-9);
    QCOMPARE(between.chainCount, 1);
    QVERIFY(between.closedChain);
  }

  void cylinderTendsTo2PiR() {
    const double r = 100, exact = 2 * std::numbers::pi * r;
    double previousError = exact;
    for (const int n : {8, 32, 128, 512}) {
      const TriangleMesh c = cappedCylinder(r, 50, n, 2);
      const double p = measureCircumference(c, {0, 25, 0}, Eigen::Vector3d::UnitY()).perimeter;
      QVERIFY(std::abs(p - polygon(n, r)) < 1e-9 * exact);
      const double error = exact - p;                   // an inscribed polygon is shorter
      QVERIFY(error > 0 && error < previousError / 10); // quadratic in 1 / n
      previousError = error;
    }
    QVERIFY(previousError < 1e-4 * exact);
  }

  void concaveSliceGivesItsHullNotItsOutline() {
    const int points = 5;
    const double inner = 20, outer = 50;
    const TriangleMesh star = starPrism(points, inner, outer, 60, 4);
    const AdHocCircumference c = measureCircumference(star, {0, 30, 0}, Eigen::Vector3d::UnitY());
    QVERIFY(std::abs(c.perimeter - polygon(points, outer)) < 1e-9);
    QCOMPARE(c.corners.size(), std::size_t(points)); // only the tips
    // The chain itself runs along the star's outline, which is much longer.
    const MeshTopology t(star.faces);
    const auto chains = slicePlane(SliceDomain(t, Sliceable::everyFace(star)), star.vertices,
                                   {{0, 30, 0}, Eigen::Vector3d::UnitY()});
    QCOMPARE(chains.size(), std::size_t(1));
    double outline = 0;
    const auto& pts = chains[0].points;
    for (std::size_t i = 0; i < pts.size(); ++i)
      outline +=
          (pts[(i + 1) % pts.size()].position(star.vertices) - pts[i].position(star.vertices))
              .norm();
    const double side = std::sqrt(outer * outer + inner * inner -
                                  2 * outer * inner * std::cos(std::numbers::pi / points));
    QVERIFY(std::abs(outline - 2 * points * side) < 1e-9);
    QVERIFY(outline > c.perimeter * 1.2);
  }

  void hullPointWeightsReproduceThePoints() {
    const TriangleMesh body = bodySizedTestMesh(3000);
    const Vertices v = test::perturbed(body.vertices, 3.0);
    const Sliceable s(body);
    const int segments = bodySizedTestMeshSegments(3000);
    const VertexPlane plane{20 * segments + 4, Eigen::Vector3d(0.1, 1, -0.2), {}};
    const CircumferenceHull hull = s.at(plane, v);
    QVERIFY(hull.corners.size() >= 8);
    const Plane cut = plane.on(v);
    std::vector<Eigen::Vector3d> xs;
    for (const SurfacePoint& q : hull.corners) {
      QVERIFY(q.a != q.b);
      QVERIFY(s.topology.findEdge(q.a, q.b) >= 0);
      QVERIFY(q.t >= 0 && q.t <= 1);
      const Eigen::Vector3d x = (1 - q.t) * v.row(q.a).transpose() + q.t * v.row(q.b).transpose();
      QVERIFY(std::abs(cut.signedDistance(x)) < 1e-9); // the weights land on the plane
      xs.push_back(x);
    }
    // The reproduced points form a convex polygon, counter-clockwise about the normal, with
    // every point of the chosen chain inside, and its perimeter is the reported one.
    const Eigen::Vector3d n = cut.normal.normalized();
    double perimeter = 0;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const Eigen::Vector3d a = xs[i], b = xs[(i + 1) % xs.size()], c = xs[(i + 2) % xs.size()];
      perimeter += (b - a).norm();
      QVERIFY((b - a).cross(c - b).dot(n) > 0);
    }
    QVERIFY(std::abs(perimeter - hull.perimeter) < 1e-9 * perimeter);
    const auto chains = slicePlane(s.domain, v, cut);
    for (const SliceChain& chain : chains)
      for (const SurfacePoint& p : chain.points)
        for (std::size_t i = 0; i < xs.size(); ++i) {
          const Eigen::Vector3d a = xs[i], b = xs[(i + 1) % xs.size()];
          QVERIFY((b - a).cross(p.position(v) - a).dot(n) >= -1e-9);
        }
  }

  void chainThroughThePointIsChosenOfTwoLegs() {
    const int n = 24;
    const TriangleMesh thin = cappedCylinder(80, 600, n, 7), thick = cappedCylinder(120, 600, n, 7);
    const Sliceable legs(merged(translated(thin, {-150, 0, 0}), translated(thick, {150, 0, 0})));
    const int onThin = 3 * n + 5, onThick = thin.vertexCount() + 3 * n + 5;
    for (const int p : {onThin, onThick}) {
      const CircumferenceHull h = legs.at({p, Eigen::Vector3d::UnitY(), {}}, legs.mesh.vertices);
      QCOMPARE(h.chainCount, 2);
      QVERIFY(std::abs(h.perimeter - polygon(n, p == onThin ? 80 : 120)) < 1e-9);
    }
    // A point on neither leg: the nearest chain. (0, y, 0) is 30 mm from the thick leg, 70 mm
    // from the thin one; just outside the thin leg is nearest the thin one.
    const double y = 250;
    QVERIFY(
        std::abs(measureCircumference(legs.mesh, {0, y, 0}, Eigen::Vector3d::UnitY()).perimeter -
                 polygon(n, 120)) < 1e-9);
    QVERIFY(
        std::abs(
            measureCircumference(legs.mesh, {-150 - 95, y, 0}, Eigen::Vector3d::UnitY()).perimeter -
            polygon(n, 80)) < 1e-9);
  }

  void planeTouchingAPeakTakesTheRealLoop() {
    // The plane through the top pole of a sphere only touches it there (a chain of zero length
    // at the pole); the cylinder beside it is cut in a real loop.
    const int n = 16;
    const TriangleMesh ball = uvSphere(50, 12, 8); // top pole at y = 50
    const Sliceable scene(merged(ball, translated(cappedCylinder(70, 200, n, 3), {300, -100, 0})));
    const int pole = ball.vertexCount() - 1;
    QCOMPARE(scene.mesh.vertices(pole, 1), 50.0);
    const CircumferenceHull h = scene.at({pole, Eigen::Vector3d::UnitY(), {}}, scene.mesh.vertices);
    QCOMPARE(h.chainCount, 2);
    QVERIFY(std::abs(h.perimeter - polygon(n, 70)) < 1e-9);
    // Alone, the touching point is all there is: perimeter 0, not a crash.
    const Sliceable alone(ball);
    QCOMPARE(alone.at({pole, Eigen::Vector3d::UnitY(), {}}, ball.vertices).perimeter, 0.0);
  }

  void gradientMatchesFiniteDifferencesOnAnIrregularMesh() {
    const TriangleMesh body = bodySizedTestMesh(3000);
    const Vertices v = test::perturbed(body.vertices, 3.0, 21);
    const Sliceable s(body);
    const int segments = bodySizedTestMeshSegments(3000),
              rings = (body.vertexCount() - 2) / segments;
    const int p = rings / 2 * segments + 7;
    const std::array<int, 2> axis{5 * segments + 1, (rings - 6) * segments + segments / 2};
    for (const VertexPlane& plane : {VertexPlane{p, Eigen::Vector3d::UnitY(), {}},
                                     VertexPlane{p, Eigen::Vector3d(0.3, 1, -0.25), {}},
                                     VertexPlane{p, Eigen::Vector3d::UnitY(), axis}}) {
      const auto value = [&](const Vertices& x) { return s.at(plane, x).perimeter; };
      std::vector<int> landmarks{plane.point};
      if (plane.normalAxis) landmarks.insert(landmarks.end(), axis.begin(), axis.end());
      test::compareWithFiniteDifferences(value, circumferenceGradient(s.at(plane, v), v, plane), v,
                                         s.topology, landmarks);
      if (QTest::currentTestFailed()) return;
    }
  }

  void openChainHullIsTwiceItsLength() {
    const TriangleMesh g = flatGrid(6, 4, 1.0);
    const AdHocCircumference c = measureCircumference(g, {2.5, 1, 0}, Eigen::Vector3d::UnitX());
    QVERIFY(!c.closedChain);
    QCOMPARE(c.corners.size(), std::size_t(2));
    QVERIFY(std::abs(c.perimeter - 8) < 1e-12);
  }

  void badOneOffInputIsRefused() {
    const TriangleMesh c = cappedCylinder(80, 300, 12, 4);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             measureCircumference(c, {0, 100, 0}, Eigen::Vector3d::Zero()));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, measureCircumference(c, {0, std::nan(""), 0},
                                                                         Eigen::Vector3d::UnitY()));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             measureCircumference(c, {0, 500, 0}, Eigen::Vector3d::UnitY()));
  }

  // A girth is trusted only when its part's slice is one closed loop through its point.
  void girthDefectNamesWhatWentWrong() {
    const int n = 16;
    const TriangleMesh tube = cappedCylinder(80, 400, n, 5); // rings at y = 0, 100, ..., 400
    const MeshTopology topology(tube.faces);
    const auto facesWhere = [&](const std::function<bool(const Eigen::Vector3d&)>& keep) {
      std::vector<int> faces;
      for (int f = 0; f < tube.faceCount(); ++f) {
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        for (int k = 0; k < 3; ++k) c += tube.vertices.row(tube.faces(f, k)).transpose() / 3.0;
        if (keep(c)) faces.push_back(f);
      }
      return faces;
    };
    const auto defectOf = [&](const std::vector<int>& faces, int point, const Eigen::Vector3d& normal,
                              bool wholeMesh = false) {
      const SliceDomain domain(topology, faces);
      const VertexPlane plane{point, normal, {}};
      return girthDefect(circumferenceHull(domain, tube.vertices, plane.on(tube.vertices),
                                           tube.vertices.row(point).transpose()),
                         wholeMesh);
    };
    const int onRing2 = 2 * n + 3, onRing1 = 1 * n + 3;
    const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
    const auto all = facesWhere([](const Eigen::Vector3d&) { return true; });
    QCOMPARE(defectOf(all, onRing2, up), MeasurementDefect::None);
    // The part ends above the point: its landmark left the part, and the slice misses it.
    const auto upper = facesWhere([](const Eigen::Vector3d& c) { return c.y() > 150; });
    QCOMPARE(defectOf(upper, onRing1, up), MeasurementDefect::NoSlice);
    // Tilted, the plane still cuts the upper part, in a loop that does not pass the point.
    QCOMPARE(defectOf(upper, onRing1, Eigen::Vector3d(0.8, 1, 0)), MeasurementDefect::MissesPoint);
    // Half the tube: the slice ends on the part's boundary.
    const auto half = facesWhere([](const Eigen::Vector3d& c) { return c.x() > 0; });
    const int front = 2 * n + 1; // on the x > 0 side
    QVERIFY(tube.vertices(front, 0) > 0);
    QCOMPARE(defectOf(half, front, up), MeasurementDefect::OpenChain);

    // Two legs in one part: which one is the girth is not defined. As the whole mesh (the set
    // chose no part) the other leg is expected, and the chain through the point is the girth.
    const TriangleMesh legs = merged(tube, translated(tube, {300, 0, 0}));
    const MeshTopology legsTopology(legs.faces);
    std::vector<int> both(std::size_t(legs.faceCount()));
    std::iota(both.begin(), both.end(), 0);
    const SliceDomain twoLegs(legsTopology, both);
    const VertexPlane plane{onRing2, up, {}};
    const CircumferenceHull h = circumferenceHull(twoLegs, legs.vertices, plane.on(legs.vertices),
                                                  legs.vertices.row(onRing2).transpose());
    QCOMPARE(h.loopCount, 2);
    QCOMPARE(girthDefect(h, false), MeasurementDefect::SeveralLoops);
    QCOMPARE(girthDefect(h, true), MeasurementDefect::None);
    QVERIFY(std::abs(h.perimeter - polygon(n, 80)) < 1e-9);
  }
};

QTEST_APPLESS_MAIN(CircumferenceTest)
#include "CircumferenceTest.moc"
